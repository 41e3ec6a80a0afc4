#!/usr/bin/env bash
# The ci preset's warnings-as-errors check (`make build PRESET=ci`, docs/building.md): fails when
# the build log has a compiler warning. The ci preset compiles with the release preset's flags
# (no -Werror), so that CI and a developer's `make test` share ccache entries; ccache replays a
# cached compile's warnings, so on a clean build directory every warning of the tree is in the log.
# Usage: scripts/check-warnings.sh BUILD_LOG
set -euo pipefail
log="${1:?usage: check-warnings.sh BUILD_LOG}"
# Compiler diagnostics only (file:line:col: warning:), colour codes removed; linker notes are not
# compiler warnings (-Werror never covered them).
warnings=$(sed 's/\x1b\[[0-9;]*[mK]//g' "$log" | grep -E '^[^ ]+:[0-9]+:[0-9]+: warning:' | sort -u || true)
if [ -n "$warnings" ]; then
  echo "check-warnings: the build has compiler warnings (the ci preset treats them as errors):" >&2
  echo "$warnings" >&2
  exit 1
fi
echo "check-warnings: no compiler warnings"
