#!/usr/bin/env python3
"""The inputs the fuzzer (tests/fuzz, tools/fuzz) once crashed on, replayed
through `hempdem check`: each must give a verdict (exit 0 or 2), never a
crash, and under the sanitizers (build-asan) no runtime error.

Usage: test_fuzz_regressions.py HEMPDEM_EXECUTABLE (run by meson test)."""
import glob
import os
import subprocess
import sys
import unittest

HEMPDEM = None
HERE = os.path.dirname(os.path.abspath(__file__))


class Regressions(unittest.TestCase):
    def test_replay(self):
        files = sorted(glob.glob(os.path.join(HERE, "fuzz", "regressions", "*.yaml")))
        self.assertGreater(len(files), 0)
        for path in files:
            with self.subTest(file=os.path.basename(path)):
                r = subprocess.run([HEMPDEM, "check", path, "--quiet"], capture_output=True,
                                   text=True, errors="replace", timeout=120,
                                   env=dict(os.environ, HEMPDEM_MEMORY_LIMIT="67108864"))
                self.assertIn(r.returncode, (0, 2), r.stderr)
                self.assertNotIn("runtime error", r.stderr)
                self.assertNotIn("Sanitizer", r.stderr)
                if r.returncode == 2:
                    self.assertIn("error: ", r.stderr)


if __name__ == "__main__":
    HEMPDEM = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
