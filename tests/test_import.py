#!/usr/bin/env python3
"""Starting a new experiment from a saved state (issue 19): the scene
machine's `import: [{from: ...}]`. A small bed (configs/import/bed.yaml) is
poured once; restart.yaml starts from its last snapshot (results.h5) and from
its checkpoint.h5: positions, velocities, spins, radii and materials equal the
saved ones bit for bit; bad entries are located errors naming the key and the
fix.

Usage: test_import.py HEMPDEM_EXECUTABLE TEST_PLUGIN_DIR (run by meson test)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

HEMPDEM = None
HERE = os.path.dirname(os.path.abspath(__file__))
BED = os.path.join(HERE, "configs", "import", "bed.yaml")
RESTART = os.path.join(HERE, "configs", "import", "restart.yaml")
FIELDS = ["position", "velocity", "angular_velocity", "radius", "material"]


def hempdem(*args):
    return subprocess.run([HEMPDEM, *args], capture_output=True, text=True, errors="replace",
                          timeout=300)


class Import(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.bed = os.path.join(cls.tmp.name, "bed")
        r = hempdem("run", BED, "-t", "1", "--quiet", "--set", f"output.dir={cls.bed}")
        assert r.returncode == 0, r.stderr
        with h5py.File(os.path.join(cls.bed, "results.h5")) as f:
            cls.last = sorted(f["snapshots"])[-1]
            cls.saved = {k: f["snapshots"][cls.last][k][:] for k in FIELDS}
            cls.first = {k: f["snapshots/000001"][k][:] for k in FIELDS}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def restart(self, entry, name, *sets):
        out = os.path.join(self.tmp.name, name)
        r = hempdem("run", RESTART, "-t", "1", "--quiet", "--set", f"output.dir={out}",
                    "--set", f"machine.params.import=[{entry}]",
                    *[a for x in sets for a in ("--set", x)])
        return r, out

    def imported(self, out):
        with h5py.File(os.path.join(out, "results.h5")) as f:
            g = f["snapshots/000000"]
            order = np.argsort(g["id"][:])  # the balls in the order they were saved
            return {k: g[k][:][order] for k in FIELDS}

    def check_equal(self, got, want):
        for k in FIELDS:
            self.assertTrue(np.array_equal(got[k], want[k]), k)

    def test_results_last_snapshot(self):
        r, out = self.restart(f"{{from: {self.bed}}}", "last", "solver.max_steps=5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_equal(self.imported(out), self.saved)

    def test_results_snapshot_index(self):
        r, out = self.restart(f"{{from: {self.bed}/results.h5, snapshot: 1}}", "one",
                              "solver.max_steps=5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_equal(self.imported(out), self.first)

    def test_checkpoint_with_contacts(self):
        r, out = self.restart(f"{{from: {self.bed}/checkpoint.h5, contacts: true}}", "ck",
                              "solver.max_steps=5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.check_equal(self.imported(out), self.saved)

    def test_contact_history_continues_the_run(self):
        """With contacts: true the imported bed goes on as the saved run itself
        does when resumed (same time step, same damping): 50 steps later every
        position and velocity agree to round-off, while without the contact
        history the shear springs start from zero and the velocities differ."""
        with open(os.path.join(self.bed, "summary.json")) as f:
            s = json.load(f)
        ref = os.path.join(self.tmp.name, "ref")
        shutil.copytree(self.bed, ref)
        r = hempdem("run", "--resume", ref, "-t", "1", "--quiet", "--set",
                    "solver.duration=10 s", "--set", f"solver.max_steps={s['steps'] + 50}")
        self.assertEqual(r.returncode, 0, r.stderr)
        runs = {}
        for contacts in ("true", "false"):
            r, out = self.restart(f"{{from: {self.bed}/checkpoint.h5, contacts: {contacts}}}",
                                  "hist_" + contacts, "solver.max_steps=50",
                                  f"solver.timestep={s['timestep_s']!r} s",
                                  "solver.damping.local=0.7")
            self.assertEqual(r.returncode, 0, r.stderr)
            runs[contacts] = out

        def last(out):
            with h5py.File(os.path.join(out, "results.h5")) as f:
                g = f["snapshots"][sorted(f["snapshots"])[-1]]
                return g["id"][:], g["position"][:], g["velocity"][:]

        with h5py.File(os.path.join(self.bed, "results.h5")) as f:
            saved_id, saved_x = f["snapshots"][self.last]["id"][:], self.saved["position"]
        rid, rx, rv = last(ref)
        ref_by_id = {i: k for k, i in enumerate(rid)}
        dv = {}
        for contacts, out in runs.items():
            with h5py.File(os.path.join(out, "results.h5")) as f:
                g0 = f["snapshots/000000"]
                # an imported ball is the saved ball at its very position
                d = ((g0["position"][:][:, None, :] - saved_x[None, :, :]) ** 2).sum(-1)
                self.assertEqual(d.min(1).max(), 0.0)
                old_of_new = dict(zip(g0["id"][:], saved_id[d.argmin(1)]))
            i, x, v = last(out)
            k = [ref_by_id[old_of_new[n]] for n in i]
            dv[contacts] = np.abs(v - rv[k]).max()
            if contacts == "true":
                self.assertLess(np.abs(x - rx[k]).max(), 1e-15)
        self.assertLess(dv["true"], 1e-12)
        self.assertGreater(dv["false"], 1e-4)

    def test_checkpoint_of_format_1(self):
        """A checkpoint of format 1 (neighbor/remap where format 2 keeps the lists' balls
        by id, neighbor/built_id; tests/test_checkpoint.py Format1) imports with its
        contact history as the same state in format 2 does: the same run bit for bit."""
        ck = os.path.join(self.bed, "checkpoint.h5")
        old = os.path.join(self.tmp.name, "format1.h5")
        shutil.copy(ck, old)
        with h5py.File(old, "r+") as f:
            index = {int(i): k for k, i in enumerate(f["balls/id"][:])}
            built = f["neighbor/built_id"][:]
            remap = np.array([index.get(int(i), -1) for i in built], dtype=np.int64)
            del f["neighbor/built_id"]
            if not np.array_equal(remap, np.arange(len(remap))):  # as format 1 wrote it
                f.create_dataset("neighbor/remap", data=remap)
            f.attrs["layout"] = f.attrs["layout"].replace("format 2:", "format 1:")
        runs = []
        for name, path in (("f2", ck), ("f1", old)):
            r, out = self.restart(f"{{from: {path}, contacts: true}}", "ck_" + name,
                                  "solver.max_steps=50", "solver.damping.local=0.7")
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(os.path.join(out, "results.h5")) as f:
                g = f["snapshots"][sorted(f["snapshots"])[-1]]
                runs.append([f["histories/ek"][:], f["histories/floor_force"][:],
                             g["position"][:], g["velocity"][:]])
        for a, b in zip(*runs):
            self.assertTrue(np.array_equal(a, b))
        self.assertGreater(np.abs(runs[0][1][:, 1]).max(), 0.0)  # the bed presses on the floor

    def test_offset_and_rename(self):
        r, out = self.restart(
            f"{{from: {self.bed}, offset: [0, 0, 1 mm], materials: {{grain: sand}}}}", "off",
            "solver.max_steps=5",
            "materials.sand={density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}",
            "contacts=[{between: [sand, sand], model: linear}, {between: [sand, steel], "
            "model: linear}]")
        self.assertEqual(r.returncode, 0, r.stderr)
        got = self.imported(out)
        np.testing.assert_array_equal(got["position"][:, 2], self.saved["position"][:, 2] + 1e-3)
        with h5py.File(os.path.join(out, "results.h5")) as f:
            names = [s.decode() if isinstance(s, bytes) else s for s in f["materials"][:]]
        self.assertTrue(all(names[m] == "sand" for m in got["material"]))

    def bad(self, entry, *needles):
        r, _ = self.restart(entry, "bad", "solver.max_steps=5")
        self.assertNotEqual(r.returncode, 0)
        self.assertRegex(r.stderr, r"\S+:\d+:\d+: error:")
        for n in needles:
            self.assertIn(n, r.stderr)

    def test_bad_inputs(self):
        self.bad(f"{{from: {self.tmp.name}/nothing}}", "from", "no file")
        self.bad(f"{{from: {self.bed}, snapshot: 99}}", "snapshot", "has no snapshot 99",
                 "0 .. ")
        self.bad(f"{{from: {self.bed}, contacts: true}}", "contacts", "checkpoint.h5")
        self.bad(f"{{from: {self.bed}, materials: {{grain: sand}}}}", "materials", "'sand'",
                 "declare materials.sand")
        self.bad(f"{{from: {self.bed}/checkpoint.h5, snapshot: 2}}", "snapshot")


if __name__ == "__main__":
    HEMPDEM = os.path.abspath(sys.argv.pop(1))
    sys.argv.pop(1)
    unittest.main()
