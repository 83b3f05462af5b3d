#!/usr/bin/env python3
"""The include graph between marsim's targets: every include of another
target's header must be declared directly, and the layers have no cycle.

Reads every CMakeLists.txt (not examples/, which builds against an
install): the libraries (marsim_library(NAME DIR ... DEPENDS [PUBLIC] ...
HEADERS_OF ...)), the unit tests (marsim_gtest(NAME SOURCE ... DEPENDS
...)), every add_executable (apps/, bench/, tests/, test/ folders, the
kernel generator) with its target_link_libraries and
target_include_directories, and the generated headers' own targets
(marsim/*_t.hpp: marsim_lcmtypes; marsim/version.h: marsim_version;
testing/: marsim_testing). A file belongs to the executable built from it,
else to the library whose folder holds it (the deepest); a header that is
neither is checked as part of every target whose files include it.

For every #include "dir/file.h" of a marsim header owned by another target:
- back edge: the included target depends (through declared dependencies)
  on the including one: a lower floor including a higher one, a cycle;
- undeclared: the including target does not declare the owner directly
  (DEPENDS, target_link_libraries or HEADERS_OF): it compiles only through
  what a dependency happens to depend on;
- private in a public header: a library's header (not its tests') includes
  a library it declares PRIVATE, so its users could not compile that header;
  and a PUBLIC marsim dependency no header of the library includes is
  reported as "public without need" (it should be PRIVATE).

Prints the target graph; exit 0 when clean, 1 on any undeclared edge or
visibility error, 3 on any back edge (before anything else).

    scripts/include_graph.py [--edges] [--root DIR]
"""
import os
import re
import subprocess
import sys

import tool_info  # scripts/tool_info.py: --help, --version

# Generated or folder-less targets and what they own.
LCMTYPES, VERSION, TESTING = "marsim_lcmtypes", "marsim_version", "marsim_testing"
KEYWORDS = {"PRIVATE", "PUBLIC", "INTERFACE"}


class Target:
    def __init__(self, name, kind, cmake, folder=None):
        self.name, self.kind, self.cmake, self.folder = name, kind, cmake, folder
        self.sources = []   # files relative to the root (executables)
        self.deps = {}      # marsim target -> "PUBLIC" | "PRIVATE" | "INTERFACE" | "HEADERS"


def cmake_files(root):
    for dirpath, dirnames, files in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("build") and
                             d not in (".git", "node_modules", "examples"))
        if "CMakeLists.txt" in files:
            yield os.path.join(dirpath, "CMakeLists.txt")


def calls(text, command):
    """Each command(...)'s words, comments dropped, foreach bodies expanded."""
    text = re.sub(r"#[^\n]*", "", text)
    for m in re.finditer(r"foreach\(\s*(\w+)([^)]*)\)(.*?)endforeach\(\)", text, re.S):
        var, names, body = m.group(1), m.group(2).split(), m.group(3)
        text += "".join(body.replace("${" + var + "}", n) for n in names if not n.startswith("$"))
    for m in re.finditer(r"\b" + command + r"\(([^()]*(?:\([^()]*\)[^()]*)*)\)", text):
        yield m.group(1).split()


def add_deps(target, words, default):
    """words: target_link_libraries' items with their keywords."""
    vis = default
    for w in words:
        if w in KEYWORDS:
            vis = w
        elif w.startswith("marsim_"):
            target.deps[w] = vis


def read_library(words, rel, cmake):
    name, folder = words[0], words[1]
    t = Target(name, "library", cmake, folder)
    interface = "INTERFACE" in words[2:3] or ("INTERFACE" in words and "SOURCES" not in words)
    section = None
    vis = "INTERFACE" if interface else "PRIVATE"
    for w in words[2:]:
        if w in ("SOURCES", "DEPENDS", "HEADERS_OF"):
            section, vis = w, ("INTERFACE" if interface else "PRIVATE")
        elif section == "DEPENDS" and w in KEYWORDS:
            vis = w
        elif section == "DEPENDS" and w.startswith("marsim_"):
            t.deps[w] = vis
        elif section == "HEADERS_OF" and w in KEYWORDS:
            continue
        elif section == "HEADERS_OF" and w.startswith("marsim_"):
            t.deps.setdefault(w, "HEADERS")
    return t


