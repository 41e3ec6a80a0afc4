#!/usr/bin/env bash
# Issue 18, "functions a reader can hold at once": no function in framework/, apps/ or plugins/
# may be longer than MAX lines (default 120), measured from its first to its end line as
# Universal Ctags reports them. Fails listing every longer function, longest first.
# Exits 77 (ctest SKIP_RETURN_CODE) when universal-ctags is not installed: the check was not
# made, which is not a pass. scripts/install-deps.sh installs it.
# Usage: function_length.sh SOURCE_DIR [MAX]
set -euo pipefail

src=${1:?usage: function_length.sh SOURCE_DIR [MAX]}
max=${2:-120}

if ! command -v ctags >/dev/null 2>&1 || ! ctags --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "SKIPPED: universal-ctags is not installed (scripts/install-deps.sh installs it);" \
       "function lengths were not checked"
  exit 77
fi

cd "$src"
tags=$(ctags -R --fields=+ne --kinds-c++=f -x --_xformat='%{end} %{line} %N %F' \
         framework apps plugins)
count=$(printf '%s\n' "$tags" | grep -c . || true)
if [ "$count" -eq 0 ]; then
  echo "FAIL: ctags found no functions under framework apps plugins in $src" >&2
  exit 1
fi
long=$(printf '%s\n' "$tags" |
         awk -v max="$max" '{n = $1 - $2 + 1; if (n > max) printf "%5d lines  %s  %s:%s\n", n, $3, $4, $2}' |
         sort -rn)
if [ -n "$long" ]; then
  echo "FAIL: $(printf '%s\n' "$long" | wc -l) function(s) longer than $max lines" \
       "(issue 18: split each into named stages):"
  printf '%s\n' "$long"
  exit 1
fi
echo "OK: all $count functions under framework apps plugins are at most $max lines"
