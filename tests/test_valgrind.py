#!/usr/bin/env python3
"""valgrind memcheck on a short run, a check and a picture: no invalid read
or write, no use of uninitialised memory and no leak of ours (library
internals that live until exit: tools/sanitizers/valgrind.supp). About 30 s.

Usage: test_valgrind.py VALGRIND HEMPDEM_EXECUTABLE SOURCE_ROOT (run by meson test)."""
import os
import subprocess
import sys
import tempfile
import unittest

VALGRIND = HEMPDEM = ROOT = None


def memcheck(*args):
    supp = os.path.join(ROOT, "tools", "sanitizers", "valgrind.supp")
    return subprocess.run([VALGRIND, "--error-exitcode=99", "--leak-check=full",
                           "--errors-for-leak-kinds=definite,indirect,possible",
                           f"--suppressions={supp}", "--num-callers=30", HEMPDEM, *args],
                          capture_output=True, text=True, errors="replace", timeout=300)


class Memcheck(unittest.TestCase):
    def test_run_check_plot(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "pour")
            r = memcheck("run", os.path.join(ROOT, "configs", "examples", "pour.yaml"),
                         "--set", "solver.duration=0.004 s",
                         "--set", "machine.params.generate[0].count=150",
                         "--set", "output.snapshot_every=0.002 s", "--set", "output.vtk=true",
                         "--out", out, "--quiet", "--threads", "2")
            self.assertEqual(r.returncode, 0, r.stderr[-6000:])
            r = memcheck("check", os.path.join(ROOT, "configs", "thesis",
                                                "ch5_hammermill_quick.yaml"), "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr[-6000:])
            r = memcheck("plot", out, "ek", "-o", os.path.join(tmp, "ek.png"))
            self.assertEqual(r.returncode, 0, r.stderr[-6000:])


if __name__ == "__main__":
    VALGRIND, HEMPDEM, ROOT = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3]
    del sys.argv[1:4]
    unittest.main(verbosity=2)