def source_path(rel, s):
    return os.path.normpath(os.path.join(rel, s)) if not s.startswith("$") else None


def read_cmake(root, path, targets):
    rel = os.path.relpath(os.path.dirname(path), root)
    rel = "" if rel == "." else rel
    text = open(path).read()
    where = os.path.relpath(path, root)
    for w in calls(text, "marsim_library"):
        targets[w[0]] = read_library(w, rel, where)
    for w in calls(text, "marsim_gtest"):
        t = targets.setdefault(w[0], Target(w[0], "test", where))
        i = 1
        while i < len(w) and w[i] not in ("DEPENDS", "DEFINES"):
            t.sources.append(source_path(rel, w[i]))
            i += 1
        if "DEPENDS" in w:
            deps = w[w.index("DEPENDS") + 1:]
            deps = deps[:deps.index("DEFINES")] if "DEFINES" in deps else deps
            add_deps(t, deps, "PRIVATE")
        t.deps[TESTING] = "PRIVATE"
    for w in calls(text, "add_executable"):
        t = targets.setdefault(w[0], Target(w[0], "executable", where))
        t.sources += [p for p in (source_path(rel, s) for s in w[1:]) if p]
    for w in calls(text, "target_link_libraries"):
        if w[0] in targets:
            add_deps(targets[w[0]], w[1:], "PRIVATE")
    for w in calls(text, "target_include_directories"):
        if w[0] in targets:
            for item in w[1:]:
                m = re.search(r"include/(marsim_\w+)|TARGET_PROPERTY:(marsim_\w+),INTERFACE_INCLUDE", item)
                if m:
                    targets[w[0]].deps.setdefault(m.group(1) or m.group(2), "HEADERS")


def read_targets(root):
    targets = {LCMTYPES: Target(LCMTYPES, "generated", "lcmtypes/CMakeLists.txt"),
               VERSION: Target(VERSION, "generated", "CMakeLists.txt"),
               TESTING: Target(TESTING, "library", "CMakeLists.txt", "testing")}
    for path in cmake_files(root):
        read_cmake(root, path, targets)
    for t in targets.values():  # only the marsim targets CMake knows
        t.deps = {d: v for d, v in t.deps.items() if d in targets and d != t.name}
    return targets


def owner(path, targets):
    if re.match(r"marsim/\w+_t\.hpp$", path):
        return LCMTYPES
    if path == "marsim/version.h":
        return VERSION
    best = None
    for t in targets.values():
        if t.folder and path.startswith(t.folder + "/") and (best is None or len(t.folder) > len(best.folder)):
            best = t
    return best.name if best else None


def includes(root, path):
    for line_no, line in enumerate(open(os.path.join(root, path), errors="replace"), 1):
        m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
        if m:
            yield line_no, m.group(1)


def project_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "*.h", "*.cc", "*.hpp"], capture_output=True,
                             text=True, check=True).stdout.split()
        if out:
            return set(out)
    except (OSError, subprocess.CalledProcessError):
        pass
    found = set()
    for dirpath, dirnames, files in os.walk(root):
        dirnames[:] = [d for d in dirnames if not d.startswith("build") and d not in (".git", "node_modules")]
        for f in files:
            if f.endswith((".h", ".cc", ".hpp")):
                found.add(os.path.relpath(os.path.join(dirpath, f), root))
    return found


def files_of(targets, files):
    """{target: its files}: executables' sources, libraries' folders (less
    what an executable is built from and test/ folders)."""
    exe_sources = {s for t in targets.values() for s in t.sources}
    own = {name: set(t.sources) & files for name, t in targets.items()}
    for f in files:
        if f in exe_sources or "/test/" in "/" + f:
            continue
        o = owner(f, targets)
        if o is not None and targets[o].kind == "library":
            own[o].add(f)
    return own


def reachable(targets):
    reach = {}
    for name in targets:
        seen, todo = set(), [name]
        while todo:
            for d in targets[todo.pop()].deps:
                if d not in seen:
                    seen.add(d)
                    todo.append(d)
        reach[name] = seen
    return reach


