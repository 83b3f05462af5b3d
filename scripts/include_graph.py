#!/usr/bin/env python3
"""The include graph between marsim's libraries, and its back edges.

Reads every marsim_library(NAME DIR ... DEPENDS ...) from the CMake files,
assigns each source file to the library whose folder holds it (the
deepest), and follows every #include "dir/file.h" of the project. An
include of a library that is neither the file's own nor reachable through
its declared DEPENDS is a back edge (the build refuses it too: each library
sees only its dependencies' headers). Prints the library graph; exits 1 on
any back edge.

    scripts/include_graph.py [--edges]
"""
import os
import re
import subprocess
import sys

import tool_info  # scripts/tool_info.py: --help, --version

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def libraries():
    libs = {}
    for dirpath, _, files in os.walk(ROOT):
        if "/build" in dirpath or "/.git" in dirpath or "node_modules" in dirpath:
            continue
        if "CMakeLists.txt" not in files:
            continue
        text = open(os.path.join(dirpath, "CMakeLists.txt")).read()
        for m in re.finditer(r"marsim_library\(([^)]*)\)", text, re.S):
            words = m.group(1).split()
            name, folder = words[0], words[1]
            deps = []
            if "DEPENDS" in words:
                deps = [w for w in words[words.index("DEPENDS") + 1:] if w.startswith("marsim_")]
            libs[name] = (folder, deps)
    return libs


def owner(path, libs):
    best = None
    for name, (folder, _) in libs.items():
        if path.startswith(folder + "/") and (best is None or len(folder) > len(libs[best][0])):
            best = name
    return best


def main():
    tool_info.answer_help_version(__doc__)
    libs = libraries()
    reach = {}
    for name in libs:
        seen, todo = set(), [name]
        while todo:
            n = todo.pop()
            for d in libs.get(n, ("", []))[1]:
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        reach[name] = seen
    files = subprocess.run(["git", "-C", ROOT, "ls-files", "*.h", "*.cc"], capture_output=True, text=True,
                           check=True).stdout.split()
    edges, back = {}, []
    for f in files:
        src = owner(f, libs)
        if src is None or "/test/" in f:
            continue  # executables, tests and benchmarks link what they declare
        for line_no, line in enumerate(open(os.path.join(ROOT, f)), 1):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m or m.group(1).startswith("marsim/"):
                continue
            dst = owner(m.group(1), libs)
            if dst is None or dst == src:
                continue
            edges.setdefault(src, set()).add(dst)
            if dst not in reach[src]:
                back.append(f"{f}:{line_no}: {src} includes {m.group(1)} of {dst}, not among its DEPENDS")
    print(f"{len(libs)} libraries, {sum(len(v) for v in edges.values())} include edges between them")
    if "--edges" in sys.argv:
        for src in sorted(edges):
            print(f"  {src} -> {', '.join(sorted(edges[src]))}")
    for b in back:
        print("back edge:", b)
    print(f"back edges: {len(back)}")
    return 1 if back else 0


if __name__ == "__main__":
    sys.exit(main())
