#!/usr/bin/env bash
# Issue 27, "layering enforced": the rooms of framework/*/pipeline/ include one way
# (docs/architecture.md, section 3):
#
#   settings < stages < records < reports < runners | tools
#
# A file of a room may include its own room's headers and those of rooms before it, never one
# after it. runners/ and tools/ stand side by side at the top: neither includes the other (no
# runner needs a tool, no tool a runner). Every file under framework/include/orfield/pipeline/ and
# framework/src/pipeline/ lives in a room (sources.cmake aside). An include is a room's when it
# names orfield/pipeline/<room>/ or, for the private headers of framework/src/pipeline/, the same
# folder ("x.hpp") or ../<room>/. Fails naming every file, line and include that points up.
# Usage: include_layers.sh SOURCE_DIR
set -euo pipefail

src=${1:?usage: include_layers.sh SOURCE_DIR}
cd "$src"

order="settings stages records reports runners tools"
rank() {  # the room's place in the order; runners and tools share the top
  case $1 in
    settings) echo 0 ;; stages) echo 1 ;; records) echo 2 ;; reports) echo 3 ;;
    runners | tools) echo 4 ;; *) echo -1 ;;
  esac
}

roots="framework/include/orfield/pipeline framework/src/pipeline"
for root in $roots; do
  if [ ! -d "$root" ]; then
    echo "FAIL: $root is missing in $src" >&2
    exit 1
  fi
done

bad=()
files=0
while IFS= read -r file; do
  files=$((files + 1))
  rel=${file#framework/include/orfield/pipeline/}
  rel=${rel#framework/src/pipeline/}
  room=${rel%%/*}
  if [ "$room" = "$rel" ] || [ "$(rank "$room")" -lt 0 ]; then
    bad+=("$file: not in a room ($order)")
    continue
  fi
  from=$(rank "$room")
  while IFS=: read -r line target; do
    case $target in
      orfield/pipeline/*/*) to_room=${target#orfield/pipeline/}; to_room=${to_room%%/*} ;;
      orfield/pipeline/*) bad+=("$file:$line: includes \"$target\", a header in no room"); continue ;;
      ../../*) continue ;;  # a private header of another area of the framework (../../io/...)
      ../*/*) to_room=${target#../}; to_room=${to_room%%/*} ;;
      */*) continue ;;      # another area of the framework (orfield/core/...) or a library
      *) continue ;;        # the same folder: the room's own private header
    esac
    to=$(rank "$to_room")
    if [ "$to" -lt 0 ]; then
      bad+=("$file:$line: includes \"$target\", a header in no room")
    elif [ "$to_room" != "$room" ] && [ "$to" -ge "$from" ]; then
      bad+=("$file:$line: includes \"$target\": $room/ may not include $to_room/")
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" |
             sed 's/^\([0-9]*\):[^"]*"\([^"]*\)".*/\1:\2/' || true)
done < <(find $roots -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.hpp.in' \) | sort)

if [ "$files" -eq 0 ]; then
  echo "FAIL: no sources under $roots in $src" >&2
  exit 1
fi
if [ "${#bad[@]}" -gt 0 ]; then
  echo "FAIL: ${#bad[@]} include(s) against the pipeline's room order" \
       "(settings < stages < records < reports < runners | tools; docs/architecture.md, section 3):"
  printf '%s\n' "${bad[@]}"
  exit 1
fi
echo "OK: the includes of all $files files under $roots follow" \
     "settings < stages < records < reports < runners | tools"