class Report:
    def __init__(self):
        self.edges, self.undeclared, self.back, self.visibility = {}, [], [], []


def check_include(who, f, line_no, inc, dst, targets, reach, rep):
    t = targets[who]
    rep.edges.setdefault(who, set()).add(dst)
    if who in reach[dst]:
        rep.back.append(f"{f}:{line_no}: {who} includes {inc} of {dst}, which depends on {who}")
    elif dst not in t.deps:
        declared = "DEPENDS" if t.kind == "library" else "target_link_libraries"
        rep.undeclared.append(f"{f}:{line_no}: target {who} includes {inc}: missing dependency {dst} "
                              f"(not among its direct {declared}, {t.cmake})")
    elif t.kind == "library" and f.endswith((".h", ".hpp")) and t.deps[dst] == "PRIVATE":
        rep.visibility.append(f"{f}:{line_no}: private in a public header: {who}'s header includes {inc} "
                              f"of {dst}, declared PRIVATE ({t.cmake}): make it PUBLIC")


def walk(root, targets, files, rep):
    reach = reachable(targets)
    header_uses = {}  # library -> the marsim targets its headers include
    for who, own in files_of(targets, files).items():
        todo, seen = sorted(own), set(own)
        while todo:
            f = todo.pop()
            for line_no, inc in includes(root, f):
                local = os.path.normpath(os.path.join(os.path.dirname(f), inc))
                if local in files and owner(local, targets) in (None, who) and inc != local:
                    if local not in seen:  # a header of the folder itself, by its short name
                        seen.add(local)
                        todo.append(local)
                    continue
                dst = owner(inc, targets)
                if dst is None and inc in files and inc not in seen:
                    seen.add(inc)
                    todo.append(inc)
                if dst is None or dst == who:
                    continue
                if f.endswith((".h", ".hpp")) and f in own:
                    header_uses.setdefault(who, set()).add(dst)
                check_include(who, f, line_no, inc, dst, targets, reach, rep)
    return header_uses


def unneeded_public(targets, header_uses, rep):
    for name, t in sorted(targets.items()):
        if t.kind != "library":
            continue
        # Headers of a HEADERS_OF library are compiled by this one's users too.
        needed = set(header_uses.get(name, set()))
        for d, vis in t.deps.items():
            if vis == "HEADERS":
                needed |= header_uses.get(d, set())
        for d, vis in sorted(t.deps.items()):
            if vis == "PUBLIC" and d not in needed:
                rep.visibility.append(f"{t.cmake}: public without need: {name} declares {d} PUBLIC but "
                                      f"no header of {t.folder}/ includes it: make it PRIVATE")


def declared_cycles(targets, reach, rep):
    for name in sorted(targets):
        for d in sorted(targets[name].deps):
            if name in reach[d]:
                rep.back.append(f"{targets[name].cmake}: {name} declares {d}, which depends on {name} (a cycle)")


def main():
    tool_info.answer_help_version(__doc__)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if "--root" in sys.argv:
        root = os.path.abspath(sys.argv[sys.argv.index("--root") + 1])
    targets, rep = read_targets(root), Report()
    header_uses = walk(root, targets, project_files(root), rep)
    unneeded_public(targets, header_uses, rep)
    declared_cycles(targets, reachable(targets), rep)
    kinds = {}
    for t in targets.values():
        kinds[t.kind] = kinds.get(t.kind, 0) + 1
    print(", ".join(f"{n} {k} targets" for k, n in sorted(kinds.items())) +
          f"; {sum(len(v) for v in rep.edges.values())} include edges between targets")
    if "--edges" in sys.argv:
        for who in sorted(rep.edges):
            print(f"  {who} -> {', '.join(sorted(rep.edges[who]))}")
    for b in rep.back:
        print("back edge:", b)
    for u in rep.undeclared:
        print("undeclared:", u)
    for v in rep.visibility:
        print("visibility:", v)
    print(f"back edges: {len(rep.back)}, undeclared: {len(rep.undeclared)}, visibility: {len(rep.visibility)}")
    if rep.back:
        return 3
    return 1 if rep.undeclared or rep.visibility else 0


if __name__ == "__main__":
    sys.exit(main())
