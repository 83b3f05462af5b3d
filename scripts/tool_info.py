"""What scripts/tool_info.sh is to the shell scripts, for the Python ones:
--help prints the script's docstring, --version "NAME (marsim X.Y)", X.Y the
project() version of CMakeLists.txt, and the script exits 0.

    import tool_info; tool_info.answer_help_version(__doc__)
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def marsim_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"^project\(marsim VERSION ([0-9.]+)", f.read(), re.M)
    return m.group(1) if m else "unknown"


def answer_help_version(doc):
    arg = sys.argv[1] if len(sys.argv) > 1 else ""
    if arg in ("-h", "--help"):
        print(doc.strip())
        sys.exit(0)
    if arg == "--version":
        print("%s (marsim %s)" % (os.path.basename(sys.argv[0]), marsim_version()))
        sys.exit(0)
