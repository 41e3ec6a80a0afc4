#!/usr/bin/env bash
# Issue 15 item 7: `orfield plugins check TYPE` runs the conformance checks on one plugin of the
# search path; the three templates and bundled plugins (wrappers included) pass them in the build
# tree; a planner set up to fail a check (a 5 m path), a missing required parameter and an unknown
# type fail with exit 1, naming why.
# newcomer_plugins_test.sh ORFIELD_BINARY (run from the source root).
set -uo pipefail
cli=$1
fail() { echo "FAIL: $*"; exit 1; }
expect() { grep -qF -- "$2" <<<"$1" || { echo "$1"; fail "expected output to contain: $2"; }; }

for type in template template_field template_driver field_bezier field_rrt_star nearest masked ceres_smoothed; do
  out=$("$cli" plugins check "$type" 2>&1) || { echo "$out"; fail "plugins check $type exited $?"; }
  expect "$out" "OK: "
  grep -q "FAIL" <<<"$out" && { echo "$out"; fail "$type: a FAIL line in a passing check"; }
  echo "$out" | head -1
done
out=$("$cli" plugins check template_field 2>&1)
expect "$out" "PASS the field points along the road ahead"
out=$("$cli" plugins check template 2>&1)
expect "$out" "PASS debug.energy is the field energy along the path"
out=$("$cli" plugins check template_driver --param frames=3 2>&1) || { echo "$out"; fail "driver with --param"; }
expect "$out" "PASS ends with kEndOfData"

# A planner whose path is shorter than the check's road: the check fails, names why, exit 1.
out=$("$cli" plugins check template --param length_m=5 2>&1)
rc=$?
[ "$rc" -eq 1 ] || { echo "$out"; fail "a failing check must exit 1, got $rc"; }
expect "$out" "FAIL the path ends more than 15 m ahead: ends at (5.0"
expect "$out" "FAILED: "
# A required parameter missing, an unknown type, a malformed --param.
out=$("$cli" plugins check replay 2>&1) && fail "replay without root must fail"
expect "$out" "FAIL its defaults (and the given parameters) pass its own schema"
expect "$out" "replay.root: required parameter is missing"
out=$("$cli" plugins check no_such_plugin 2>&1)
[ $? -eq 1 ] || fail "an unknown type must exit 1"
expect "$out" "no_such_plugin"
"$cli" plugins check template --param nonsense >/dev/null 2>&1
[ $? -eq 2 ] || fail "a malformed --param must be exit 2"
echo PASS
