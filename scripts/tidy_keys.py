#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# The content key of each translation unit for scripts/tidy.sh: a SHA-256
# over what clang-tidy's verdict on the file depends on in this repository:
#   the clang-tidy version (its --version text without the line that
#   names the host's processor), the .clang-tidy files that apply to it (the
#   root's and any between the root and the file), its compile command
#   (with the repository and build paths taken out, so that a clone
#   elsewhere has the same keys), and the bytes of the file and of every repository file
#   it includes, directly or through other repository headers ("..."
#   includes resolved from the repository root, the including file's
#   directory and the build's generated/ directory).
# System and third-party headers are not in the key: they change only with
# the installed packages, and the clang-tidy version stands for those.
#   scripts/tidy_keys.py BUILD_DIR FILE...   ->   "KEY FILE" lines
import hashlib
import json
import os
import re
import subprocess
import sys

INCLUDE = re.compile(rb'^\s*#\s*include\s*"([^"]+)"', re.M)


def main():
    build, files = sys.argv[1], sys.argv[2:]
    root = os.getcwd()
    build_abs = os.path.abspath(build)
    tidy = os.environ.get("CLANG_TIDY", "clang-tidy-14")
    # Its "Host CPU:" line names the machine's processor (or "(unknown)"),
    # which says nothing about the verdict: left out, so that keys do not
    # change from one machine to the next.
    version = b"".join(
        line for line in subprocess.run(
            [tidy, "--version"], capture_output=True,
            check=True).stdout.splitlines(keepends=True)
        if not line.strip().startswith(b"Host CPU:"))
    with open(os.path.join(build, "compile_commands.json")) as f:
        commands = {os.path.relpath(e["file"], root): e for e in json.load(f)}
    search = [root, os.path.join(build_abs, "generated")]
    cache = {}

    def text(path):
        if path not in cache:
            with open(path, "rb") as f:
                cache[path] = f.read()
        return cache[path]

    def closure(path):
        seen, todo = set(), [os.path.abspath(path)]
        while todo:
            p = todo.pop()
            if p in seen:
                continue
            seen.add(p)
            for name in INCLUDE.findall(text(p)):
                name = name.decode()
                for base in [os.path.dirname(p)] + search:
                    q = os.path.normpath(os.path.join(base, name))
                    if os.path.isfile(q):
                        todo.append(q)
                        break
        return sorted(seen)

    def normalised(entry):
        command = entry.get("command") or " ".join(entry["arguments"])
        return command.replace(build_abs, "BUILD").replace(root, "SRC")

    for path in files:
        entry = commands.get(path)
        if entry is None:
            sys.exit(f"tidy_keys: {path} has no compile command in {build}")
        h = hashlib.sha256()
        for part in (version, normalised(entry).encode()):
            h.update(hashlib.sha256(part).digest())
        directory = os.path.dirname(os.path.abspath(path))
        while True:  # .clang-tidy files, from the file's directory up
            config = os.path.join(directory, ".clang-tidy")
            if os.path.isfile(config):
                h.update(os.path.relpath(config, root).encode() + b"\0")
                h.update(hashlib.sha256(text(config)).digest())
            if directory == root or directory == os.path.dirname(directory):
                break
            directory = os.path.dirname(directory)
        for dep in closure(path):
            name = ("BUILD/" + os.path.relpath(dep, build_abs)
                    if dep.startswith(build_abs + os.sep)
                    else os.path.relpath(dep, root))
            h.update(name.encode() + b"\0")
            h.update(hashlib.sha256(text(dep)).digest())
        print(h.hexdigest(), path)


main()
