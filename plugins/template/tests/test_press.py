#!/usr/bin/env python3
"""The template's own test (`meson test -C build`): one ball between the floor
and the lid of lid_press, linear_rolling contacts. Floor-ball and ball-lid are
two springs in series, so the lid force at strain e is Kn h0 e / 2 (Kn the
ball's kn: the walls have none, so they are rigid). Reads summary.json only.

Usage: test_press.py HEMPDEM PLUGIN_DIR"""
import json
import os
import subprocess
import sys
import tempfile

KN = 1e4  # N/m

CONFIG = f"""hempdem: 1
materials:
  grain: {{density: 1000 kg/m^3, kn: {KN} N/m, ks: {KN} N/m, friction: 0.5, restitution: 0.5}}
  steel: {{friction: 0.0}}
contacts: [{{between: [grain, steel], model: linear_rolling}}]
solver: {{damping: {{local: 0.7}}, gravity: [0, 0, -9.81 m/s^2], duration: 0.5 s}}
machine:
  plugin: lid_press
  params:
    box: {{lo: [-1.5 mm, -1.5 mm, 0], hi: [1.5 mm, 1.5 mm, 2.6 mm]}}
    count: 1
    radius: 1 mm
    material: grain
    wall_material: steel
    settle: 0.02 s
    settle_speed: 1 mm/s
    speed: 5 mm/s
    max_strain: 0.02
"""


def main():
    hempdem, plugins = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        cfg = os.path.join(tmp, "press1.yaml")
        with open(cfg, "w") as f:
            f.write(CONFIG)
        out = os.path.join(tmp, "out")
        subprocess.run([hempdem, "run", cfg, "--plugin-path", plugins, "--out", out, "--quiet"],
                       check=True)
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    res = {k: v["value"] for k, v in s["results"].items()}
    expect = KN * res["bed_height"] * res["final_strain"] / 2
    err = abs(res["final_force"] / expect - 1)
    print(f"lid force {res['final_force']:.6g} N, Kn h0 e / 2 = {expect:.6g} N, rel. error {err:.2e}")
    if s["status"] != "completed" or "max_strain" not in s["stop_reason"] or err > 0.02:
        print("FAIL", s["status"], s["stop_reason"])
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
