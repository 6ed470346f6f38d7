#!/usr/bin/env python3
"""hempdem plot and hempdem render: a tiny two-material pour is run once, then
drawn; the PNGs are decoded here (zlib + struct, no imaging library) and
checked for size, content, where a curve lies and which colours show.

Usage: test_plot.py HEMPDEM_EXECUTABLE (run by meson test)."""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

import h5py

HEMPDEM = None

CONFIG = """\
hempdem: 1
name: plotpour
materials:
  grain: {density: 1480 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  core: {density: 800 kg/m^3, kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.5}
  steel: {kn: 5e4 N/m, ks: 5e4 N/m, friction: 0.3}
contacts:
  - {between: [grain, grain], model: linear}
  - {between: [grain, core], model: linear}
  - {between: [core, core], model: linear}
  - {between: [grain, steel], model: linear}
  - {between: [core, steel], model: linear}
solver: {damping: {local: 0.3}, gravity: [0, 0, -9.81 m/s^2], duration: 0.04 s}
machine:
  plugin: scene
  params:
    walls:
      - {name: floor, type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
    balls:
      - {position: [-8 mm, 15 mm, 5 mm], radius: 1 mm, material: grain,
         velocity: [0.4 m/s, 0, 0], fixed: true}
    generate:
      - region: {type: box, lo: [-8 mm, -8 mm, 1 mm], hi: [8 mm, 8 mm, 9 mm]}
        count: 60
        radius: 1 mm
        material: grain
      - region: {type: box, lo: [-8 mm, -8 mm, 10 mm], hi: [8 mm, 8 mm, 18 mm]}
        count: 60
        radius: 1 mm
        material: core
histories:
  - {name: ek, quantity: energy.kinetic}
  - {name: xm, quantity: ball.position, id: 0, component: x}
  - {name: floor_force, quantity: wall.force, wall: floor, component: z}
output: {history_every: 0.002 s, snapshot_every: 0.01 s}
"""

# draw.c's palette: the first series / material, the second
BLUE = (0x4E, 0x79, 0xA7)
ORANGE = (0xF2, 0x8E, 0x2B)


def hempdem(*args):
    return subprocess.run([HEMPDEM, *args], capture_output=True, text=True, timeout=120)


