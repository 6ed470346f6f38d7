#!/usr/bin/env python3
"""The layers hold (docs/architecture.md).

Plugins: every plugin source (contact_models/, machines/, plugins/,
tests/plugins/, tests/fixtures/) includes of hempdem only the ABI,
hempdem-plugin.h and hempdem-version.h; everything else it includes is a
system header (<...>, not a hempdem header) or a header of its own folder.
The build gives plugins only the ABI include directory, so `#include
"engine/sim.h"` fails to compile there; this test also catches what would
still compile (`"../../core/engine/sim.h"`, a core header under <>).

Core: a file of core/<folder>/ includes core headers by their path below
core/ ("engine/sim.h"), from its own folder or from a folder below it in
LAYERS, never from one above or beside it.

Calls: no cycle between the files of the core (cli/ included). The call
graph is read from the object files of the build: `nm` lists what each
object defines (global symbols, functions and data) and what it uses but
does not define; a use of a symbol that another core file defines is an
edge from the user to the definer. Every strongly connected component of
that graph with more than one file is a cycle, and the test fails listing
its files and the symbols on each edge, unless ALLOWED_CYCLES names it.
A call between two folders goes downwards in LAYERS as the includes do.

Usage: test_layers.py SOURCE_ROOT BUILD_ROOT
"""
import collections
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = None
BUILD = None

# bottom to top; a folder may include from its own folder and from folders of
# a lower rank (folders of one rank do not include each other)
LAYERS = [
    ("config",),
    ("parallel", "plugin"),
    ("engine",),
    ("build", "io"),
    ("run",),
    ("cli",),
]
RANK = {folder: rank for rank, folders in enumerate(LAYERS) for folder in folders}
ABI = {"hempdem-plugin.h", "hempdem-version.h"}
# what the ABI header itself may include besides hempdem-version.h
C_STANDARD = {"assert.h", "complex.h", "ctype.h", "errno.h", "fenv.h", "float.h", "inttypes.h",
              "iso646.h", "limits.h", "locale.h", "math.h", "setjmp.h", "signal.h", "stdalign.h",
              "stdarg.h", "stdatomic.h", "stdbool.h", "stddef.h", "stdint.h", "stdio.h",
              "stdlib.h", "stdnoreturn.h", "string.h", "tgmath.h", "threads.h", "time.h",
              "uchar.h", "wchar.h", "wctype.h"}
PLUGIN_DIRS = ["contact_models", "machines", "plugins", os.path.join("tests", "plugins"),
               os.path.join("tests", "fixtures")]
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*(.*?)[ \t]*$', re.M)


def strip_comments(text):
    """The text with /* */ and // comments blanked (newlines kept)."""
    def blank(m):
        return re.sub(r"[^\n]", " ", m.group(0))
    return re.sub(r'"(?:\\.|[^"\\\n])*"|/\*.*?\*/|//[^\n]*',
                  lambda m: m.group(0) if m.group(0).startswith('"') else blank(m), text,
                  flags=re.S)


def includes(path):
    """[(line, target, quoted)] of a C file; target None for a computed include."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip_comments(f.read())
    out = []
    for m in INCLUDE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        arg = m.group(1)
        q = re.match(r'"([^"]+)"|<([^>]+)>', arg)
        if not q:
            out.append((line, None, False))
        else:
            out.append((line, q.group(1) or q.group(2), q.group(1) is not None))
    return out


def sources(root, sub):
    top = os.path.join(root, sub)
    for d, dirs, files in os.walk(top):
        dirs[:] = sorted(x for x in dirs if not x.startswith("build"))
        for f in sorted(files):
            if f.endswith((".c", ".h")):
                yield os.path.join(d, f)


def core_headers(root):
    """Basenames and core/-relative paths of every core header but the ABI's."""
    names, paths = set(), set()
    core = os.path.join(root, "core")
    for d, _, files in os.walk(core):
        rel = os.path.relpath(d, core)
        if rel.split(os.sep)[0] == "include":
            continue
        for f in files:
            if f.endswith(".h"):
                names.add(f)
                paths.add(f if rel == "." else rel.replace(os.sep, "/") + "/" + f)
    return names, paths


def plugin_violations(root):
    """(messages, number of files checked) for the plugin sources under root."""
    names, paths = core_headers(root)
    bad, checked = [], 0
    for sub in PLUGIN_DIRS:
        if not os.path.isdir(os.path.join(root, sub)):
            continue
        for path in sources(root, sub):
            checked += 1
            rel = os.path.relpath(path, root)
            here = os.path.dirname(path)
            for line, target, quoted in includes(path):
                where = f"{rel}:{line}"
                if target is None:
                    bad.append(f"{where}: a computed #include cannot be checked")
                    continue
                base = os.path.basename(target)
                if target in ABI:
                    continue
                if base in ABI or target.startswith("hempdem"):
                    bad.append(f"{where}: #include {target}: the ABI is included by its name "
                               "alone, <hempdem-plugin.h>")
                    continue
                parts = target.replace("\\", "/").split("/")
                if ".." in parts or target.startswith("/"):
                    bad.append(f"{where}: #include {target}: a plugin includes nothing outside "
                               "its folder")
                    continue
                if "core" in parts or target in paths or base in names:
                    bad.append(f"{where}: #include {target}: a core header; plugins see only "
                               "hempdem-plugin.h")
                    continue
                if quoted and not os.path.isfile(os.path.join(here, target)):
                    bad.append(f"{where}: #include \"{target}\": not a header of the plugin's "
                               "own folder (system headers go in <>)")
    return bad, checked


