#!/usr/bin/env python3
"""docs/config-reference.md is `hempdem describe --all --markdown`.

Usage:
  tools/config-reference.py [--expect NAMES] HEMPDEM DOC          rewrite DOC
  tools/config-reference.py --check [--expect NAMES] HEMPDEM DOC  fail when DOC differs

--expect NAMES (comma-separated plugin classes) refuses to write a reference
that lacks one of them (plugins not built yet: run ninja first).

HEMPDEM is the built hempdem; it finds the plugins of its own build tree. The
environment's HEMPDEM_PLUGIN_PATH is ignored, so extra plugins never leak into
the reference. Run by `ninja -C BUILD config-reference` and by the test
`config-reference`."""
import difflib
import os
import subprocess
import sys


def generate(hempdem):
    env = dict(os.environ)
    env.pop("HEMPDEM_PLUGIN_PATH", None)
    env["LC_ALL"] = "C"
    r = subprocess.run([os.path.abspath(hempdem), "describe", "--all", "--markdown"], capture_output=True,
                       text=True, env=env, cwd="/")
    if r.returncode != 0:
        sys.exit(f"{hempdem} describe --all --markdown failed ({r.returncode}):\n{r.stderr}")
    return r.stdout


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    expect = []
    if "--expect" in args:
        i = args.index("--expect")
        expect = [n for n in args[i + 1].split(",") if n]
        del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    hempdem, doc = args
    text = generate(hempdem)
    missing = [n for n in expect if f"\n### `{n}` (" not in text]
    if missing:
        sys.exit(f"{hempdem} did not find the plugins {', '.join(missing)}: build them first "
                 "(ninja -C BUILDDIR), then regenerate")
    if not check:
        with open(doc, "w") as f:
            f.write(text)
        print(f"wrote {doc}")
        return 0
    try:
        with open(doc) as f:
            old = f.read()
    except FileNotFoundError:
        old = ""
    if old == text:
        print(f"{doc} is up to date")
        return 0
    diff = "".join(difflib.unified_diff(old.splitlines(True), text.splitlines(True),
                                        "docs/config-reference.md",
                                        "hempdem describe --all --markdown", n=1))
    sys.stdout.write(diff[:8000])
    print("\ndocs/config-reference.md is out of date: run `ninja -C BUILDDIR config-reference` "
          "(or tools/config-reference.py BUILDDIR/hempdem docs/config-reference.md) and commit "
          "the result", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
