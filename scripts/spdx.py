#!/usr/bin/python3
"""The licence header of every source file: an SPDX identifier line,
"SPDX-License-Identifier: Apache-2.0" (LICENSE), in the file's comment
syntax, as its first line (after a #! line or an XML declaration).

usage: spdx.py [--check] [SOURCE_DIR]
  --check   list the files without the header and exit 1 if any (the test)
  default   add the header where it is missing (for new files)
Source files are the tracked C++ sources and headers (.cc .h .def), CMake
files, shell, Python and Lua scripts, and the XSD schemas; data (plans,
tests/data, docs) is not source.
"""
import os
import subprocess
import sys

TAG = "SPDX-License-Identifier: Apache-2.0"
SKIPPED = 77  # CTest's SKIP_RETURN_CODE (tests/CMakeLists.txt)
PATTERNS = ["*.cc", "*.h", "*.def", "*.cmake", "*.in", "CMakeLists.txt", "*.sh",
            "*.py", "*.lua", "*.xsd", ".ci/run"]
EXCLUDED = ("tests/data/", "plans/", "docs/")


def comment(path):
    name = os.path.basename(path)
    if name.endswith((".cc", ".h", ".def", ".h.in")):
        return f"// {TAG}"
    if name.endswith(".xsd"):
        return f"<!-- {TAG} -->"
    if name.endswith(".lua"):
        return f"-- {TAG}"
    return f"# {TAG}"


def sources(root):
    out = subprocess.run(["git", "-C", root, "ls-files", "--", *PATTERNS],
                         check=True, capture_output=True, text=True).stdout.split("\n")
    return [f for f in out if f and not f.startswith(EXCLUDED)]


def has_tag(text):
    return TAG in "\n".join(text.split("\n")[:3])


def add_tag(text, line):
    lines = text.split("\n")
    at = 1 if lines and (lines[0].startswith("#!") or lines[0].startswith("<?xml")) else 0
    lines.insert(at, line)
    return "\n".join(lines)


def main(argv):
    check = "--check" in argv
    args = [a for a in argv[1:] if a != "--check"]
    root = args[0] if args else "."
    if not os.path.exists(os.path.join(root, ".git")):
        # The file list is git's: a source tarball has none to ask.
        print(f"spdx: skipped: {root} is not a git checkout")
        return SKIPPED
    missing = []
    for rel in sources(root):
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            continue  # deleted in the work tree
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if has_tag(text):
            continue
        missing.append(rel)
        if not check:
            with open(path, "w", encoding="utf-8") as f:
                f.write(add_tag(text, comment(rel)))
    if check:
        if missing:
            print("no SPDX licence line (run scripts/spdx.py to add it):")
            print("".join(f"  {f}\n" for f in missing), end="")
            return 1
        print(f"spdx: {len(sources(root))} source files carry the licence line")
        return 0
    print(f"spdx: added the licence line to {len(missing)} files")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
