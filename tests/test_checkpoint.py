#!/usr/bin/env python3
"""Checkpoints, stops and `hempdem run --resume` (issue 8): a run stopped
(--stop-at-step, SIGINT, kill -9) and resumed from its checkpoint.h5 gives
bit for bit what the same run gives in one go: every dataset of results.h5
(histories, snapshots, bonds, breaks, walls, /summary attributes) compared
with numpy.array_equal, and summary.json's results, histories, steps and
status.

Usage: test_checkpoint.py HEMPDEM_EXECUTABLE TEST_PLUGIN_DIR (run by meson test)."""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_cli import NAN_AT_500  # noqa: E402

HEMPDEM = None
TEST_PLUGINS = None
HERE = os.path.dirname(os.path.abspath(__file__))
TENSILE = os.path.join(HERE, "configs", "checkpoint", "tensile.yaml")
SHEAR = os.path.join(HERE, "configs", "checkpoint", "shear.yaml")
SCENE = os.path.join(HERE, "configs", "checkpoint", "scene.yaml")
POUR = os.path.join(HERE, "configs", "checkpoint", "pour.yaml")
FACTORY = os.path.join(HERE, "configs", "checkpoint", "factory.yaml")
THREADS = "2"
SLOW = "machine.params.pull_velocity=0.1 m/s"  # ~86000 steps: time to send a signal


def hempdem(*args):
    return subprocess.run([HEMPDEM, *args], capture_output=True, text=True, errors="replace",
                          timeout=300)


def run(config, out, *extra):
    return hempdem("run", "-q", "-t", THREADS, config, "--out", out, *extra)


def resume(out, *extra):
    return hempdem("run", "-q", "-t", THREADS, "--resume", out, *extra)


