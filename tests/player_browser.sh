#!/usr/bin/env bash
# The player in a real browser: generates a player page for a stream, loads it in headless
# chromium, and checks that the frame counter advanced without script errors and that a
# screenshot shows the face. Exits 77 (ctest SKIP_RETURN_CODE) when chromium is absent.
# Usage: player_browser.sh FAPKIT STREAM.fap
set -euo pipefail
fapkit=$1
stream=$2
skip=77

browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z "$browser" ]]; then
  echo "SKIPPED: chromium is not installed (Debian: apt-get install chromium); the player was not tested in a browser"
  exit "$skip"
fi
if ! command -v python3 >/dev/null; then
  echo "SKIPPED: python3 is not installed; it reads the browser's output"
  exit "$skip"
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$fapkit" player "$stream" -o "$work/player.html"

run_browser() {
  local profile
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --user-data-dir="$profile" "$@" 2>>"$work/browser.log"
}

# Three seconds of virtual time at the stream's fps: the page autoplays, so the counter moves.
run_browser --virtual-time-budget=3000 --dump-dom "file://$work/player.html" >"$work/dom.html"
python3 - "$work/dom.html" <<'PY'
import re, sys
dom = open(sys.argv[1], encoding="utf-8").read()
errors = re.search(r'<pre id="errors"[^>]*>(.*?)</pre>', dom, re.S)
if errors is None or errors.group(1).strip():
    sys.exit("script errors on the page: %r" % (errors.group(1) if errors else "no #errors element"))
if 'data-ready="1"' not in dom:
    sys.exit("the page's script did not finish setting up")
counter = re.search(r'id="frame-counter">frame (\d+) of (\d+)', dom)
if counter is None:
    sys.exit("no frame counter in the DOM after load")
frame, total = int(counter.group(1)), int(counter.group(2))
if frame < 10:
    sys.exit("the frame counter did not advance: frame %d of %d after 3 s" % (frame, total))
markers = len(re.findall(r'<circle[^>]*class="fp"', dom))
if markers < 20:
    sys.exit("the face has %d feature-point markers" % markers)
print("DOM: frame %d of %d after 3 s of virtual time, %d markers, no script errors" % (frame, total, markers))
PY

run_browser --virtual-time-budget=1000 --window-size=1280,900 --screenshot="$work/shot.png" "file://$work/player.html" >/dev/null
python3 - "$work/shot.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
if data[:8] != b"\x89PNG\r\n\x1a\n":
    sys.exit("the screenshot is not a PNG")
pos, chunks = 8, {}
idat = b""
while pos < len(data):
    length, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + length]
    if kind == b"IHDR": chunks["IHDR"] = body
    if kind == b"IDAT": idat += body
    pos += 12 + length
width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunks["IHDR"])
channels = {2: 3, 6: 4}.get(colour)
if depth != 8 or channels is None or interlace:
    sys.exit("unexpected PNG layout: depth %d, colour type %d, interlace %d" % (depth, colour, interlace))
raw = zlib.decompress(idat)
stride = width * channels
rows, previous = [], bytearray(stride)
for y in range(height):
    kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - channels] if i >= channels else 0
        b, c = previous[i], previous[i - channels] if i >= channels else 0
        if kind == 1: line[i] = (line[i] + a) & 255
        elif kind == 2: line[i] = (line[i] + b) & 255
        elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif kind == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(bytes(line))
    previous = line
colours, marker_red = set(), 0
for y, line in enumerate(rows):
    for x in range(0, stride, channels):
        r, g, b = line[x], line[x + 1], line[x + 2]
        colours.add((r, g, b))
        # The face's markers are red (#c0182a) and the face sits top left (the plot, which
        # uses the same red, is below it).
        if r > 150 and g < 80 and b < 90 and x < 0.38 * stride and y < 0.62 * height: marker_red += 1
if len(colours) < 16:
    sys.exit("the screenshot is blank: %d distinct colours" % len(colours))
if marker_red < 200:
    sys.exit("the screenshot shows no face: %d marker-red pixels" % marker_red)
print("screenshot: %dx%d, %d distinct colours, %d marker-red pixels" % (width, height, len(colours), marker_red))
PY
