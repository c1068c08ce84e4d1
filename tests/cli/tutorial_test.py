#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Runs docs/tutorial.md: writes its files, applies its edits, runs every
`$ ` command of its console blocks in a scratch directory with the built
biimaps first on PATH, and compares each command's output (stdout and
stderr, as a terminal shows them) with the text under it.

usage: tutorial_test.py TUTORIAL.md BIN_DIR
Directives in the page (HTML comments, invisible when rendered):
  <!-- file: NAME -->               the next fenced block is NAME's content
  <!-- edit: NAME: "OLD" -> "NEW" --> replace the one occurrence of OLD
`echo $?` prints the exit status of the command before it.
"""
import os
import re
import subprocess
import sys
import tempfile

FILE = re.compile(r"<!-- file: (\S+) -->")
EDIT = re.compile(r'<!-- edit: (\S+): "(.*)" -> "(.*)" -->')


def blocks(lines):
    """(directive or fence kind, payload) in page order."""
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            kind = line[3:].strip()
            body = []
            i += 1
            while not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            yield "fence", (kind, body)
        elif FILE.fullmatch(line.strip()):
            yield "file", FILE.fullmatch(line.strip()).group(1)
        elif EDIT.fullmatch(line.strip()):
            yield "edit", EDIT.fullmatch(line.strip()).groups()
        i += 1


def commands(body):
    """(command, expected output lines) of a console block."""
    out = []
    for line in body:
        if line.startswith("$ "):
            out.append((line[2:], []))
        elif out:
            out[-1][1].append(line)
        else:
            raise ValueError(f"output before any command: {line!r}")
    return out


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        lines = f.read().split("\n")
    env = dict(os.environ, PATH=os.path.abspath(argv[2]) + ":" + os.environ["PATH"],
               NO_COLOR="1")
    # In a sanitizer build LeakSanitizer lists the suppressions it used on
    # stderr at exit; that is not biimaps' output.
    if "LSAN_OPTIONS" in env:
        env["LSAN_OPTIONS"] += ":print_suppressions=0"
    failures = 0
    ran = 0
    with tempfile.TemporaryDirectory() as scratch:
        pending_file = None
        status = 0
        for what, payload in blocks(lines):
            if what == "file":
                pending_file = payload
            elif what == "edit":
                name, old, new = payload
                path = os.path.join(scratch, name)
                text = open(path, encoding="utf-8").read()
                if text.count(old) != 1:
                    print(f"edit {name}: {old!r} occurs {text.count(old)} times")
                    return 1
                open(path, "w", encoding="utf-8").write(text.replace(old, new))
            elif payload[0] == "console":
                for command, expected in commands(payload[1]):
                    ran += 1
                    if command == "echo $?":
                        got = f"{status}\n"
                    else:
                        # One pipe for both streams, as on a terminal; the
                        # commands print to one of them each.
                        run = subprocess.run(["bash", "-c", command], cwd=scratch, env=env,
                                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                        status = run.returncode
                        got = run.stdout.decode("utf-8", "replace")
                    want = "".join(line + "\n" for line in expected)
                    if got != want:
                        failures += 1
                        print(f"$ {command}\n--- the tutorial shows\n{want}--- biimaps printed\n{got}---")
            elif pending_file is not None:
                body = payload[1]
                content = "".join(line + "\n" for line in body)
                with open(os.path.join(scratch, pending_file), "w", encoding="utf-8") as f:
                    f.write(content)
                pending_file = None
    if ran == 0:
        print("no commands found")
        return 1
    print(f"tutorial: {ran} commands, {failures} differ")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
