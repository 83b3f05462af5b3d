#!/usr/bin/env python3
"""Every C++ function in the project's sources is at most 80 lines long, and
every main() at most 60 (issue 17: thin mains, short functions).

    scripts/function_lengths.py [--max-function N] [--max-main N] [--list]

Scans the C++ sources under the source tree (not build trees, not generated
code), finds each function definition at namespace or class scope (braces
counted outside comments, strings and character literals), and measures it
from the first line of its declarator to its closing brace. Prints each one
over the limit as FILE:LINE NAME (N lines) and exits 1 if there is any;
--list prints the 20 longest. CTest runs it as layers.function_lengths.
"""
import argparse
import os
import re
import sys

import tool_info  # scripts/tool_info.py: --help, --version

HERE = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
SOURCE_DIRS = ["apps", "atmosphere", "bench", "examples", "guidance", "lockstep", "logger", "sim", "study",
               "tests", "testing"]
EXTENSIONS = (".cc", ".h", ".cpp", ".hpp")


def strip_code(text):
    """The text with comments, string and character literals blanked (line
    breaks kept), so braces and parentheses in them do not count."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


FUNC_TAIL = re.compile(r"\)\s*(const|override|final|noexcept|mutable|volatile|&|&&|\s|->\s*[\w:<>,\s*&]+)*$")
NAME_BEFORE_PAREN = re.compile(r"([~\w:<>]+|operator\s*\S+)\s*\($")


def function_name(header):
    """The name before the parameter list of a function header."""
    depth = 0
    for k in range(len(header) - 1, -1, -1):
        ch = header[k]
        if ch == ")":
            depth += 1
        elif ch == "(":
            depth -= 1
            if depth == 0:
                m = NAME_BEFORE_PAREN.search(header[:k + 1])
                return m.group(1) if m else "?"
    return "?"


def functions(path):
    """(name, first line, line count) of each function defined at namespace
    or class scope in the file."""
    code = strip_code(open(path, encoding="utf-8", errors="replace").read())
    stack = []  # scope kinds: namespace, class, function, block
    header_start = 0
    found = []
    line = 1
    for k, ch in enumerate(code):
        if ch == "\n":
            line += 1
        elif ch in ";{}":
            if ch == "{":
                header = code[header_start:k].strip()
                outer = stack[-1][0] if stack else "namespace"
                if outer in ("function", "block"):
                    kind = "block"
                elif re.search(r"\bnamespace\b", header) or header.startswith("extern \"C\""):
                    kind = "namespace"
                elif re.search(r"\b(class|struct|union|enum)\b", header) and "(" not in header.split("{")[0]:
                    kind = "class"
                elif header and "=" not in header.split("(")[0] and (
                        FUNC_TAIL.search(header) or re.search(r"\)\s*(?<!:):(?!:)", header)):
                    kind = "function"  # (a constructor may end with its initializer list)
                else:
                    kind = "block"
                lead = len(code[header_start:k]) - len(code[header_start:k].lstrip())
                first = line - code[header_start + lead:k].count("\n")
                stack.append((kind, first, function_name(header) if kind == "function" else ""))
            elif ch == "}" and stack:
                kind, first, name = stack.pop()
                if kind == "function":
                    found.append((name, first, line - first + 1))
            header_start = k + 1
    return found


def sources(root):
    for top in SOURCE_DIRS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = [d for d in dirnames if not d.startswith("build") and d != "node_modules"]
            for f in sorted(filenames):
                if f.endswith(EXTENSIONS):
                    yield os.path.join(dirpath, f)


def main():
    tool_info.answer_help_version(__doc__)
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--max-function", type=int, default=80)
    ap.add_argument("--max-main", type=int, default=60)
    ap.add_argument("--list", action="store_true", help="print the 20 longest functions")
    ap.add_argument("--root", default=HERE)
    args = ap.parse_args()
    every = []
    for path in sources(args.root):
        rel = os.path.relpath(path, args.root)
        every += [(n, rel, first, name) for name, first, n in functions(path)]
    every.sort(reverse=True)
    if args.list:
        for n, rel, first, name in every[:20]:
            print("%4d  %s:%d %s" % (n, rel, first, name))
    over = [(n, rel, first, name) for n, rel, first, name in every
            if n > (args.max_main if name == "main" else args.max_function)]
    for n, rel, first, name in over:
        limit = args.max_main if name == "main" else args.max_function
        print("%s:%d %s is %d lines (at most %d)" % (rel, first, name, n, limit))
    print("%d functions read, %d over their limit" % (len(every), len(over)))
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