def datasets(path):
    """{path: array} of every dataset and {path@attr: value} of every attribute
    (the stored YAML and the file's creation time aside) of an HDF5 file."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
            for k, v in obj.attrs.items():
                if k != "yaml":
                    out[f"{name}@{k}"] = v
        f.visititems(visit)
        for k, v in f.attrs.items():
            if k != "created":
                out[f"@{k}"] = v
    return out


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


class Base(unittest.TestCase):
    def assertSameRun(self, a, b):
        """results.h5 and summary.json of runs a and b agree bit for bit;
        returns the number of datasets and attributes compared."""
        da, db = datasets(os.path.join(a, "results.h5")), datasets(os.path.join(b, "results.h5"))
        self.assertEqual(sorted(da), sorted(db))
        for k in da:
            self.assertTrue(np.array_equal(da[k], db[k]), f"{k} differs:\n{da[k]}\n{db[k]}")
        sa, sb = summary(a), summary(b)
        for k in ("status", "error", "steps", "timestep_s", "simulated_time_s", "balls", "bonds",
                  "contacts_final", "results", "histories", "warnings"):
            self.assertEqual(sa.get(k), sb.get(k), f"summary.json {k}")
        return len(da)

    def full_and_stopped(self, tmp, config, step):
        """Runs `config` in one go into tmp/full and stopped after `step` into
        tmp/part; returns both directories."""
        full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
        r = run(config, full)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run(config, part, "--stop-at-step", str(step))
        self.assertEqual(r.returncode, 130, r.stderr)
        return full, part


class StopAndResume(Base):
    def test_tensile_bonds_break_after_resume(self):
        """(a) Stopped at step 5000, long before the first bond breaks (step ~17300),
        resumed: the breaks, the loading curve and the final state are the same."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = self.full_and_stopped(tmp, TENSILE, 5000)
            s = summary(part)
            self.assertEqual((s["status"], s["steps"]), ("stopped", 5000))
            self.assertEqual(s["bonds"], 10)  # nothing broken yet
            # a new run into it would lose the stopped run: refused, the files untouched
            before = {f: os.path.getmtime(os.path.join(part, f)) for f in os.listdir(part)}
            r = run(TENSILE, part)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(f"hempdem run --resume {part}, or run again into it with --overwrite",
                          r.stderr)
            self.assertEqual(before, {f: os.path.getmtime(os.path.join(part, f))
                                      for f in os.listdir(part)})
            r = resume(part)
            self.assertEqual(r.returncode, 0, r.stderr)
            s = summary(part)
            self.assertEqual(s["status"], "completed")
            self.assertGreater(s["results"]["broken_bonds"]["value"], 0)
            self.assertGreater(s["results"]["failure_time"]["value"], 5000 * s["timestep_s"])
            n = self.assertSameRun(full, part)
            self.assertGreater(n, 300)
            with h5py.File(os.path.join(part, "results.h5"), "r") as f:
                self.assertIn("breaks", f["bonds"])
            # resuming a completed run is refused
            r = resume(part)
            self.assertEqual(r.returncode, 2)
            self.assertIn("completed already", r.stderr)

    def test_shear_box_across_stage_changes(self):
        """(b) Stopped twice (step 4000 while the specimen grows, 7000 while it
        settles) and resumed across both stage changes (4550, 9100)."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
            r = run(SHEAR, full)
            self.assertIn("before shearing", r.stderr)  # ends in consolidation: "failed"
            r = run(SHEAR, part, "--stop-at-step", "4000")
            self.assertEqual(r.returncode, 130, r.stderr)
            r = resume(part, "--stop-at-step", "7000")
            self.assertEqual(r.returncode, 130, r.stderr)
            self.assertEqual(summary(part)["steps"], 7000)
            r = resume(part)
            self.assertEqual(r.returncode, 1, r.stderr)
            with h5py.File(os.path.join(part, "results.h5"), "r") as f:
                stage = f["histories/stage"][:, 1]
            self.assertEqual(sorted(set(stage)), [0, 1, 2])
            self.assertGreater(self.assertSameRun(full, part), 200)

    def test_scene_clumps_release_growth_outflow(self):
        """The scene machine: growing balls, clumps released into bonded clusters
        after the resume (the release bonds land in arrays restored empty), a
        moving wall and an outlet recording pieces before and after the stop."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = self.full_and_stopped(tmp, SCENE, 1500)
            self.assertEqual(summary(part)["bonds"], 0)
            r = resume(part)
            self.assertEqual(r.returncode, 0, r.stderr)
            s = summary(part)
            self.assertGreater(s["bonds"], 0)
            self.assertGreater(s["results"]["outflow.passed.count"]["value"], 0)
            self.assertGreater(self.assertSameRun(full, part), 300)

    def test_damped_pour_over_several_chunks(self):
        """A bed with several pair chunks (slots for the partners in later chunks,
        per-chunk sums of the damping work) resumes bit for bit."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = self.full_and_stopped(tmp, POUR, 700)
            # more list entries than two chunks of 2048: the sums run over chunks
            self.assertGreater(summary(full)["memory"]["neighbor_entries"], 2 * 2048)
            r = resume(part)
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(os.path.join(part, "results.h5"), "r") as f:
                damping = f["histories/damping"][:, 1]
            self.assertGreater(damping[-1], 0.0)
            self.assertGreater(self.assertSameRun(full, part), 10)

    def test_completed_run_continued_with_a_new_end(self):
        """A completed run goes on with --resume DIR --set solver.duration=...:
        it ends as the run done to the new end in one go (the closing sample
        and snapshot of the first end are cut back); other keys are refused."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = os.path.join(tmp, "full"), os.path.join(tmp, "part")
            # without checkpoints a completed run keeps no state to go on from
            r = run(SCENE, part, "--set", "solver.duration=3.1 ms")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = resume(part, "--set", "solver.duration=6 ms")
            self.assertEqual(r.returncode, 2)
            self.assertIn("kept no checkpoint.h5", r.stderr)
            # 3.1 ms is no multiple of the 50-step history interval: a closing sample
            ck = "output.checkpoint_every=1000000"  # none during the run: the one at its end
            r = run(SCENE, part, "--set", "solver.duration=3.1 ms", "--set", ck)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(summary(part)["status"], "completed")
            r = resume(part)
            self.assertEqual(r.returncode, 2)
            self.assertIn("completed already", r.stderr)
            self.assertIn("--set solver.duration=", r.stderr)
            r = resume(part, "--set", "materials.grain.friction=0.1")
            self.assertEqual(r.returncode, 2)
            self.assertIn("may change only solver.duration", r.stderr)
            r = resume(part, "--set", "solver.duration=6 ms")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = run(SCENE, full, "--set", "solver.duration=6 ms", "--set", ck)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertGreater(self.assertSameRun(full, part), 10)
            with h5py.File(os.path.join(part, "results.h5"), "r") as f:
                self.assertIn("duration: 6 ms", f["config"].attrs["yaml"])

    def test_refusals(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = resume(os.path.join(tmp, "nothing"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("checkpoint.h5", r.stderr)
            r = hempdem("run", TENSILE, "--resume", tmp)
            self.assertEqual(r.returncode, 2)
            self.assertIn("takes no experiment file", r.stderr)


class Factories(Base):
    def test_factory_stop_resume(self):
        """A factory stopped mid-insertion (its owed mass, counters and random
        stream in checkpoint.h5) resumes bit for bit."""
        with tempfile.TemporaryDirectory() as tmp:
            full, part = self.full_and_stopped(tmp, FACTORY, 11000)
            r = resume(part)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertSameRun(full, part)
            s = summary(full)
            res = s["results"]
            self.assertGreater(res["factory.feed.count"]["value"], 50)
            self.assertIn("factory.feed.mass", s["histories"])
            with h5py.File(os.path.join(full, "results.h5"), "r") as f:
                t, m = f["histories/factory.feed.mass"][:].T
            # balls were inserted before and after the stop (dt 2.7e-6 s: step 11000 ~ 0.03 s)
            self.assertGreater(m[-1], m[len(m) // 2])
            self.assertGreater(m[len(m) // 2], 0)


class Format1(Base):
    def test_format_1_checkpoint(self):
        """A checkpoint of format 1, which kept the neighbour lists' balls as an old ->
        present index map (neighbor/remap, -1 for a removed ball; none when nothing left
        since the last rebuild) where format 2 keeps their ids (neighbor/built_id),
        resumes bit for bit as the one in format 2 does. The stop is in a step in which
        a piece left through the outlet, so a removal is pending, and every rebuild
        sorts the balls (sort_every 1): the first rebuild after the resume must find the
        balls of the lists across the removal and the sort to keep their histories
        (a map that ignored the removal moves the history of the balls after it)."""
        # every step sampled: row k of a history is step k
        every = ["--set", "solver.sort_every=1", "--set", "output.history_every=1"]
        with tempfile.TemporaryDirectory() as tmp:
            full = os.path.join(tmp, "full")
            r = run(SCENE, full, *every)
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(os.path.join(full, "results.h5"), "r") as f:
                count = f["histories/outflow.passed.count"][:, 1]
            # the first piece to leave after the clumps' release (2 ms, near step 8000),
            # when balls after it in the lists touch
            step = next(k for k in range(8000, len(count)) if count[k] > count[k - 1])
            part, old = os.path.join(tmp, "part"), os.path.join(tmp, "old")
            r = run(SCENE, part, *every, "--stop-at-step", str(step))
            self.assertEqual(r.returncode, 130, r.stderr)
            shutil.copytree(part, old)
            with h5py.File(os.path.join(old, "checkpoint.h5"), "r+") as f:
                self.assertIn("format 2:", f.attrs["layout"])
                index = {int(i): k for k, i in enumerate(f["balls/id"][:])}
                built = f["neighbor/built_id"][:]
                self.assertEqual(len(built), f["neighbor/n0"][0])
                remap = np.array([index.get(int(i), -1) for i in built], dtype=np.int64)
                self.assertIn(-1, remap)  # a ball of the lists has left: a removal pending
                # contacts with history whose balls moved to a lower index
                pairs = f["neighbor/pairs"]
                after = pairs["i"][:] > np.argmin(remap)
                self.assertGreater(np.count_nonzero(pairs["touching"][:] & after), 50)
                del f["neighbor/built_id"]
                f.create_dataset("neighbor/remap", data=remap)
                f.attrs["layout"] = f.attrs["layout"].replace("format 2:", "format 1:")
            for d in (part, old):
                r = resume(d)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertGreater(self.assertSameRun(full, d), 300)
            # a layout of another format is refused
            with h5py.File(os.path.join(old, "checkpoint.h5"), "r+") as f:
                f.attrs["layout"] = f.attrs["layout"].replace("format 1:", "format 3:")
            r = resume(old, "--set", "solver.duration=5 ms")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("written by another hempdem build", r.stderr)


class Signals(Base):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.full = os.path.join(cls.tmp.name, "full")
        r = run(TENSILE, cls.full, "--set", SLOW)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def start(self, out):
        p = subprocess.Popen([HEMPDEM, "run", "-q", "-t", THREADS, TENSILE, "--out", out,
                              "--set", SLOW], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
        ck = os.path.join(out, "checkpoint.h5")
        deadline = time.time() + 60
        while not os.path.exists(ck) and p.poll() is None and time.time() < deadline:
            time.sleep(0.01)
        self.assertTrue(os.path.exists(ck), "no checkpoint appeared")
        self.assertIsNone(p.poll(), "the run ended before it could be interrupted")
        return p

    def test_sigint(self):
        """(c) SIGINT: exit 130, checkpoint, summary.json "stopped", results.h5
        readable; --resume ends as the run done in one go."""
        out = os.path.join(self.tmp.name, "sigint")
        p = self.start(out)
        p.send_signal(signal.SIGINT)
        _, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 130, err)
        s = summary(out)
        self.assertEqual(s["status"], "stopped")
        self.assertLess(s["steps"], summary(self.full)["steps"])
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            self.assertGreater(f["histories/ek"].shape[0], 0)
        with h5py.File(os.path.join(out, "checkpoint.h5"), "r") as f:
            self.assertEqual(int(f["sim/step"][0]), s["steps"])  # the state at the stop
        r = resume(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(self.full, out)

    def test_sigterm(self):
        out = os.path.join(self.tmp.name, "sigterm")
        p = self.start(out)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 143, err)
        self.assertEqual(summary(out)["status"], "stopped")

    def test_results_readable_while_running(self):
        """results.h5 is closed between the run's writes: h5py reads it while
        the run goes on (the histories grow from one look to the next), and a
        reader never stops the run."""
        out = os.path.join(self.tmp.name, "live")
        p = subprocess.Popen([HEMPDEM, "run", "-q", "-t", "1", POUR, "--out", out,
                              "--set", "solver.duration=1 s", "--set", "solver.timestep=auto"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        path = os.path.join(out, "results.h5")
        rows, failed = [], 0
        deadline = time.time() + 120
        while p.poll() is None and len(rows) < 3 and time.time() < deadline:
            try:
                with h5py.File(path, "r") as f:
                    n = f["histories/ek"].shape[0]
                    self.assertTrue(np.all(np.isfinite(f["histories/ek"][:])))
                if n > 0 and (not rows or n > rows[-1]):
                    rows.append(n)
            except (OSError, KeyError):  # not written yet, or caught mid-write
                failed += 1
            time.sleep(0.1)
        running = p.poll() is None
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=120)
        self.assertTrue(running, "the run ended before it was read three times")
        self.assertEqual(len(rows), 3, f"rows seen {rows}, {failed} failed opens")
        self.assertEqual(p.returncode, 143, err)
        self.assertEqual(summary(out)["status"], "stopped")

    def test_kill_9(self):
        """(d) kill -9: results.h5 readable with the histories flushed so far,
        the last checkpoint readable, no half-written summary.json; --resume
        ends as the run done in one go."""
        out = os.path.join(self.tmp.name, "kill")
        p = self.start(out)
        time.sleep(0.3)
        p.kill()
        p.wait()
        self.assertEqual(p.returncode, -signal.SIGKILL)
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            ek = f["histories/ek"][()]
            self.assertEqual(ek.shape[1], 2)
            self.assertGreater(ek.shape[0], 0)
            self.assertIn("yaml", f["config"].attrs)
        with h5py.File(os.path.join(out, "checkpoint.h5"), "r") as f:
            self.assertGreater(int(f["sim/step"][0]), 0)
        path = os.path.join(out, "summary.json")
        if os.path.exists(path):  # never half-written: the previous complete one
            with open(path) as f:
                json.load(f)
        self.assertFalse([n for n in os.listdir(out) if n.startswith("summary.json.")])
        r = resume(out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertSameRun(self.full, out)


class Machines(Base):
    def test_nan_names_checkpoint_and_machine_without_hooks(self):
        """Item 4: the NaN message names the last good checkpoint; a machine
        without save/restore hooks (the test plugin nan_injector, whose class has
        the ABI 1.1 size: it still loads) makes --resume refuse, naming it."""
        with tempfile.TemporaryDirectory() as tmp:
            cfg = os.path.join(tmp, "nan.yaml")
            with open(cfg, "w") as f:
                f.write(NAN_AT_500 + "output: {history_every: 10, checkpoint_every: 200}\n")
            out = os.path.join(tmp, "out")
            r = hempdem("run", "-q", cfg, "--out", out, "--plugin-path", TEST_PLUGINS)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("non-finite velocity", r.stderr)
            self.assertRegex(r.stderr, r"last good checkpoint is \S*checkpoint.h5, step 400")
            self.assertIn("last good checkpoint", summary(out)["error"])
            r = resume(out, "--plugin-path", TEST_PLUGINS)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("machine nan_injector", r.stderr)


if __name__ == "__main__":
    HEMPDEM = os.path.abspath(sys.argv.pop(1))
    TEST_PLUGINS = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
