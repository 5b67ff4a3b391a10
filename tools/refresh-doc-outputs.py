#!/usr/bin/env python3
"""Reruns the commands shown in a Markdown file's code blocks and puts their output back.

In each fenced block, a line `$ COMMAND` (t800emu, $T or ./build/release/tools/t800emu, no pipes)
is run from the repository's root with the release build, and the lines after it, up to the next
`$ ` line or the block's end, are replaced with what it prints (stdout, then stderr). So the
figures the docs show come from today's code:  tools/refresh-doc-outputs.py README.md docs/results.md
"""
import re
import shlex
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
binary = str(root / "build/release/tools/t800emu")


def run(command):
    words = shlex.split(command, comments=True)
    if not words or any(w in ("|", "&", "&&", ">", "<") for w in words):
        return None
    if words[0] in ("t800emu", "$T", "./build/release/tools/t800emu"):
        words[0] = binary
    else:
        return None
    p = subprocess.run(words, cwd=root, capture_output=True, text=True)
    return (p.stdout + p.stderr).splitlines()


def refresh(path):
    lines = Path(path).read_text().split("\n")
    out, i, in_block, changed = [], 0, False, 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            in_block = not in_block
            out.append(line)
            i += 1
            continue
        if in_block and line.startswith("$ "):
            result = run(line[2:])
            out.append(line)
            i += 1
            if result is None:
                continue
            j = i
            while j < len(lines) and not lines[j].startswith("$ ") and not lines[j].startswith("```"):
                j += 1
            if j < len(lines) and lines[j].startswith("$ ") and j > i and lines[j - 1] == "":
                result = result + [""]  # the blank line that parts two commands in one block
            if lines[i:j] != result:
                changed += 1
            out.extend(result)
            i = j
            continue
        out.append(line)
        i += 1
    Path(path).write_text("\n".join(out))
    print(f"{path}: {changed} output(s) changed")


for f in sys.argv[1:]:
    refresh(f)