def core_violations(root):
    """(messages, number of files checked) for core/<folder>/ and the ABI header."""
    _, paths = core_headers(root)
    bad, checked = [], 0
    core = os.path.join(root, "core")
    for folder in sorted(os.listdir(core)):
        if not os.path.isdir(os.path.join(core, folder)):
            continue
        for path in sources(core, folder):
            checked += 1
            rel = os.path.relpath(path, root)
            if folder == "include":
                for line, target, quoted in includes(path):
                    if target == "hempdem-version.h" or (not quoted and target in C_STANDARD):
                        continue
                    bad.append(f"{rel}:{line}: the ABI header includes only C standard "
                               f"headers and hempdem-version.h, not {target}")
                continue
            if folder not in RANK:
                bad.append(f"{rel}: core/{folder}/ is not in LAYERS (tests/test_layers.py, "
                           "docs/architecture.md)")
                continue
            for line, target, quoted in includes(path):
                where = f"{rel}:{line}"
                if target is None:
                    bad.append(f"{where}: a computed #include cannot be checked")
                    continue
                if target in ABI:
                    continue
                parts = target.split("/")
                if not quoted and parts[0] not in RANK and target not in paths:
                    continue  # a system header
                if len(parts) != 2 or parts[0] not in RANK:
                    bad.append(f"{where}: #include \"{target}\": core headers are included "
                               "by their path below core/, e.g. \"engine/sim.h\"")
                    continue
                if target not in paths:
                    bad.append(f"{where}: #include \"{target}\": no such core header")
                    continue
                other = parts[0]
                if other != folder and RANK[other] >= RANK[folder]:
                    bad.append(f"{where}: #include \"{target}\": {folder}/ may include only "
                               f"from its own folder and the layers below it, not {other}/")
    return bad, checked


# Cycles between core files that are known and not cut yet: each a set of
# files (core/-relative), with why it is still there. A cycle not listed
# fails, and so does a listed one that is gone (take it out).
ALLOWED_CYCLES = []

# where meson puts the objects of the core library and of the executable
# (cli/), and the prefix it gives their names
OBJECT_DIRS = [(os.path.join("core", "libhempdem-core.a.p"), ""), ("hempdem.p", "core_")]


def core_sources(root):
    """The core's .c files below core/, as "engine/sim.c"."""
    core = os.path.join(root, "core")
    out = []
    for folder in sorted(os.listdir(core)):
        if folder in RANK:
            out += [folder + "/" + f for f in sorted(os.listdir(os.path.join(core, folder)))
                    if f.endswith(".c")]
    return out


