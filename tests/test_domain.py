#!/usr/bin/env python3
"""One experiment over MPI ranks by domain decomposition (issue 9, core/engine/domain.h):
`mpirun -n N hempdem run experiment.yaml` gives the one-rank physics to round-off
while balls migrate between ranks with their contact histories, a bond across the
rank boundary breaks exactly once, and every ball and bond stays on exactly one rank
(the HEMPDEM_DEBUG_DOMAIN check, every step). Machines that read the balls
themselves, and features not decomposed yet, are refused with a clear error.

Usage: test_domain.py HEMPDEM (run by meson test; skipped, exit 77, without mpirun or
without MPI in the build)."""
import json
import os
import re
import subprocess
import sys
import unittest

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
LIGHT = bool(os.environ.get("HEMPDEM_TEST_LIGHT"))  # the sanitizer build: shorter runs
sys.path.insert(0, HERE)
import test_mpi  # noqa: E402  (mpirun, its environment, the sanitizer's settings)

# A bed of 744 balls in two interleaved lattices, overlapping slightly, pressed and
# sheared by a lid moving at 2 m/s along x, the axis the ranks' slabs are cut along:
# the top layers are dragged across the cuts (balls migrate with touching contacts).
# grains in a steel box (the steel's friction as a parameter)
GRAIN = """hempdem: 1
materials:
  grain: {{density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}}
  steel: {{kn: 5e4 N/m, ks: 5e4 N/m, friction: {}}}
contacts:
  - {{between: [grain, grain], model: linear}}
  - {{between: [grain, steel], model: linear}}
"""

SHEAR = GRAIN.format(0.8) + """name: shear
solver: {timestep: 8e-7 s, damping: {local: 0.1}, gravity: [0, 0, -9.81 m/s^2], duration: 2 ms}
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
      - {name: side, type: plane, point: [0, 0, 0], normal: [1, 0, 0], material: steel}
      - {name: side, type: plane, point: [32.5 mm, 0, 0], normal: [-1, 0, 0], material: steel}
      - {name: side, type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: steel}
      - {name: side, type: plane, point: [0, 16.5 mm, 0], normal: [0, -1, 0], material: steel}
      - {name: lid, type: plane, point: [0, 0, 11.9 mm], normal: [0, 0, -1], material: steel,
         velocity: [2 m/s, 0, -0.2 m/s]}
    import: [{file: lattice.txt, material: grain, radius: 1 mm}]
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: strain, quantity: energy.strain}
  - {name: contacts, quantity: contacts.count}
  - {name: lid_fx, quantity: wall.force, wall: lid, component: x}
  - {name: damping, quantity: energy.damping}
  - {name: ball40, quantity: ball.position, id: 40}
output: {history_every: 50, snapshot_every: 0.5 ms}
"""


def box_walls(x, y):
    """A steel floor and four sides at +-x and +-y, as scene walls."""
    sides = [(f"-{x}, 0", "1, 0"), (f"{x}, 0", "-1, 0"), (f"0, -{y}", "0, 1"), (f"0, {y}", "0, -1")]
    return ("      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
            + "".join(f"      - {{name: box, type: plane, point: [{p}, 0], normal: [{n}, 0], "
                      "material: steel}\n" for p, n in sides))


POUR = GRAIN.format(0.3) + """name: pour
seed: 1
solver: {timestep: 4e-6 s, damping: {local: 0.3}, gravity: [0, 0, -9.81 m/s^2], duration: 0.2 s}
machine:
  plugin: scene
  params:
    walls:
WALLS_12    generate:
      - {region: {type: box, lo: [-12 mm, -12 mm, 0], hi: [12 mm, 12 mm, 80 mm]}, count: 800,
         radius: 1.2 mm, radius_max: 1.5 mm, material: grain}
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: contacts, quantity: contacts.count}
output: {history_every: 0.005 s, snapshot_every: 0.02 s}
""".replace("WALLS_12", box_walls("12 mm", "12 mm"))


