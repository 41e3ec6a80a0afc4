#!/usr/bin/env bash
# run.sh BUILD_DIR PLUGINS_SOURCE_DIR
# Follows docs/writing-a-plugin.md literally against an installed orfield: for each template
# (planner, field source, driver) copy the folder, apply the documented renames (one mv loop, one
# sed), configure without a build type (the templates default to Release), build, run the
# project's own test, and check the renamed plugin with the installed `orfield plugins check`
# (every conformance check passes, no fingerprint warning).
set -euo pipefail
build=$1
plugins=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail() { echo "FAIL: $*"; exit 1; }

echo "== install orfield to $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
[ -f "$prefix/lib/cmake/orfield/orfieldConfig.cmake" ] || fail "no orfieldConfig.cmake installed"
[ -x "$prefix/bin/orfield" ] || fail "no orfield CLI installed"
echo "== the installed CLI's help examples name plugins it has"
for sub in "" "plugins" "plugins info" "plugins check"; do
  # shellcheck disable=SC2086
  "$prefix/bin/orfield" $sub --help
done | grep -E '^  orfield plugins (info|check) [a-z_]+' | awk '{print $4}' | sort -u >"$work/examples"
[ -s "$work/examples" ] || fail "no plugins info/check example in the installed CLI's help"
while read -r type; do
  ORFIELD_PLUGIN_PATH= "$prefix/bin/orfield" plugins info "$type" >/dev/null \
    || fail "the installed CLI's help names plugin '$type', which is not installed"
done <"$work/examples"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

for pair in template:my_planner template_field:my_field template_driver:my_driver; do
  T=${pair%%:*} NAME=${pair##*:}
  echo "== $T -> $NAME, as docs/writing-a-plugin.md says"
  cp -r "$plugins/$T" "$work/$NAME"
  (
    cd "$work/$NAME"
    for f in $T*; do mv "$f" "$NAME${f#$T}"; done
    sed -i "s/$T/$NAME/g" *
  )
  if grep -rn "$T" "$work/$NAME" | grep -v "$NAME" | grep -q .; then
    grep -rn "$T" "$work/$NAME"; fail "the documented renames left '$T' in $NAME"
  fi
  cmake -S "$work/$NAME" -B "$work/$NAME/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
    "${launcher[@]}" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
  grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$work/$NAME/build/CMakeCache.txt" \
    || fail "$NAME: the template's default build type is not Release"
  cmake --build "$work/$NAME/build" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }
  lib="$work/$NAME/build/orfield_plugin_$NAME.so"
  [ -f "$lib" ] || { ls "$work/$NAME/build"; fail "no plugin library at $lib"; }
  ctest --test-dir "$work/$NAME/build" --output-on-failure
  export ORFIELD_PLUGIN_PATH="$work/$NAME/build"
  out=$("$prefix/bin/orfield" plugins list 2>&1)
  grep -qF "$lib" <<<"$out" || { echo "$out"; fail "the installed CLI did not list $lib"; }
  if grep -qi "fingerprint" <<<"$out"; then echo "$out"; fail "$NAME loads with a fingerprint warning"; fi
  "$prefix/bin/orfield" plugins info "$NAME" | grep -q "description" || fail "plugins info $NAME"
  out=$("$prefix/bin/orfield" plugins check "$NAME" 2>&1) || { echo "$out"; fail "plugins check $NAME failed"; }
  echo "$out"
  grep -q "^OK: " <<<"$out" || fail "plugins check $NAME did not report OK"
  unset ORFIELD_PLUGIN_PATH
done
echo PASS