def read_png(path):
    """(width, height, rows) with rows a list of lists of (r, g, b)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, (depth, ctype, interlace)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, at = [], bytearray(stride), 0
    for _ in range(height):
        ftype, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        if ftype == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif ftype == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 0xFF
        elif ftype == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif ftype == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pred) & 0xFF
        rows.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
        prev = line
    return width, height, rows


def near(px, rgb, tol=40):
    return all(abs(a - b) <= tol for a, b in zip(px, rgb))


def largest_component(rows, rgb, tol=30):
    """The (x, y) of the largest 8-connected set of pixels near colour rgb."""
    h, w = len(rows), len(rows[0])
    mask = {(x, y) for y in range(h) for x in range(w) if near(rows[y][x], rgb, tol)}
    best = []
    while mask:
        stack, comp = [mask.pop()], []
        while stack:
            x, y = stack.pop()
            comp.append((x, y))
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    q = (x + dx, y + dy)
                    if q in mask:
                        mask.remove(q)
                        stack.append(q)
        if len(comp) > len(best):
            best = comp
    return best


class Pictures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cfg = os.path.join(cls.dir, "pour.yaml")
        with open(cfg, "w") as f:
            f.write(CONFIG)
        cls.out = os.path.join(cls.dir, "run")
        r = hempdem("run", "--quiet", cfg, "--out", cls.out)
        assert r.returncode == 0, r.stderr
        # a sweep-shaped directory: two members, the second's xm halved
        cls.sweep = os.path.join(cls.dir, "sweep")
        for m in ("000", "001"):
            shutil.copytree(cls.out, os.path.join(cls.sweep, m))
        with h5py.File(os.path.join(cls.sweep, "001", "results.h5"), "r+") as f:
            xm = f["histories/xm"]
            v = xm[:]
            v[:, 1] = v[:, 1] * 0.5 - 0.004
            xm[...] = v

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def ok(self, *args):
        r = hempdem(*args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r

    def fails(self, *args, says=()):
        r = hempdem(*args)
        self.assertEqual(r.returncode, 2, r.stderr)
        for s in says:
            self.assertIn(s, r.stderr)
        self.assertNotIn("CRITICAL", r.stderr)
        return r

    def assert_not_blank(self, rows, lo=0.01, hi=0.7):
        pixels = [p for row in rows for p in row]
        grey = [sum(p) / 3 for p in pixels]
        mean = sum(grey) / len(grey)
        sd = (sum((g - mean) ** 2 for g in grey) / len(grey)) ** 0.5
        self.assertGreater(sd, 10)
        ink = sum(1 for p in pixels if min(p) < 235) / len(pixels)
        self.assertGreater(ink, lo)
        self.assertLess(ink, hi)

    # -- plot ------------------------------------------------------------

    def test_plot_monotone_curve(self):
        png = self.path("xm.png")
        self.ok("plot", self.out, "xm", "-o", png, "--size", "420x300")
        w, h, rows = read_png(png)
        self.assertEqual((w, h), (420, 300))
        self.assert_not_blank(rows, hi=0.4)
        # the curve: the largest connected set of its colour (the legend's
        # sample line is a separate, short one), its mean row per column;
        # xm grows linearly in time
        curve = largest_component(rows, BLUE)
        cols = []
        for x in range(w):
            ys = [y for (cx, y) in curve if cx == x]
            if ys:
                cols.append((x, sum(ys) / len(ys)))
        self.assertGreater(len(cols), 0.5 * w)
        for (x0, y0), (x1, y1) in zip(cols, cols[1:]):
            self.assertLessEqual(y1, y0 + 2.5, f"curve goes down at column {x1}")
        self.assertGreater(cols[0][1] - cols[-1][1], 0.5 * h)  # rises over most of the height
        # straight: the middle column sits halfway between the ends
        xs = [c[0] for c in cols]
        mid = cols[len(cols) // 2]
        frac = (mid[0] - xs[0]) / (xs[-1] - xs[0])
        expect = cols[0][1] + frac * (cols[-1][1] - cols[0][1])
        self.assertLess(abs(mid[1] - expect), 6)

    def test_plot_sweep_overlays_members(self):
        png = self.path("sweep.png")
        self.ok("plot", self.sweep, "xm", "-o", png, "--size", "420x300")
        _, _, rows = read_png(png)
        pixels = [p for row in rows for p in row]
        self.assertGreater(sum(near(p, BLUE, 30) for p in pixels), 200)
        self.assertGreater(sum(near(p, ORANGE, 30) for p in pixels), 200)

    def test_plot_against_history_and_two_units(self):
        self.ok("plot", self.out, "ek", "--x", "xm", "-o", self.path("x.png"), "--size", "300x200")
        self.ok("plot", self.out, "ek", "floor_force", "-o", self.path("two.png"))

    def test_svg_and_pdf(self):
        for ext, magic in ((".svg", (b"<?xml", b"<svg")), (".pdf", (b"%PDF-",))):
            with self.subTest(ext=ext):
                p = self.path("ek" + ext)
                self.ok("plot", self.out, "ek", "-o", p)
                with open(p, "rb") as f:
                    self.assertTrue(f.read(8).startswith(magic))
                r = self.path("r" + ext)
                self.ok("render", self.out, "-o", r, "--color", "velocity")
                with open(r, "rb") as f:
                    self.assertTrue(f.read(8).startswith(magic))

    def test_plot_errors(self):
        o = self.path("bad.png")
        r = self.fails("plot", self.out, "nosuch", "-o", o, says=("nosuch", "ek", "xm"))
        self.assertIn(os.path.join(self.out, "results.h5"), r.stderr)
        self.fails("plot", self.out, "ek", "--x", "nosuch", "-o", o, says=("nosuch",))
        self.fails("plot", "ek", "-o", o, says=("no results",))
        self.fails("plot", self.out, "ek", says=("-o",))
        self.fails("plot", self.out, "ek", "-o", self.path("a.jpg"), says=(".png",))
        self.fails("plot", self.out, "ek", "-o", o, "--size", "big", says=("--size",))
        self.fails("plot", self.dir, "ek", "-o", o, says=("sweep members",))
        self.assertFalse(os.path.exists(o))

    # -- render ----------------------------------------------------------

    def test_render_materials(self):
        png = self.path("mat.png")
        self.ok("render", self.out, "-o", png, "--size", "400x300", "--color", "material")
        w, h, rows = read_png(png)
        self.assertEqual((w, h), (400, 300))
        self.assert_not_blank(rows)
        pixels = [p for row in rows for p in row]
        blue = sum(1 for r, g, b in pixels if b > r + 40 and b > g + 10)
        orange = sum(1 for r, g, b in pixels if r > b + 80 and r > g + 20)
        self.assertGreater(blue / len(pixels), 0.005)
        self.assertGreater(orange / len(pixels), 0.005)
        # the balls are shaded: many tones of each colour, not flat discs
        self.assertGreater(len({p for p in pixels if p[2] > p[0] + 40}), 50)

    def test_render_views_and_fields(self):
        for args in (("--view", "z", "--color", "velocity", "--snapshot", "0"),
                     ("--view", "x", "--color", "cluster"),
                     ("--azimuth", "30", "--elevation", "60", "--color", "fragment"),
                     ("--view", "y", "--color", "speed", "--snapshot", "last")):
            with self.subTest(args=args):
                png = self.path("v.png")
                self.ok("render", self.out, "-o", png, "--size", "200x160", *args)
                w, h, rows = read_png(png)
                self.assertEqual((w, h), (200, 160))
                self.assert_not_blank(rows, hi=0.8)

    def test_render_errors(self):
        o = self.path("bad.png")
        self.fails("render", self.out, "--snapshot", "99", "-o", o,
                   says=("no snapshot '99'", "available"))
        self.fails("render", self.out, "--color", "colour", "-o", o,
                   says=("unknown --color 'colour'", "material"))
        self.fails("render", self.out, "--view", "top", "-o", o, says=("unknown --view 'top'",))
        self.fails("render", self.out, "--color", "bonds", "-o", o, says=("no bonds",))
        self.fails("render", self.sweep, "-o", o, says=("sweep", "000"))
        self.fails("render", self.path("nosuch"), "-o", o, says=("nosuch",))
        self.assertFalse(os.path.exists(o))


if __name__ == "__main__":
    HEMPDEM = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
