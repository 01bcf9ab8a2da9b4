#!/usr/bin/env python3
"""Lists C++ functions longer than a limit (default 60 lines of body).

VTK's layout: a function's braces stand alone at column 0. Namespaces, classes,
structs, enums and initialised tables are not functions. Exit status 1 when a
function is over the limit, so `ctest` can hold the line.
Usage: check-function-length.py [--limit N] DIR...
"""
import pathlib
import sys

SUFFIXES = (".cxx", ".cpp", ".h", ".hpp", ".txx")
NOT_FUNCTIONS = ("namespace", "class ", "struct ", "enum ", "union ", "extern ")


def long_functions(path, limit):
    lines = path.read_text(errors="replace").splitlines()
    found = []
    for i, line in enumerate(lines):
        if line != "{":
            continue
        j = i - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        head = lines[j].strip() if j >= 0 else ""
        if head.startswith(NOT_FUNCTIONS) or head.endswith("=") or head.endswith(","):
            continue
        end = next((k for k in range(i + 1, len(lines)) if lines[k] in ("}", "};")), None)
        if end is not None and lines[end] == "}" and end - i - 1 > limit:
            found.append((path, j + 1, end - i - 1, head))
    return found


def find_long_functions(folders, limit):
    """(path, line, length, head) of every function over `limit` lines in the folders.

    Also used by check-architecture.py (its function-length check)."""
    found = []
    for folder in folders:
        for path in sorted(pathlib.Path(folder).rglob("*")):
            if path.suffix in SUFFIXES:
                found += long_functions(path, limit)
    return found


def main(argv):
    limit = 60
    if len(argv) > 2 and argv[1] == "--limit":
        limit = int(argv[2])
        argv = argv[2:]
    found = find_long_functions(argv[1:], limit)
    for path, line, length, head in found:
        print(f"{path}:{line}: {length} lines: {head}")
    print(f"{len(found)} function(s) over {limit} lines")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
