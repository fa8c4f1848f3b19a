#!/usr/bin/python3
"""Writes docs/reference/commands.md from the wingbeat program's own help: the command list of
`wingbeat --help`, then `wingbeat help COMMAND` for each command and `wingbeat post COMMAND --help`
for each post command of `wingbeat post --help`. With --check it writes nothing and exits 1 where
the file differs from what the program prints (a CTest runs it so, as for the parameter table)."""
import argparse
import difflib
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("wingbeat", metavar="WINGBEAT", help="the wingbeat program (build/release/app/wingbeat)")
parser.add_argument("markdown", metavar="COMMANDS.md", help="the reference page (docs/reference/commands.md)")
parser.add_argument("--check", action="store_true", help="compare instead of writing; exit 1 if it is stale")
cli = parser.parse_args()


def help_of(*args):
    """stdout of `wingbeat ARGS` (it must exit 0 and begin with its usage line)."""
    r = subprocess.run([cli.wingbeat, *args], capture_output=True, text=True, check=False)
    if r.returncode != 0 or not r.stdout.startswith("usage: wingbeat"):
        sys.exit(f"command_reference: `wingbeat {' '.join(args)}` exited {r.returncode} or printed no usage line:\n"
                 f"{r.stdout}{r.stderr}")
    return r.stdout


def listed(text):
    """The names of a help's 'commands:' list (two-space indented lines; FLUSI's forms too)."""
    names, inside = [], False
    for line in text.splitlines():
        if line.startswith("commands:"):
            inside = True
        elif inside and line.startswith("  ") and line.strip():
            names.append(line.split()[0])
        elif inside and not line.startswith("  ") and not line.endswith(":"):
            inside = False
    return names


def block(text):
    return "```text\n" + text.rstrip("\n") + "\n```\n"


top = help_of("--help")
post = help_of("post", "--help")
out = ["# Command reference\n",
       "Every command of the `wingbeat` program with its options, as the program's own help prints it\n"
       "(`wingbeat help COMMAND`, `wingbeat COMMAND --help`, `wingbeat post COMMAND --help`).\n"
       "Generated: `/usr/bin/python3 app/scripts/command_reference.py build/release/app/wingbeat "
       "docs/reference/commands.md`;\n"
       "a test (app_docs_commands) fails when this page differs from the program's help.\n"
       "Exit codes: 0 done, 1 a failed run or comparison, 2 bad usage or input (named in the message).\n",
       "## wingbeat\n", block(top)]
for name in listed(top):
    out += [f"## wingbeat {name}\n", block(help_of("help", name))]
    if name == "post":
        for sub in listed(post):
            out += [f"### wingbeat post {sub}\n", block(help_of("post", sub, "--help"))]
text = "\n".join(out)

if cli.check:
    try:
        old = open(cli.markdown).read()
    except OSError as e:
        sys.exit(f"command_reference: {e}")
    if old != text:
        sys.stdout.writelines(difflib.unified_diff(old.splitlines(True), text.splitlines(True), cli.markdown, "help",
                                                   n=1))
        sys.exit(f"FAIL: {cli.markdown} is out of date with the program's help; rerun without --check to rewrite it")
    print(f"{cli.markdown}: up to date with the program's help")
else:
    with open(cli.markdown, "w") as f:
        f.write(text)
    print(f"wrote {cli.markdown}")
