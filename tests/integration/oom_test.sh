#!/usr/bin/env bash
# main() catches every exception (issue 16 item 7): an ablation on a 4096 x 4096 grid under
# address-space limits from 300 MB up, 100 MB a step, until one has enough memory. Each run that
# got into orfield's code (its debug log started) must end with a message and exit 0, 1 or 3 (out
# of memory), never in std::terminate's abort (134); at least one run must be the out-of-memory
# exit. Runs below the libraries' own start-up needs (the loader, LibTorch's static
# initialisers, before main) are not orfield's and are skipped. Usage: oom_test.sh ORFIELD_BINARY
set -uo pipefail
cli=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A route-only sequence (poses and route, no scans): no Embree, little memory of its own.
seq="$tmp/kitti/sequences/00"
mkdir -p "$seq"
for i in 0 1 2 3 4; do echo "1 0 0 0 0 1 0 0 0 0 1 $i"; done > "$seq/poses.txt"
printf 'P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 0 -1 0 0 0 0 -1 0 1 0 0 0\n' > "$seq/calib.txt"
printf '0 0 0\n50 0 0\n' > "$seq/guidance_osm.txt"
cat > "$tmp/big.yaml" <<'YAML'
name: big
driver: {plugin: replay, root: kitti, sequence: "00"}
observation: {resolution_m: 0.02, rows: 4096, cols: 4096}
fields:
  Ne: {plugin: nearest}
planners:
  Bez: {plugin: field_bezier}
ablation: [[Ne, Bez]]
YAML

oom=0
for mb in $(seq 300 100 4000); do
  out=$( (ulimit -v $((mb * 1024)); "$cli" ablate "$tmp/big.yaml" --out "$tmp/out_$mb" \
          --frames 0:1 --no-progress --log-level debug) 2>&1); rc=$?
  grep -q "\[orfield\]" <<<"$out" || continue  # stopped before orfield's code ran
  echo "limit $mb MB: exit $rc"
  case $rc in
    3) grep -qF "orfield: out of memory" <<<"$out" || { echo "$out" | tail -5; fail "exit 3 without the message"; }
       oom=$((oom + 1)) ;;
    0 | 1) [ "$oom" -gt 0 ] || fail "enough memory at $mb MB before any out-of-memory exit"
           echo "PASS: $oom limits ended in the out-of-memory exit, $mb MB was enough"
           exit 0 ;;
    *) echo "$out" | tail -5; fail "limit $mb MB: exit $rc (an uncaught exception aborts with 134)" ;;
  esac
done
fail "no limit up to 4000 MB was enough"