RELEASE = "0.025 s" if LIGHT else "0.04 s"  # of the clumps, CLUMPS
CLUMPS = GRAIN.format(0.3) + """name: clumps
seed: 1
bonds:
  core: {model: parallel_bond, params: {kn: 1e9 Pa/m, ks: 1e9 Pa/m, tensile_strength: 1 MPa,
                                        shear_strength: 1 MPa}}
solver: {timestep: 3e-6 s, damping: {local: 0.1}, gravity: [0, 0, -9.81 m/s^2], duration: 0.05 s}
machine:
  plugin: scene
  params:
    walls:
WALLS_40    particles:
      - {template: stem, outer_diameter: 6 mm, wall_thickness: 2 mm, length: 8 mm, as: clump,
         bond: core, release: 0.04 s, material: grain, count: 2, velocity: [1.5 m/s, 0, 0],
         region: {type: box, lo: [-39 mm, -11 mm, 22 mm], hi: [-10 mm, 11 mm, 40 mm]}}
    generate:
      - {region: {type: box, lo: [-40 mm, -12 mm, 0], hi: [40 mm, 12 mm, 20 mm]}, count: 500,
         radius: 1.2 mm, radius_max: 1.5 mm, material: grain}
histories:
  - {name: t, quantity: time}
  - {name: ek, quantity: energy.kinetic}
  - {name: clumps, quantity: clumps.count}
  - {name: bonds, quantity: bonds.count}
  - {name: fragments, quantity: fragments.count}
output: {history_every: 0.002 s, snapshot_every: 0.01 s}
""".replace("WALLS_40", box_walls("40 mm", "12 mm")).replace("0.04 s", RELEASE).replace("0.05 s}", "0.03 s}" if LIGHT else "0.05 s}")


def lattice(path):
    r, s = 1e-3, 1.99e-3
    with open(path, "w") as f:
        f.write("x y z\n")
        for k in range(6):
            for j in range(8):
                for i in range(16 - k % 2):
                    f.write(f"{r + i * s + (k % 2) * 0.995e-3!r} {r + j * s!r} {r + k * s!r}\n")


# Ten balls bonded in a row, pulled at 0.5 m/s by the last; the middle bond (4-5,
# which the cut between two ranks crosses) is the weakest and breaks first.
def fibre():
    balls = "\n".join(
        f"      - {{position: [{0.3 * k:.1f} mm, 0, 0], radius: 0.15 mm, material: fibre, "
        f"velocity: [{0.5 if k == 9 else 0} m/s, 0, 0], fixed: {'true' if k in (0, 9) else 'false'}}}"
        for k in range(10))
    bonds = "\n".join(f"      - {{type: {'weak' if k == 4 else 'fibre'}, ids: [{k}, {k + 1}]}}"
                      for k in range(9))
    pb = "model: parallel_bond, params: {kn: 1e14 Pa/m, ks: 1e14 Pa/m, radius_multiplier: 1"
    return f"""hempdem: 1
name: fibre
materials:
  fibre: {{density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 1.0}}
contacts: [{{between: [fibre, fibre], model: linear}}]
bonds:
  fibre: {{{pb}, tensile_strength: 343 MPa, shear_strength: 343 MPa}}}}
  weak: {{{pb}, tensile_strength: 200 MPa, shear_strength: 200 MPa}}}}
solver: {{timestep: auto, damping: {{local: 0.7}}, gravity: [0, 0, 0], duration: 5e-5 s}}
machine:
  plugin: scene
  params:
    balls:
{balls}
    bonds:
{bonds}
histories:
  - {{name: ek, quantity: energy.kinetic}}
  - {{name: x5, quantity: ball.position, id: 5, component: x}}
  - {{name: bonds, quantity: bonds.count}}
  - {{name: broken, quantity: bonds.broken}}
  - {{name: ebond, quantity: energy.bond}}
output: {{history_every: 100, snapshot_every: 5000}}
"""


def snapshots(path):
    """Every snapshot's positions and velocities, rows in ball-id order."""
    out = []
    with h5py.File(path, "r") as f:
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            order = np.argsort(g["id"][()])
            out.append({k: g[k][()][order] for k in ("id", "position", "velocity")})
    return out


