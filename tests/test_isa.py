#!/usr/bin/env python3
"""The instruction-set paths give the same bits (issue 20, docs/performance.md "The widest
vectors of the machine at hand"): the HDEM_HOT loops are compiled for the x86-64 baseline,
AVX2 (x86-64-v3) and AVX-512 (x86-64-v4) and the loader picks the best the CPU has. The
build gives a second executable, hempdem-baseline, whose HDEM_HOT files are compiled with
-DHDEM_NO_CLONES (the baseline only; every other object is hempdem's own), and baseline
copies of the contact models in tests/isa/ of the build tree. Each experiment runs with
hempdem (the path the CPU picks) and with hempdem-baseline and the baseline plugins
(--plugin-path, which shadows the build tree's), on 1 and 2 threads; every dataset and
attribute of results.h5 (its creation time and stored YAML aside) and summary.json's
results, histories, steps and status must agree bit for bit.

That the comparison is between two different paths is checked, not assumed: the CPU has
x86-64-v3 at least (tests/isa/isa-level asks GCC's CPU detection, which the clones'
resolver uses; else both runs take the baseline code and the test is skipped); the
symbols of hempdem and of the tree's contact models include clones for x86-64-v3 and v4,
those of hempdem-baseline and of the baseline plugins none (a file with HDEM_HOT missing
from core_hot_sources in core/meson.build would leave clones in hempdem-baseline); every
plugin with HDEM_HOT has a baseline copy; each copied file is compiled with the tree's
code-generation flags (compile_commands.json) and -DHDEM_NO_CLONES, nothing else; and the
dynamic loader's log (LD_DEBUG=files) of every baseline run shows the baseline plugins
opened and none of the tree's contact models, that of every hempdem run the tree's.

Experiments (tests/configs/isa/, tests/configs/checkpoint/): a Hertz-Mindlin bed with
rolling resistance (epsd) in a cylinder wall on a floor, growing (radius expansion); a
linear bed with dashpots and rolling resistance (cdt) falling into a box of five planes;
a parallel-bonded fibre pulled until its bonds break (tensile_tester, run to its end).

Usage: test_isa.py HEMPDEM HEMPDEM_BASELINE BASELINE_PLUGIN_DIR ISA_LEVEL (by meson test)
       test_isa.py --skip REASON (a build without clones: exits 77, meson's skip)"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_checkpoint import datasets  # noqa: E402  (every dataset and attribute of results.h5)

HEMPDEM = None
BASELINE = None
BASELINE_PLUGINS = None
HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = ("linear", "hertz_mindlin", "parallel_bond")  # the plugins with HDEM_HOT loops
EXPERIMENTS = {
    "hertz": (os.path.join(HERE, "configs", "isa", "hertz.yaml"),),
    "linear": (os.path.join(HERE, "configs", "isa", "linear.yaml"),),
    "bonds": (os.path.join(HERE, "configs", "checkpoint", "tensile.yaml"),),
}
# GCC names the versions of a target_clones function NAME.arch_x86_64_v3, NAME.default, ...
# (a numbered suffix for some, NAME.arch_x86_64_v3.0)
CLONE = re.compile(r"^(\S+)\.arch_x86_64_v([34])(?:\.\d+)?$")
LOADED = re.compile(r"file=(\S+\.so)\s+\[\d+\];\s+generating link map")


def clones(path):
    """{(function, level)} of the target_clones versions among path's symbols."""
    r = subprocess.run(["nm", path], capture_output=True, text=True, check=True)
    out = set()
    for line in r.stdout.splitlines():
        m = CLONE.match(line.split()[-1]) if line.split() else None
        if m:
            out.add((m.group(1), m.group(2)))
    return out


def run(exe, config, out, threads, *extra):
    """Runs config into out with LD_DEBUG=files; returns the .so files the loader opened."""
    env = dict(os.environ, LD_DEBUG="files")
    r = subprocess.run([exe, "run", "-q", "-t", str(threads), config[0], *config[1:],
                        "--out", out, *extra], capture_output=True, text=True,
                       errors="replace", env=env, timeout=300)
    log = [ln for ln in r.stderr.splitlines() if not re.match(r"^\s*\d+:", ln)]
    if r.returncode != 0:
        raise AssertionError(f"{exe} exited {r.returncode}:\n" + "\n".join(log[-30:]))
    return {os.path.realpath(m.group(1)) for m in LOADED.finditer(r.stderr)}


