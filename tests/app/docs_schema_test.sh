#!/usr/bin/env bash
# docs/reference/parameters.md's parameter table must be exactly what `wingbeat schema` prints (it is generated:
# bash ci/update_docs.sh rewrites it), so the documentation cannot drift from the code.
# Usage: docs_schema_test.sh WINGBEAT USAGE_MD
set -euo pipefail
exe=$1 doc=$2
expected=$("$exe" schema)
actual=$(sed -n '/<!-- schema:begin -->/,/<!-- schema:end -->/p' "$doc" | sed '1d;$d')
if [ "$expected" != "$actual" ]; then
  echo "FAIL: $doc is out of date with the schema; run: bash ci/update_docs.sh"
  diff <(echo "$expected") <(echo "$actual") | head -20
  exit 1
fi
echo "docs schema: 1 passed, 0 failed"