def symbols(obj):
    """(defined global symbols, undefined symbols) of an object file."""
    nm = os.environ.get("NM", "nm")
    out = subprocess.run([nm, "-P", obj], capture_output=True, text=True, check=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        name, kind = parts[0], parts[1]
        if kind == "U":
            undefined.add(name)
        elif kind.isupper() and kind not in "AN":  # global text, data, bss, weak, common
            defined.add(name)
    return defined, undefined


def call_graph(root, build):
    """({file: {file it uses: [symbols]}}, [core files without an object])."""
    objects, missing = {}, []
    for src in core_sources(root):
        name = src.replace("/", "_") + ".o"
        for d, prefix in OBJECT_DIRS:
            path = os.path.join(build, d, prefix + name)
            if os.path.isfile(path):
                objects[src] = path
                break
        else:
            missing.append(src)
    owner, uses = {}, {}
    for src, obj in objects.items():
        defined, uses[src] = symbols(obj)
        for sym in defined:
            owner.setdefault(sym, src)
    graph = {src: collections.defaultdict(list) for src in objects}
    for src in objects:
        for sym in sorted(uses[src]):
            other = owner.get(sym)
            if other and other != src:
                graph[src][other].append(sym)
    return graph, missing


def cycles(graph):
    """The strongly connected components of more than one node, each sorted."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v):  # Tarjan
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def cycle_violations(graph, allowed):
    """Messages for every cycle not allowed and every allowed one that is gone."""
    bad = []
    found = cycles(graph)
    for comp in found:
        if set(comp) in [set(a) for a in allowed]:
            continue
        lines = [f"a cycle between {len(comp)} files: " + ", ".join(comp)]
        for a in comp:
            for b in sorted(graph[a]):
                if b in comp:
                    lines.append(f"  {a} -> {b}: " + ", ".join(graph[a][b]))
        bad.append("\n".join(lines))
    for a in allowed:
        if sorted(a) not in found:
            bad.append("ALLOWED_CYCLES names a cycle that is gone: " + ", ".join(sorted(a)))
    return bad


def upward_calls(graph):
    """Messages for every call from a folder to one above or beside it."""
    bad = []
    for a in sorted(graph):
        for b in sorted(graph[a]):
            fa, fb = a.split("/")[0], b.split("/")[0]
            if fa != fb and RANK[fb] >= RANK[fa]:
                bad.append(f"{a} -> {b}: " + ", ".join(graph[a][b]) +
                           f": {fa}/ may call only its own folder and the layers below it")
    return bad


class Layers(unittest.TestCase):
    def test_plugins_include_only_the_abi(self):
        bad, checked = plugin_violations(SOURCE)
        self.assertGreater(checked, 20, "the plugin sources were not found")
        self.assertEqual(bad, [], "\n" + "\n".join(bad))

    def test_core_folders_include_downwards(self):
        bad, checked = core_violations(SOURCE)
        self.assertGreater(checked, 80, "the core sources were not found")
        self.assertEqual(bad, [], "\n" + "\n".join(bad))

    def test_the_checks_catch_bad_includes(self):
        """The checks themselves, on a copy of the tree with bad includes added."""
        with tempfile.TemporaryDirectory() as tmp:
            for sub in ("core", "machines", "contact_models"):
                shutil.copytree(os.path.join(SOURCE, sub), os.path.join(tmp, sub))
            self.assertEqual(plugin_violations(tmp)[0], [])
            self.assertEqual(core_violations(tmp)[0], [])
            cases = {
                os.path.join("machines", "scene", "scene.c"): [
                    '#include "engine/sim.h"', '#include "../../core/engine/sim.h"',
                    '#include <sim.h>', '#include <core/engine/sim.h>',
                    '#include "config/params.h"', '#include "../scene/other.h"',
                    '#include HEADER'],
                os.path.join("core", "engine", "sim.c"): [
                    '#include "run/host.h"', '#include "io/results.h"', '#include "host.h"',
                    '#include "engine/nonexistent.h"'],
                os.path.join("core", "io", "vtk.c"): ['#include "build/cluster.h"'],
                os.path.join("core", "include", "hempdem", "hempdem-plugin.h"): [
                    '#include <glib.h>', '#include "engine/sim.h"', '#include "math.h"'],
            }
            for rel, lines in cases.items():
                for text in lines:
                    path = os.path.join(tmp, rel)
                    with open(path) as f:
                        orig = f.read()
                    with open(path, "w") as f:
                        f.write(orig + "\n" + text + "\n")
                    found = plugin_violations(tmp)[0] + core_violations(tmp)[0]
                    with open(path, "w") as f:
                        f.write(orig)
                    self.assertEqual(len(found), 1, f"{rel}: {text}: {found}")
                    self.assertIn(rel, found[0])


class Calls(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.graph, cls.missing = call_graph(SOURCE, BUILD)

    def test_the_objects_are_found(self):
        self.assertEqual(self.missing, [], "core files without an object in the build")
        edges = sum(len(v) for v in self.graph.values())
        self.assertGreater(edges, 200, "the call graph has too few edges: nm found nothing?")
        # a call that is there as long as the step evaluates forces
        self.assertIn("hdem_sim_forces", self.graph["engine/sim.c"]["engine/forces.c"])

    def test_no_cycles_between_files(self):
        bad = cycle_violations(self.graph, ALLOWED_CYCLES)
        if bad:
            self.fail("\n" + "\n".join(bad))

    def test_calls_go_downwards(self):
        bad = upward_calls(self.graph)
        if bad:
            self.fail("\n" + "\n".join(bad))

    def test_the_checks_catch_cycles(self):
        """The checks themselves, on small graphs."""
        def g(*edges):
            out = collections.defaultdict(lambda: collections.defaultdict(list))
            for a, b in edges:
                out[a][b].append("f")
                out[b]
            return out
        self.assertEqual(cycles(g(("a", "b"), ("b", "c"))), [])
        self.assertEqual(cycles(g(("a", "b"), ("b", "a"))), [["a", "b"]])
        ring = g(("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"), ("d", "e"), ("e", "d"))
        self.assertEqual(cycles(ring), [["a", "b", "c"], ["d", "e"]])
        self.assertEqual(len(cycle_violations(ring, [])), 2)
        self.assertEqual(len(cycle_violations(ring, [{"d", "e"}])), 1)
        self.assertEqual(len(cycle_violations(g(("a", "b")), [{"a", "b"}])), 1)  # gone
        self.assertEqual(upward_calls(g(("engine/sim.c", "config/units.c"))), [])
        self.assertEqual(len(upward_calls(g(("engine/sim.c", "io/json.c")))), 1)
        self.assertEqual(len(upward_calls(g(("io/vtk.c", "build/stl.c")))), 1)


if __name__ == "__main__":
    SOURCE = os.path.abspath(sys.argv.pop(1))
    BUILD = os.path.abspath(sys.argv.pop(1))
    unittest.main(verbosity=2)
