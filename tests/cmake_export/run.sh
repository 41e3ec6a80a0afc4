#!/usr/bin/env bash
# run.sh BUILD_DIR TEMPLATE_SOURCE_DIR
set -euo pipefail
build=$1
template=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"

echo "== install orfield to $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
[ -f "$prefix/lib/cmake/orfield/orfieldConfig.cmake" ] || { echo "no orfieldConfig.cmake installed"; exit 1; }
[ -x "$prefix/bin/orfield" ] || { echo "no orfield CLI installed"; exit 1; }

echo "== configure the template as an outside project"
cp -r "$template" "$work/my_plugin"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$work/my_plugin" -B "$work/my_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" >"$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
echo "== build"
cmake --build "$work/my_build" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }
lib="$work/my_build/orfield_plugin_template.so"
[ -f "$lib" ] || { echo "no plugin library at $lib"; ls "$work/my_build"; exit 1; }

echo "== the outside project's own test"
ctest --test-dir "$work/my_build" --output-on-failure

echo "== load it with the installed CLI"
out=$(ORFIELD_PLUGIN_PATH="$work/my_build" "$prefix/bin/orfield" plugins list)
echo "$out"
grep -qF "$lib" <<<"$out" || { echo "the installed CLI did not list $lib"; exit 1; }
ORFIELD_PLUGIN_PATH="$work/my_build" "$prefix/bin/orfield" plugins info template | grep -q "length_m"
echo "PASS"
