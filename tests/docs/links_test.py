#!/usr/bin/python3
"""Fails on a broken relative link in the project's Markdown (README.md, DEVELOPERS.md, docs/**.md,
benchmarks/RESULTS.md): a link or image whose file does not exist, a #heading that the target
page does not have (GitHub's anchors), and a `docs/....md` path named in the text (in prose or
code, e.g. a command's help) that does not exist. Links to other sites are not followed.
Usage: links_test.py REPO_ROOT"""
import os
import re
import sys

root = os.path.abspath(sys.argv[1])
pages = [os.path.join(root, p) for p in ("README.md", "DEVELOPERS.md", "benchmarks/RESULTS.md")
         if os.path.exists(os.path.join(root, p))]
for d, _, files in os.walk(os.path.join(root, "docs")):
    pages += [os.path.join(d, f) for f in sorted(files) if f.endswith(".md")]

link = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^()\s]+)(?:\s+\"[^\"]*\")?\)")
docs_path = re.compile(r"(?<![\w/.])docs/[\w./-]+?\.md\b")
fence = re.compile(r"^\s*(```|~~~)")


def anchors(path, cache={}):
    """GitHub's heading ids of a page: lower case, punctuation dropped, spaces to hyphens,
    repeats numbered -1, -2, ..."""
    if path not in cache:
        seen, ids, in_code = {}, set(), False
        for line in open(path, encoding="utf-8"):
            if fence.match(line):
                in_code = not in_code
            m = None if in_code else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
            if not m:
                continue
            text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", m.group(2)).lower()
            slug = "".join(c for c in text if c.isalnum() or c in "-_ ").replace(" ", "-")
            n = seen.get(slug, 0)
            seen[slug] = n + 1
            ids.add(slug if n == 0 else f"{slug}-{n}")
        cache[path] = ids
    return cache[path]


errors = []
checked = 0
for page in pages:
    rel_page = os.path.relpath(page, root)
    in_code = False
    for number, line in enumerate(open(page, encoding="utf-8"), 1):
        for m in docs_path.finditer(line):
            checked += 1
            if not os.path.exists(os.path.join(root, m.group(0))):
                errors.append(f"{rel_page}:{number}: names {m.group(0)}, which does not exist")
        if fence.match(line):
            in_code = not in_code
        if in_code:
            continue
        for m in link.finditer(line):
            target = m.group(1)
            if re.match(r"^[a-z]+:", target):
                continue
            checked += 1
            file_part, _, anchor = target.partition("#")
            path = os.path.normpath(os.path.join(os.path.dirname(page), file_part)) if file_part else page
            if not os.path.exists(path):
                errors.append(f"{rel_page}:{number}: link to {target}: {os.path.relpath(path, root)} does not exist")
            elif anchor and path.endswith(".md") and anchor not in anchors(path):
                errors.append(f"{rel_page}:{number}: link to {target}: no heading '#{anchor}' in {os.path.relpath(path, root)}")

for e in errors:
    print("FAIL:", e)
print(f"docs links: {len(pages)} pages, {checked} links and paths, {len(errors)} broken")
sys.exit(1 if errors else 0)