def same_bits(x, y):
    """x and y are the same bits (a float's sign of zero and NaN payload included)."""
    x, y = np.asarray(x), np.asarray(y)
    if x.shape != y.shape or x.dtype != y.dtype:
        return False
    if x.dtype.kind in "OU":  # variable-length and unicode strings
        return np.array_equal(x, y)
    return x.tobytes() == y.tobytes()


def first_difference(x, y):
    x, y = np.asarray(x), np.asarray(y)
    if x.shape != y.shape:
        return f"shapes {x.shape} and {y.shape}"
    if x.dtype.kind != "f":
        return f"{x!r} and {y!r}"[:400]
    bad = np.argwhere(~((x == y) | (np.isnan(x) & np.isnan(y))))
    if not len(bad):
        return "the sign of a zero or the payload of a NaN"
    i = tuple(bad[0])
    return (f"{len(bad)} of {x.size} values, first at {i}: {x[i]!r} and {y[i]!r} "
            f"(relative {abs(x[i] - y[i]) / max(abs(x[i]), abs(y[i]), 1e-300):.3g})")


class Paths(unittest.TestCase):
    """The two executables really take two different paths."""

    def test_dispatched_build_has_the_clones(self):
        found = clones(HEMPDEM)
        self.assertTrue({f for f, v in found if v == "3"}, "no x86-64-v3 clone in hempdem")
        self.assertTrue({f for f, v in found if v == "4"}, "no x86-64-v4 clone in hempdem")
        for name in MODELS:
            so = os.path.join(os.path.dirname(HEMPDEM), "contact_models", name, name + ".so")
            self.assertTrue(clones(so), f"no clone in {so}")

    def test_baseline_build_has_none(self):
        self.assertEqual(clones(BASELINE), set(), "clones in hempdem-baseline: a core file "
                         "with HDEM_HOT is missing from core_hot_sources (core/meson.build)")
        for name in MODELS:
            so = os.path.join(BASELINE_PLUGINS, name + ".so")
            self.assertEqual(clones(so), set(), so)


    def test_baseline_compiled_like_the_tree(self):
        """Each file of the baseline copies is compiled with the flags the tree compiles it
        with (code generation: -f, -m, -O, -D, -U, -std, -g) and -DHDEM_NO_CLONES."""
        build = os.path.dirname(HEMPDEM)
        with open(os.path.join(build, "compile_commands.json")) as f:
            commands = json.load(f)
        isa_dir = os.path.relpath(BASELINE_PLUGINS, build) + os.sep

        def flags(entry):
            args = shlex.split(entry["command"])
            return {a for a in args[1:] if a.startswith(("-f", "-m", "-O", "-D", "-U", "-std", "-g"))
                    and not a.startswith("-fdiagnostics")}

        by_file = {}
        for e in commands:
            path = os.path.realpath(os.path.join(e["directory"], e["file"]))
            baseline = e["output"].startswith(isa_dir) if "output" in e else isa_dir in e["command"]
            by_file.setdefault(path, {}).setdefault(baseline, []).append(flags(e))
        copied = {p: v for p, v in by_file.items() if True in v and not p.endswith("commit.c")
                  and not p.endswith("isa-level.c")}
        self.assertEqual(sorted(os.path.basename(p) for p in copied),
                         sorted(["forces.c", "neighbor.c", "sim.c"] + [m + ".c" for m in MODELS]))
        for path, v in copied.items():
            self.assertEqual(len(v.get(False, [])), 1, f"{path}: not one tree compile")
            tree, base = v[False][0], v[True][0]
            self.assertEqual(base - tree, {"-DHDEM_NO_CLONES"}, path)
            self.assertEqual(tree - base, set(), path)

    def test_every_hot_plugin_has_a_baseline_copy(self):
        """The plugins of the tree with HDEM_HOT loops are the contact models tests/isa
        copies (a machine with one would run its clones in both executables)."""
        root = os.path.dirname(HERE)
        hot = set()
        for top in ("contact_models", "machines"):
            for d, _, files in os.walk(os.path.join(root, top)):
                for f in files:
                    if f.endswith((".c", ".h")):
                        with open(os.path.join(d, f), errors="replace") as src:
                            if re.search(r"^\s*HDEM_HOT\b", src.read(), re.M):
                                hot.add(os.path.relpath(d, root).split(os.sep)[1])
        self.assertEqual(hot, set(MODELS))


