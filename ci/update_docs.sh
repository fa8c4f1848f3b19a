#!/usr/bin/env bash
# Regenerates the parameter table of docs/reference/parameters.md from the schema (`wingbeat schema`).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/release/app/wingbeat}
[ -x "$exe" ] || { cmake --preset release >/dev/null && cmake --build build/release -j "$(nproc)" --target wingbeat; }
table=$("$exe" schema)
/usr/bin/python3 - "$table" <<'PY'
import re, sys
path = "docs/reference/parameters.md"
text = open(path).read()
new = "<!-- schema:begin -->\n" + sys.argv[1] + "\n<!-- schema:end -->"
text = re.sub(r"<!-- schema:begin -->.*?<!-- schema:end -->", lambda m: new, text, flags=re.S)
open(path, "w").write(text)
print("updated", path)
PY
