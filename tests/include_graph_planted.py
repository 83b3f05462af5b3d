#!/usr/bin/env python3
"""layers.include_graph_planted: scripts/include_graph.py on a copy of the
tree, clean and then with one fault planted at a time. Each planted fault
must fail the check with its own verdict: an undeclared include (exit 1,
"undeclared", the file:line, the target and the missing dependency), a back
edge (exit 3, "back edge"), a PRIVATE dependency a public header includes
(exit 1, "private in a public header"), a PUBLIC one no header needs.

    tests/include_graph_planted.py
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def copy_tree(dst):
    files = subprocess.run(["git", "-C", ROOT, "ls-files", "*.h", "*.cc", "*.hpp", "*CMakeLists.txt",
                            "scripts/include_graph.py", "scripts/tool_info.py"],
                           capture_output=True, text=True, check=True).stdout.split()
    for f in files:
        os.makedirs(os.path.join(dst, os.path.dirname(f)), exist_ok=True)
        shutil.copy(os.path.join(ROOT, f), os.path.join(dst, f))


def run(root):
    p = subprocess.run([sys.executable, os.path.join(root, "scripts", "include_graph.py"), "--root", root],
                       capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def append_include(root, path, header):
    with open(os.path.join(root, path)) as f:
        lines = f.read().split("\n")
    with open(os.path.join(root, path), "a") as f:
        f.write(f'#include "{header}"\n')
    return len(lines)  # the line the include lands on (the file ends in a newline)


def replace(root, path, old, new):
    p = os.path.join(root, path)
    text = open(p).read()
    assert old in text, f"{path} no longer has {old!r}: update the planted case"
    open(p, "w").write(text.replace(old, new, 1))


def expect(name, root, rc_want, patterns, absent=()):
    rc, out = run(root)
    ok = rc == rc_want and all(re.search(p, out, re.M) for p in patterns) and \
        not any(re.search(p, out, re.M) for p in absent)
    print(f"{'ok  ' if ok else 'FAIL'} {name}: exit {rc} (want {rc_want})")
    if not ok:
        print(out)
    return ok


def planted(case):
    """A fresh copy with one fault; returns the verdict of expect()."""
    with tempfile.TemporaryDirectory() as tmp:
        copy_tree(tmp)
        return case(tmp)


# (what, the file, the include planted at its end, the target and missing dependency named)
UNDECLARED = [
    ("an undeclared include in a library", "lockstep/abort.cc", "sim/model/flight_model.h",
     "marsim_lockstep", "marsim_model"),
    ("an undeclared include in a header of apps/", "apps/progress.h", "sim/workshop/workshop.h",
     "marsim-integrator", "marsim_workshop"),
    ("an undeclared message header in a unit test", "sim/rk/test/stepper_test.cc", "marsim/frame_tick_t.hpp",
     "stepper_test", "marsim_lcmtypes"),
]


def undeclared(what, path, header, target, missing):
    def case(root):
        line = append_include(root, path, header)
        return expect(what, root, 1, [rf"^undeclared: {re.escape(path)}:{line}: target {re.escape(target)} includes "
                                      rf"{re.escape(header)}: missing dependency {missing}"], [r"^back edge:"])
    return case


def back_edge(root):
    line = append_include(root, "atmosphere/table.cc", "sim/flight/run.h")
    return expect("a back edge", root, 3,
                  [rf"^back edge: atmosphere/table\.cc:{line}: marsim_atmosphere includes sim/flight/run\.h of "
                   r"marsim_flight, which depends on marsim_atmosphere"], [r"^undeclared:"])


def private_in_header(root):
    replace(root, "atmosphere/lcm/CMakeLists.txt", "DEPENDS PUBLIC", "DEPENDS PRIVATE")
    return expect("a PRIVATE dependency in a public header", root, 1,
                  [r"^visibility: atmosphere/lcm/atmosphere_codec\.h:\d+: private in a public header: "
                   r"marsim_atmosphere_lcm's header includes atmosphere/profile\.h"], [r"^back edge:"])


def public_without_need(root):
    replace(root, "sim/workshop/CMakeLists.txt", "PRIVATE marsim_taylor", "PUBLIC marsim_taylor")
    return expect("a PUBLIC dependency no header needs", root, 1,
                  [r"^visibility: sim/workshop/CMakeLists\.txt: public without need: marsim_workshop declares "
                   r"marsim_taylor PUBLIC"], [r"^back edge:", r"^undeclared:"])


def main():
    clean = [r"[1-9]\d library targets, [1-9]\d test targets; [1-9]\d\d include edges",
             r"back edges: 0, undeclared: 0, visibility: 0"]
    results = [planted(lambda root: expect("the tree as it is", root, 0, clean))]
    for case in [undeclared(*u) for u in UNDECLARED] + [back_edge, private_in_header, public_without_need]:
        results.append(planted(case))
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