class SameBits(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="hempdem-isa-")
        cls.addClassCleanup(shutil.rmtree, cls.tmp, ignore_errors=True)
        cls.tree_models = {os.path.realpath(os.path.join(os.path.dirname(HEMPDEM),
                                                         "contact_models", n, n + ".so"))
                           for n in MODELS}
        cls.base_models = {os.path.realpath(os.path.join(BASELINE_PLUGINS, n + ".so"))
                           for n in MODELS}

    def compare(self, name, threads):
        config = EXPERIMENTS[name]
        a = os.path.join(self.tmp, f"{name}-{threads}-dispatched")
        b = os.path.join(self.tmp, f"{name}-{threads}-baseline")
        loaded_a = run(HEMPDEM, config, a, threads)
        loaded_b = run(BASELINE, config, b, threads, "--plugin-path", BASELINE_PLUGINS)
        # the runs used the plugins they should
        self.assertLessEqual(self.tree_models, loaded_a)
        self.assertFalse(self.base_models & loaded_a)
        self.assertLessEqual(self.base_models, loaded_b, "baseline plugins not loaded")
        self.assertFalse(self.tree_models & loaded_b, "the tree's contact models were loaded")

        da, db = datasets(os.path.join(a, "results.h5")), datasets(os.path.join(b, "results.h5"))
        self.assertEqual(sorted(da), sorted(db))
        differ = [f"{k}: {first_difference(da[k], db[k])}" for k in sorted(da)
                  if not same_bits(da[k], db[k])]
        if differ:
            self.fail(f"{name}, {threads} thread(s): the dispatched and the baseline path differ "
                      f"in {len(differ)} of {len(da)} datasets and attributes:\n  " +
                      "\n  ".join(differ[:12]))
        with open(os.path.join(a, "summary.json")) as f:
            sa = json.load(f)
        with open(os.path.join(b, "summary.json")) as f:
            sb = json.load(f)
        self.assertEqual(sa["status"], "completed")
        print(f"\n  {name}, {threads} thread(s): {len(da)} datasets and attributes, the same bits",
              end=" ", flush=True)
        for k in ("status", "error", "steps", "timestep_s", "simulated_time_s", "balls", "bonds",
                  "contacts_final", "results", "histories", "warnings"):
            self.assertEqual(sa.get(k), sb.get(k), f"summary.json {k}")
        return sa, da

    def test_hertz_bed(self):
        for threads in (1, 2):
            s, d = self.compare("hertz", threads)
            # a bed, not a gas: up to 1.2 contacts a ball as it grows
            self.assertGreater(np.max(d["histories/contacts"][:, 1]), s["balls"])

    def test_linear_bed_with_walls(self):
        for threads in (1, 2):
            s, d = self.compare("linear", threads)
            self.assertGreater(np.max(d["histories/contacts"][:, 1]), s["balls"])
            self.assertGreater(np.max(np.abs(d["histories/floor_force.z"][:, 1])), 0)

    def test_parallel_bonds_break(self):
        for threads in (1, 2):
            s, d = self.compare("bonds", threads)
            self.assertGreater(s["results"]["broken_bonds"]["value"], 0)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--skip":
        print("SKIP:", sys.argv[2])
        sys.exit(77)
    HEMPDEM, BASELINE, BASELINE_PLUGINS, LEVEL = (os.path.abspath(p) for p in sys.argv[1:5])
    level = subprocess.run([LEVEL], capture_output=True, text=True, check=True).stdout.strip()
    if level == "default":
        print("SKIP: this CPU has not x86-64-v3: the loader picks the baseline clone, so both "
              "executables run the same code")
        sys.exit(77)
    print("the path the loader picks on this CPU:", level)
    unittest.main(argv=sys.argv[:1] + sys.argv[5:], verbosity=2)
