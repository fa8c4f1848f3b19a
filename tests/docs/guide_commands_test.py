#!/usr/bin/python3
"""Every `wingbeat ...` command line in the code blocks of the user's pages (README.md,
docs/guide/*.md, docs/reference/ except the generated commands.md) must name a command the
program has and only options that command's usage lists (`wingbeat COMMAND --help`,
`wingbeat post COMMAND --help`). Arguments are not checked, nor is anything run: this catches a
guide that drifts from the program's command line.
Usage: guide_commands_test.py WINGBEAT REPO_ROOT"""
import glob
import os
import re
import shlex
import subprocess
import sys

exe, root = sys.argv[1], os.path.abspath(sys.argv[2])
pages = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs/guide/*.md")))
pages += [p for p in sorted(glob.glob(os.path.join(root, "docs/reference/*.md"))) if not p.endswith("commands.md")]
fence = re.compile(r"^\s*(```|~~~)")
usage_cache = {}


def usage(words):
    """The help text of `wingbeat WORDS --help`, or None when the program has no such command."""
    key = tuple(words)
    if key not in usage_cache:
        r = subprocess.run([exe, *words, "--help"], capture_output=True, text=True)
        usage_cache[key] = r.stdout if r.returncode == 0 else None
    return usage_cache[key]


errors, checked = [], 0
for page in pages:
    in_code = False
    for number, line in enumerate(open(page, encoding="utf-8"), 1):
        if fence.match(line):
            in_code = not in_code
            continue
        if not in_code:
            continue
        m = re.search(r"(?:^|[\s/(])wingbeat\s+(\S.*)$", line)
        if not m:
            continue
        text = re.split(r"\s#|&&|;|\|", m.group(1))[0]
        try:
            words = shlex.split(text)
        except ValueError:
            words = text.split()
        if not words or words[0].endswith(".ini") or words[0].startswith("--"):
            continue  # FLUSI's forms (docs/flusi.md) and --version
        where = f"{os.path.relpath(page, root)}:{number}"
        command = words[:2] if words[0] == "post" and len(words) > 1 else words[:1]
        checked += 1
        help_text = usage(command)
        if help_text is None:
            errors.append(f"{where}: 'wingbeat {' '.join(command)}' is not a command")
            continue
        for option in (w.split("=")[0] for w in words if w.startswith("--")):
            if not re.search(re.escape(option) + r"(?![\w-])", help_text):
                errors.append(f"{where}: 'wingbeat {' '.join(command)}' has no option {option}")

for e in errors:
    print("FAIL:", e)
print(f"guide commands: {checked} command lines in {len(pages)} pages, {len(errors)} wrong")
sys.exit(1 if errors or checked == 0 else 0)
