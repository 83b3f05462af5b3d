#!/usr/bin/env python3
"""The include graph between marsim's libraries and executables: every
include of another library must be declared directly.

Reads every marsim_library(NAME DIR ... DEPENDS ...) from the CMake files,
and the executables of apps/ with what they link (add_executable,
target_link_libraries); assigns each source file to the library whose
folder holds it (the deepest) or to the executables built from it, and
follows every #include "dir/file.h" of the project, generated message
headers (marsim/*_t.hpp, library marsim_lcmtypes) included.

- An include of a library that is neither the file's own nor among its
  *direct* DEPENDS (for an executable: its target_link_libraries) is an
  undeclared edge: it compiles only through what a dependency happens to
  depend on.
- An include of a library that itself depends (directly or not) on the
  including one is a back edge: a cycle in the layers.

Prints the library graph; exits 1 on any undeclared or back edge.

    scripts/include_graph.py [--edges]
"""
import os
import re
import subprocess
import sys

import tool_info  # scripts/tool_info.py: --help, --version

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LCMTYPES = "marsim_lcmtypes"  # lcmtypes/: lcm-gen's marsim/*.hpp


def cmake_files():
    for dirpath, dirnames, files in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if not d.startswith("build") and d not in (".git", "node_modules")]
        if "CMakeLists.txt" in files:
            yield os.path.join(dirpath, "CMakeLists.txt")


def libraries():
    libs = {LCMTYPES: ("lcmtypes", [])}
    for path in cmake_files():
        text = open(path).read()
        for m in re.finditer(r"marsim_library\(([^)]*)\)", text, re.S):
            words = m.group(1).split()
            name, folder = words[0], words[1]
            deps = []
            if "DEPENDS" in words:
                deps = [w for w in words[words.index("DEPENDS") + 1:] if w.startswith("marsim_")]
            libs[name] = (folder, deps)
    return libs


def executables():
    """{name: (source files relative to ROOT, marsim_ libraries linked)} of apps/."""
    text = open(os.path.join(ROOT, "apps", "CMakeLists.txt")).read()
    text = re.sub(r"#[^\n]*", "", text)
    exes = {}
    for m in re.finditer(r"add_executable\(\s*(\S+)([^)]*)\)", text):
        exes[m.group(1)] = (["apps/" + s for s in m.group(2).split()], set())
    for m in re.finditer(r"foreach\(\s*(\w+)([^)]*)\)(.*?)endforeach\(\)", text, re.S):
        var, names, body = m.group(1), m.group(2).split(), m.group(3)
        for name in names:
            text += body.replace("${" + var + "}", name)
    for m in re.finditer(r"target_link_libraries\(\s*(\S+)\s+(?:PRIVATE|PUBLIC)?([^)]*)\)", text):
        if m.group(1) in exes:
            exes[m.group(1)][1].update(w for w in m.group(2).split() if w.startswith("marsim_"))
    return exes


def owner(path, libs):
    if re.match(r"marsim/\w+_t\.hpp$", path):
        return LCMTYPES
    best = None
    for name, (folder, _) in libs.items():
        if path.startswith(folder + "/") and (best is None or len(folder) > len(libs[best][0])):
            best = name
    return best


def reachable(libs):
    reach = {}
    for name in libs:
        seen, todo = set(), [name]
        while todo:
            for d in libs.get(todo.pop(), ("", []))[1]:
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        reach[name] = seen
    return reach


def includes(path):
    for line_no, line in enumerate(open(os.path.join(ROOT, path)), 1):
        m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
        if m:
            yield line_no, m.group(1)


def main():
    tool_info.answer_help_version(__doc__)
    libs, exes = libraries(), executables()
    reach = reachable(libs)
    exe_of = {}
    for name, (sources, _) in exes.items():
        for s in sources:
            exe_of.setdefault(s, []).append(name)
    files = subprocess.run(["git", "-C", ROOT, "ls-files", "*.h", "*.cc"], capture_output=True, text=True,
                           check=True).stdout.split()
    edges, undeclared, back = {}, [], []
    for f in files:
        if "/test/" in f:
            continue  # tests link what they test (marsim_gtest's DEPENDS)
        src = owner(f, libs)
        if src is not None:
            users = [(src, set(libs[src][1]))]
        elif f in exe_of:
            users = [(e, exes[e][1]) for e in exe_of[f]]
        else:
            continue  # benchmarks, tests/, headers of apps/ (checked through the files that include them)
        for line_no, inc in includes(f):
            dst = owner(inc, libs)
            if dst is None or dst == src:
                continue
            for who, direct in users:
                edges.setdefault(who, set()).add(dst)
                if who in reach and who in reach.get(dst, set()):
                    back.append(f"{f}:{line_no}: {who} includes {inc} of {dst}, which depends on {who}")
                elif dst not in direct:
                    undeclared.append(f"{f}:{line_no}: {who} includes {inc} of {dst}, not among its direct "
                                      f"{'DEPENDS' if who in libs else 'target_link_libraries'}")
    print(f"{len(libs)} libraries, {len(exes)} executables, "
          f"{sum(len(v) for v in edges.values())} include edges between them")
    if "--edges" in sys.argv:
        for who in sorted(edges):
            print(f"  {who} -> {', '.join(sorted(edges[who]))}")
    for u in undeclared:
        print("undeclared edge:", u)
    for b in back:
        print("back edge:", b)
    print(f"undeclared edges: {len(undeclared)}, back edges: {len(back)}")
    return 1 if undeclared or back else 0


if __name__ == "__main__":
    sys.exit(main())
