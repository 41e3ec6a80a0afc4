#!/usr/bin/env bash
# report.html opens from the run folder with no server: a small ablation on the simulated town
# writes it; every <img> it names exists in the folder; headless Chromium (Debian's `chromium`,
# /usr/bin/chromium) renders it from file:// into a screenshot that is written and not blank, and
# whose saturated pixels show that the pictures loaded (the tables alone are black, white and
# grey). Skipped (exit 77, with the reason) only where chromium is absent.
# usage: report_chromium_test.sh CLI
set -euo pipefail
cli=$1
tmp=$(mktemp -d)
[ -n "${KEEP_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cat > "$tmp/report.yaml" <<YAML
name: report
seed: 7
driver: {plugin: sim, config: $PWD/configs/sim/european.yaml, seed: 7, frames: 12}
observation: {free_space: labels, route_alignment: causal}
evaluation: {metrics: paper, time_budget_ms: 50, viz_every: 6, viz_max_frames: 2}
fields:
  IOr: {plugin: initial}
planners:
  Bez: {plugin: field_bezier}
  Mo: {plugin: rrt_star}
ablation:
  - [none, Mo]
  - [IOr, Bez]
YAML
"$cli" ablate "$tmp/report.yaml" --out "$tmp/run" --no-progress --log-level warn >/dev/null ||
  fail "ablate exited $?"
run=$tmp/run
[ -s "$run/report.html" ] || fail "no report.html in the run folder"

# Every picture is referenced by a relative path that exists; every picture of viz/ is shown.
srcs=$(grep -o '<img src="[^"]*"' "$run/report.html" | sed 's/<img src="//; s/"$//')
[ -n "$srcs" ] || fail "report.html shows no picture"
for s in $srcs; do
  case $s in /* | *://*) fail "picture $s is not a path inside the run folder" ;; esac
  [ -s "$run/$s" ] || fail "report.html shows $s, which is not in the run folder"
done
shown=$(echo "$srcs" | wc -l)
on_disk=$(find "$run/viz" -name '*.png' | wc -l)
[ "$shown" -eq "$on_disk" ] || fail "report.html shows $shown pictures, viz/ holds $on_disk"
grep -q 'viz/fused_00.png' "$run/report.html" || fail "the fused trajectories are not shown"
grep -q '<td>uturn_left</td>' "$run/report.html" || fail "the category table lacks uturn_left"

browser=$(command -v chromium || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium is not installed (Debian package chromium; scripts/install-deps.sh)"
  exit 77
fi
shot=$tmp/shot.png
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars \
  --user-data-dir="$tmp/profile" --window-size=1400,5000 --screenshot="$shot" \
  "file://$run/report.html" >"$tmp/chromium.log" 2>&1 || {
  tail -5 "$tmp/chromium.log" >&2
  fail "chromium exited $? (or ran past 120 s)"
}
[ -s "$shot" ] || fail "chromium wrote no screenshot"

# Decode the PNG (zlib and the five PNG filters; no imaging module needed) and count.
python3 - "$shot" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, width = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
        assert depth == 8 and colour in (2, 6) and interlace == 0, (depth, colour, interlace)
        bpp = 3 if colour == 2 else 4
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
stride = width * bpp
prev = bytearray(stride)
saturated = nonwhite = 0
colours = set()
for y in range(height):
    f = raw[y * (stride + 1)]
    line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    prev = line
    if y % 2:
        continue  # every other row is plenty
    for x in range(0, width, 2):
        r, g, bl = line[x * bpp:x * bpp + 3]
        colours.add((r >> 3, g >> 3, bl >> 3))
        nonwhite += (r, g, bl) != (255, 255, 255)
        saturated += max(r, g, bl) - min(r, g, bl) > 100
samples = ((height + 1) // 2) * ((width + 1) // 2)
print("screenshot %d x %d: %d colours, %.1f %% not white, %.1f %% saturated"
      % (width, height, len(colours), 100.0 * nonwhite / samples, 100.0 * saturated / samples))
assert len(colours) > 50, "the screenshot is (nearly) uniform"
assert nonwhite > 0.05 * samples, "the screenshot is nearly blank"
assert saturated > 0.01 * samples, "no pictures in the screenshot (did the <img>s load?)"
PY
echo "ok: report.html shows $shown pictures and renders in chromium"