def histories(path):
    with h5py.File(path, "r") as f:
        return {k: f["histories"][k][()][:, 1] for k in f["histories"]}


class Domain(test_mpi.TmpDirCase):

    def run_ranks(self, cfg, out, ranks, debug=True):
        env = {"HEMPDEM_DEBUG_DOMAIN": "1", "OMP_NUM_THREADS": "1"} if debug else {}
        r = test_mpi.run([cfg, "--out", out], mpi=ranks, env=env)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary.get("ranks"), ranks)
        # rank 0 sent its ghosts' motion every step: at least one exchange per step
        comm = summary["rank0_communication"]
        self.assertGreaterEqual(comm["collective_calls"], summary["steps"])
        self.assertGreater(comm["bytes_sent"], 0)
        return r.stderr

    def test_sheared_bed_on_1_2_4_ranks(self):  # and on 2 ranks of 2 threads
        lattice(os.path.join(self.tmp, "lattice.txt"))
        cfg = self.write("shear.yaml", SHEAR)
        one = os.path.join(self.tmp, "shear1")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        s1, h1 = snapshots(os.path.join(one, "results.h5")), histories(os.path.join(one, "results.h5"))
        self.assertEqual(len(s1), 5)
        for ranks in (2,) if LIGHT else (2, 4):  # 4 ranks on 2 cores: slow under the sanitizers
            out = os.path.join(self.tmp, f"shear{ranks}")
            log = self.run_ranks(cfg, out, ranks)
            # balls did move between ranks at the rebuilds (the debug log counts them)
            moved = [int(m) for m in re.findall(r"rebuilt, (\d+) balls moved", log)]
            self.assertGreater(len(moved), 10, log)
            self.assertGreater(sum(moved), 50, log)
            sn, hn = snapshots(os.path.join(out, "results.h5")), histories(os.path.join(out, "results.h5"))
            self.assertEqual(len(sn), len(s1))
            for a, b in zip(s1, sn):
                self.assertTrue(np.array_equal(a["id"], b["id"]))  # every ball once
            # 0.5 ms (625 steps, after ~10 rebuilds with migration): round-off. Measured
            # 1e-15 m; losing the histories of migrating contacts gives 8e-6 m.
            self.assertLess(np.abs(s1[1]["position"] - sn[1]["position"]).max(), 1e-12)
            self.assertLess(np.abs(s1[1]["velocity"] - sn[1]["velocity"]).max(), 1e-9)
            for k in ("ek", "strain", "lid_fx", "damping"):
                scale = np.abs(h1[k]).max()
                self.assertLess(np.abs(h1[k][:11] - hn[k][:11]).max(), 1e-9 * scale, k)
            self.assertTrue(np.array_equal(h1["contacts"][:11], hn["contacts"][:11]))
            # 2 ms: the round-off has grown in the sheared bed (measured 2e-11 m)
            self.assertLess(np.abs(s1[-1]["position"] - sn[-1]["position"]).max(), 1e-8)
            self.assertLess(np.abs(h1["ball40.z"] - hn["ball40.z"]).max(), 1e-8)
        if not LIGHT:  # 2 ranks of 2 threads: the threads change no bit of the result
            out = os.path.join(self.tmp, "shear2x2")
            r = test_mpi.run([cfg, "--out", out], mpi=2,
                             env={"HEMPDEM_THREADS": "2", "OMP_NUM_THREADS": "2"})
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "summary.json")) as f:
                self.assertEqual(json.load(f)["threads"], 2)
            s2 = snapshots(os.path.join(self.tmp, "shear2", "results.h5"))
            for a, b in zip(s2, snapshots(os.path.join(out, "results.h5"))):
                self.assertTrue(np.array_equal(a["position"], b["position"]))
                self.assertTrue(np.array_equal(a["velocity"], b["velocity"]))

    def test_bond_across_ranks_breaks_once(self):
        cfg = self.write("fibre.yaml", fibre())
        one, two = os.path.join(self.tmp, "fibre1"), os.path.join(self.tmp, "fibre2")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        log = self.run_ranks(cfg, two, 2)
        self.assertRegex(log, r"step 0: rebuilt, 0 balls moved to another rank, 1 bonds across")
        self.assertEqual(len(re.findall(r"bond 4-5 broke across ranks", log)), 1, log)
        self.assertEqual(len(re.findall(r"broke across ranks", log)), 1, log)
        breaks = []
        for d in (one, two):
            with h5py.File(os.path.join(d, "results.h5"), "r") as f:
                breaks.append({k: f["bonds/breaks"][k][()] for k in ("time", "i", "j", "mode")})
        self.assertEqual(list(breaks[0]["i"]), [4])
        self.assertEqual(list(breaks[0]["j"]), [5])
        for k in breaks[0]:  # the same break at the same step
            self.assertTrue(np.array_equal(breaks[0][k], breaks[1][k]), k)
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        self.assertTrue(np.array_equal(h1["bonds"], h2["bonds"]))
        self.assertEqual(h2["bonds"][-1], 8)
        self.assertEqual(h2["broken"][-1], 1)
        for k in ("ek", "x5", "ebond"):
            self.assertLess(np.abs(h1[k] - h2[k]).max(), 1e-12 * np.abs(h1[k]).max(), k)

    @unittest.skipIf(LIGHT, "a long pour's statistics: the normal build runs it")
    def test_settled_pour_same_statistics(self):
        """800 balls poured into a box and settled (0.2 s, 50k steps): the runs part by
        round-off within a few thousand steps, then agree as two pours do."""
        cfg = self.write("pour.yaml", POUR)
        one, two = os.path.join(self.tmp, "pour1"), os.path.join(self.tmp, "pour2")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.run_ranks(cfg, two, 2, debug=False)
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        s1, s2 = snapshots(os.path.join(one, "results.h5")), snapshots(os.path.join(two, "results.h5"))
        # the same fill and the same free fall at first
        self.assertLess(np.abs(s1[1]["position"] - s2[1]["position"]).max(), 1e-12)
        for h in (h1, h2):  # settled: the kinetic energy fell by 100x from its peak
            self.assertLess(h["ek"][-1], 1e-2 * h["ek"].max())
        z1, z2 = s1[-1]["position"][:, 2].mean(), s2[-1]["position"][:, 2].mean()
        self.assertLess(abs(z2 / z1 - 1), 0.01)  # measured 0.03 %
        # the contacts still rise as the pile compacts (5 % from one sample to the next at
        # the end, 850 -> 1,400 over the last 0.06 s), so their last values part as the
        # runs do (measured 9 % and 12 % before and after a change of the chunks): compare
        # their means over the last 0.05 s (measured 2 % and 4 %)
        m1, m2 = h1["contacts"][-10:].mean(), h2["contacts"][-10:].mean()
        self.assertLess(abs(m2 / m1 - 1), 0.1)

    def test_shear_box_fill_on_two_ranks(self):
        """The direct shear box (a machine that moves walls by a servo on the wall loads)
        with its porosity fill growing: equal to round-off through the growth, and the
        stages change at the same steps."""
        with open(os.path.join(HERE, "configs", "checkpoint", "shear.yaml")) as f:
            cfg = f.read().replace(", checkpoint_every: 3000", "").replace(
                "solver: {damping", "solver: {timestep: 1e-6 s, damping").replace(
                "duration: 12 ms", "duration: 6 ms" if LIGHT else "duration: 11 ms")
        path = self.write("shear_box.yaml", cfg)
        one, two = os.path.join(self.tmp, "box1"), os.path.join(self.tmp, "box2")
        for out, ranks in ((one, 0), (two, 2)):  # both end before shearing, as intended
            r = test_mpi.run([path, "--out", out], mpi=ranks, env={"OMP_NUM_THREADS": "1"})
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("before shearing", r.stderr)
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        self.assertTrue(np.array_equal(h1["stage"], h2["stage"]))
        self.assertEqual(h2["stage"][-1], 1 if LIGHT else 2)  # fill -> settle (-> consolidate)
        # the first 1500 steps of the growing fill (measured 3e-15); the collisions of
        # the expansion amplify round-off 10x per 100 steps after that
        scale = np.abs(h1["ek"]).max()
        self.assertLess(np.abs(h1["ek"][:31] - h2["ek"][:31]).max(), 1e-12 * scale)

    def test_clumps_cross_ranks_whole(self):
        """Two stem clumps fly at 1.5 m/s along the cut axis over a bed of free balls, cross
        into the other rank's slab with all their 216 members, hit the far wall and are
        released into bonded clusters at 0.04 s. Up to the release the runs agree to
        round-off; the release and the bonds it installs happen once, on the clump's rank.
        (After the release the stems' members, bonded and touching at zero gap, part by
        1e-4 within 100 steps: so do two one-rank runs that only sort the balls differently.)"""
        cfg = self.write("clumps.yaml", CLUMPS)
        one, two = os.path.join(self.tmp, "clumps1"), os.path.join(self.tmp, "clumps2")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        log = self.run_ranks(cfg, two, 2)
        moved = [int(m) for m in re.findall(r"rebuilt, (\d+) balls moved", log)]
        self.assertGreaterEqual(max(moved), 216, log)  # a whole clump changed rank
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        for k in ("clumps", "bonds", "fragments"):
            self.assertTrue(np.array_equal(h1[k], h2[k]), k)
        self.assertEqual(list(h2["clumps"][[0, -1]]), [2, 0])  # released
        self.assertGreater(h2["bonds"][-1], 100)
        before = h1["t"] < float(RELEASE.split()[0])
        self.assertLess(np.abs(h1["ek"][before] - h2["ek"][before]).max(), 1e-12 * h1["ek"].max())
        s1, s2 = snapshots(os.path.join(one, "results.h5")), snapshots(os.path.join(two, "results.h5"))
        self.assertLess(np.abs(s1[3]["position"] - s2[3]["position"]).max(), 1e-12)  # 0.03 s

    def test_outlet_over_ranks(self):
        """The clumps and the balls they splash leave through an outlet plane: the same
        pieces at the same steps with the same masses as on one rank, counted once."""
        plane = "0" if LIGHT else "30 mm"  # the clumps reach it before the shorter run ends
        cfg = self.write("outlet.yaml", CLUMPS.replace(f" bond: core, release: {RELEASE},", "").replace(
            "histories:", f"outlets: [{{name: out, type: plane, point: [{plane}, 0, 0], normal: [1, 0, 0]}}]\n"
            "histories:\n  - {name: passed, quantity: outflow.out.mass}\n"
            "  - {name: balance, quantity: energy.balance}"))
        one, two = os.path.join(self.tmp, "outlet1"), os.path.join(self.tmp, "outlet2")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.run_ranks(cfg, two, 2)
        rec = []
        for d in (one, two):
            with h5py.File(os.path.join(d, "results.h5"), "r") as f:
                g = f["outflow/records"]
                cols = {k: g[k][()] for k in ("time", "id", "mass", "kind", "balls")}
            order = np.lexsort((cols["id"], cols["time"]))
            rec.append({k: v[order] for k, v in cols.items()})
        self.assertGreater(len(rec[0]["time"]), 20)
        self.assertEqual(list(rec[0]["kind"]).count(1), 2)  # both clumps left too (HDEM_PIECE_CLUMP)
        for k in ("time", "id", "kind", "balls"):
            self.assertTrue(np.array_equal(rec[0][k], rec[1][k]), k)
        self.assertLess(np.abs(rec[0]["mass"] - rec[1]["mass"]).max(), 1e-15)
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        self.assertLess(np.abs(h1["passed"] - h2["passed"]).max(), 1e-12 * h1["passed"].max())
        # the books balance alike (a sum of terms of 1e-2 J: round-off of 1e-14 J)
        self.assertLess(np.abs(h1["balance"] - h2["balance"]).max(), 1e-12)
        with open(os.path.join(two, "summary.json")) as f:
            res = json.load(f)["results"]
        self.assertAlmostEqual(res["outflow.out.mass"]["value"], rec[0]["mass"].sum(), places=15)
        self.assertEqual(res["outflow.out.count"]["value"], len(rec[0]["time"]))

    def test_separator_on_two_ranks(self):
        """The vibratory separator of thesis chapter 6 (mixture 1, a quarter of its 20 g
        feed of clumps and balls, dropped onto the screen) on 2 ranks: it sums its view of the balls over
        the ranks (host->sum), so the mass above and through the screen is the one-rank
        mass to round-off while the feed falls onto the screen and starts to pass."""
        # the drop variant: while the feed falls apart, the runs stay equal to round-off
        # (a pile in contact from the start parts as granular flow does within 0.08 s)
        with open(os.path.join(HERE, "..", "configs", "thesis", "ch6_separator_drop.yaml")) as f:
            text = f.read()
        text = text[:text.index("sweep:")]
        for a, b in (("mass_scale: 0.2", "mass_scale: 0.02" if LIGHT else "mass_scale: 0.05"), ("settle_time: 0.2 s", "settle_time: 0.04 s"),
                     ("  duration: 1.2 s", "  duration: 0.05 s" if LIGHT else "  duration: 0.08 s"), ("history_every: 0.01 s", "history_every: 0.004 s"),
                     ("report_times: [0.5 s, 1.0 s]", "report_times: [0.02 s, 0.04 s]")):
            self.assertIn(a, text)
            text = text.replace(a, b)
        cfg = self.write("separator.yaml", text)
        one, two = os.path.join(self.tmp, "sep1"), os.path.join(self.tmp, "sep2")
        r = test_mpi.run([cfg, "--out", one])
        self.assertEqual(r.returncode, 0, r.stderr)
        self.run_ranks(cfg, two, 2)
        h1, h2 = histories(os.path.join(one, "results.h5")), histories(os.path.join(two, "results.h5"))
        if not LIGHT:
            self.assertGreater(h1["mass_passed"][-1], 0)  # some passed the screen
        for k in ("mass_passed", "mass_on_screen", "domain.mass"):
            # light runs end before any mass passes: zero on both is equal too
            self.assertLessEqual(np.abs(h1[k] - h2[k]).max(), 1e-12 * np.abs(h1[k]).max(), k)
        res = []
        for d in (one, two):
            with open(os.path.join(d, "summary.json")) as f:
                res.append(json.load(f)["results"])
        for k in ("mass_passed", "passed_fraction", "feed_mass"):
            self.assertAlmostEqual(res[0][k]["value"], res[1][k]["value"], delta=1e-12 * res[0][k]["value"] + 1e-18)

    def test_refused_with_a_reason(self):
        tensile = self.write("tensile.yaml", test_mpi.FIBRE)
        r = test_mpi.run([tensile, "--out", os.path.join(self.tmp, "refused")], mpi=2)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("machine tensile_tester does not declare that it can run over 2 MPI ranks",
                      r.stderr)
        self.assertIn("run it without mpirun", r.stderr)
        ck = self.write("ck.yaml", SHEAR.replace("output: {", "output: {checkpoint_every: 100, "))
        lattice(os.path.join(self.tmp, "lattice.txt"))
        r = test_mpi.run([ck, "--out", os.path.join(self.tmp, "refused2")], mpi=2)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("does not support checkpoints yet", r.stderr)


if __name__ == "__main__":
    test_mpi.HEMPDEM = os.path.abspath(sys.argv.pop(1))
    version = subprocess.run([test_mpi.HEMPDEM, "--version"], capture_output=True, text=True).stdout
    if test_mpi.MPIRUN is None or "MPI" not in version:
        print("skipped: " + ("no mpirun" if test_mpi.MPIRUN is None else "hempdem built without MPI"))
        sys.exit(77)
    unittest.main()
