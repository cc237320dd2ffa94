"use strict";
const errors = document.getElementById("errors");
function report(message) { errors.hidden = false; errors.textContent += message + "\n"; }
window.onerror = (message, source, line, column) => { report(message + " (line " + line + ":" + column + ")"); };
window.addEventListener("unhandledrejection", (event) => { report("unhandled rejection: " + event.reason); });

const data = JSON.parse(document.getElementById("fap-data").textContent);
const svgNS = "http://www.w3.org/2000/svg";
const frameCount = data.frames;
const fps = data.fps > 0 ? data.fps : 25;
const radiansPerAU = 1e-5;
const palette = ["#c0182a", "#1c4fa0", "#198038", "#b28600", "#8a3ffc", "#007d79", "#ee5396", "#6f6f6f"];

// --- the frames: chunks in the head, decoded when one of their frames is shown ---
const columnOf = new Map(data.faps.map((fap, column) => [fap.n, column]));
const numberList = (text) => (text ? text.split(" ").map(Number) : []);
const chunks = Array.from(document.querySelectorAll("script.fap-chunk"), (node) => {
  const faps = numberList(node.dataset.faps).map((n) => columnOf.get(n));
  const low = numberList(node.dataset.low), high = numberList(node.dataset.high);
  const peak = new Float64Array(data.faps.length);
  faps.forEach((column, k) => { peak[column] = Math.max(Math.abs(low[k]), Math.abs(high[k])); });
  return {node, first: Number(node.dataset.first), frames: Number(node.dataset.frames), faps, low, high, peak};
});
// A column: "i" and zigzag LEB128 deltas of integers, or "f" and little-endian float64s.
function decodeColumn(text, count) {
  const bytes = atob(text.slice(1));
  const values = new Float64Array(count);
  if (text[0] === "f") {
    const view = new DataView(Uint8Array.from(bytes, (c) => c.charCodeAt(0)).buffer);
    for (let i = 0; i < count; i++) values[i] = view.getFloat64(8 * i, true);
    return values;
  }
  let at = 0, value = 0;
  for (let i = 0; i < count; i++) {
    let code = 0, scale = 1, byte;
    do { byte = bytes.charCodeAt(at++); code += (byte & 127) * scale; scale *= 128; } while (byte & 128);
    value += code % 2 === 1 ? -(code + 1) / 2 : code / 2;
    values[i] = value;
  }
  return values;
}
const decoded = new Map();  // the last few chunks decoded, oldest first
const keptChunks = 8;
function chunk(index) {
  let found = decoded.get(index);
  if (found) return found;
  const {node, frames, faps} = chunks[index];
  const parts = node.textContent.split(" ");
  const columns = new Array(data.faps.length).fill(null);  // null: 0 in every frame of the chunk
  faps.forEach((column, k) => { columns[column] = decodeColumn(parts[k + 1], frames); });
  found = {numbers: decodeColumn(parts[0], frames), columns};
  if (decoded.size >= keptChunks) decoded.delete(decoded.keys().next().value);
  decoded.set(index, found);
  return found;
}
// The frame's number and a value per column of data.faps.
function frameAt(frame) {
  const index = Math.min(Math.floor(frame / data.chunk), chunks.length - 1);
  const {numbers, columns} = chunk(index), offset = frame - chunks[index].first;
  return {number: numbers[offset], values: columns.map((values) => (values ? values[offset] : 0))};
}

function element(name, attributes, parent) {
  const node = document.createElementNS(svgNS, name);
  for (const key in attributes) node.setAttribute(key, attributes[key]);
  if (parent) parent.appendChild(node);
  return node;
}

// --- the face: model coordinates (y up) drawn with y negated ---
const face = document.getElementById("face");
let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
for (const [, x, y] of data.points) {
  minX = Math.min(minX, x); maxX = Math.max(maxX, x); minY = Math.min(minY, y); maxY = Math.max(maxY, y);
}
const size = Math.max(maxX - minX, maxY - minY, 1e-9);
const pad = 0.12 * size;
face.setAttribute("viewBox", [minX - pad, -maxY - pad, maxX - minX + 2 * pad, maxY - minY + 2 * pad].join(" "));
const pivot = [(minX + maxX) / 2, (minY + maxY) / 2];
// The neutral face stays behind the moving one, for comparison.
const neutral = element("g", {id: "neutral", fill: "none", stroke: "#b0b0b0", "stroke-width": size / 400}, face);
for (const contour of data.contours) {
  element("polyline", {points: contour.map((i) => data.points[i][1] + "," + -data.points[i][2]).join(" ")}, neutral);
}
const head = element("g", {id: "head"}, face);
const contours = data.contours.map(() =>
  element("polyline", {fill: "none", stroke: "#404040", "stroke-width": size / 300, "stroke-linejoin": "round"}, head));
const markers = data.points.map(([id]) => {
  const marker = element("circle", {r: size / 130, fill: "#c0182a", class: "fp"}, head);
  element("title", {}, marker).textContent = id;
  return marker;
});

const rollColumn = data.faps.findIndex((fap) => fap.n === 50);
function pose(values) {
  const at = data.points.map(([, x, y]) => [x, y]);
  data.faps.forEach((fap, column) => {
    const value = values[column];
    if (value === 0) return;
    for (const [point, dx, dy] of fap.moves) { at[point][0] += value * dx; at[point][1] += value * dy; }
  });
  return at;
}
function drawFace(values) {
  const at = pose(values);
  at.forEach(([x, y], i) => { markers[i].setAttribute("cx", x); markers[i].setAttribute("cy", -y); });
  data.contours.forEach((contour, c) => {
    contours[c].setAttribute("points", contour.map((i) => at[i][0] + "," + -at[i][1]).join(" "));
  });
  // Positive roll tilts the top of the head toward the subject's right, the image's left.
  const roll = rollColumn >= 0 ? values[rollColumn] * radiansPerAU * 180 / Math.PI : 0;
  head.setAttribute("transform", "rotate(" + -roll + " " + pivot[0] + " " + -pivot[1] + ")");
}

// --- the values table; a click on a row adds its FAP to the plot or takes it away ---
const tableRows = document.getElementById("value-rows");
const chosen = new Set();
const valueCells = data.faps.map((fap, column) => {
  const row = tableRows.insertRow();
  row.dataset.fap = fap.n;
  row.insertCell().textContent = fap.n;
  row.insertCell().textContent = fap.name;
  row.insertCell().textContent = fap.unit;
  const cell = row.insertCell();
  cell.className = "value";
  row.addEventListener("click", () => {
    if (chosen.has(column)) chosen.delete(column); else chosen.add(column);
    drawPlot();
  });
  return cell;
});
// Chosen at first: the three moving FAPs of largest magnitude.
const peakOf = (column) => chunks.reduce((peak, part) => Math.max(peak, part.peak[column]), 0);
data.faps.map((fap, column) => [peakOf(column), column, fap.moves.length])
  .filter(([peak, , moves]) => peak > 0 && moves > 0)
  .sort((a, b) => b[0] - a[0]).slice(0, 3).forEach(([, column]) => chosen.add(column));

// --- the plot of the chosen FAPs over time ---
const plot = document.getElementById("plot");
const plotWidth = 1000, plotHeight = 220, plotLeft = 50, plotRight = 990, plotTop = 14, plotBottom = 200;
plot.setAttribute("viewBox", "0 0 " + plotWidth + " " + plotHeight);
plot.setAttribute("preserveAspectRatio", "none");
const plotLayer = element("g", {}, plot);
const cursor = element("line", {y1: plotTop, y2: plotBottom, stroke: "#000000", "stroke-width": 1.2, id: "cursor"}, plot);
const frameX = (frame) => plotLeft + (plotRight - plotLeft) * (frameCount > 1 ? frame / (frameCount - 1) : 0);
// Every frame of a short stream; a long one as the band between each chunk's smallest and
// largest value (its highs left to right, then its lows back).
const exactPlotFrames = 8192;
function series(column) {
  if (frameCount <= exactPlotFrames)
    return chunks.flatMap((part, index) =>
      Array.from(chunk(index).columns[column] || new Float64Array(part.frames), (v, k) => [part.first + k, v]));
  const range = (part) => {
    const k = part.faps.indexOf(column);
    return k >= 0 ? [part.low[k], part.high[k]] : [0, 0];
  };
  const ends = (part) => [part.first, part.first + part.frames - 1];
  const highs = chunks.flatMap((part) => ends(part).map((frame) => [frame, range(part)[1]]));
  const lows = chunks.flatMap((part) => ends(part).map((frame) => [frame, range(part)[0]]));
  return highs.concat(lows.reverse());
}
function drawPlot() {
  plotLayer.textContent = "";
  Array.from(tableRows.rows).forEach((row, column) => row.classList.toggle("chosen", chosen.has(column)));
  const columns = Array.from(chosen).sort((a, b) => a - b);
  const peak = columns.reduce((largest, column) => Math.max(largest, peakOf(column)), 1);
  const valueY = (v) => (plotTop + plotBottom) / 2 - v / peak * (plotBottom - plotTop) / 2;
  element("line", {x1: plotLeft, x2: plotRight, y1: valueY(0), y2: valueY(0), stroke: "#c0c0c0"}, plotLayer);
  for (const v of [peak, -peak]) {
    const label = element("text", {x: 4, y: valueY(v) + (v > 0 ? 10 : -2), "font-size": 11, fill: "#666666"}, plotLayer);
    label.textContent = String(v);
  }
  columns.forEach((column, k) => {
    const colour = palette[k % palette.length];
    const points = series(column).map(([frame, v]) => frameX(frame) + "," + valueY(v)).join(" ");
    if (frameCount <= exactPlotFrames)
      element("polyline", {points, fill: "none", stroke: colour, "stroke-width": 1.5, class: "series"}, plotLayer);
    else
      element("polygon", {points, fill: colour, "fill-opacity": 0.25, stroke: colour, "stroke-width": 1, class: "series"},
        plotLayer);
    const name = element("text", {x: plotLeft + 8 + 170 * k, y: plotHeight - 4, "font-size": 12, fill: colour}, plotLayer);
    name.textContent = data.faps[column].n + " " + data.faps[column].name;
  });
}
plot.addEventListener("click", (event) => {
  const box = plot.getBoundingClientRect();
  const x = (event.clientX - box.left) / box.width * plotWidth;
  seek(Math.round((x - plotLeft) / (plotRight - plotLeft) * (frameCount - 1)));
});

// --- playback ---
const counter = document.getElementById("frame-counter");
const slider = document.getElementById("slider");
const playButton = document.getElementById("play");
const speedChoice = document.getElementById("speed");
const loopChoice = document.getElementById("loop");
slider.max = Math.max(0, frameCount - 1);
let current = 0, playing = false, timer = 0, startTime = 0, startFrame = 0;

function show(frame) {
  current = Math.min(Math.max(frame, 0), Math.max(frameCount - 1, 0));
  if (frameCount === 0) { counter.textContent = "no frames"; return; }
  const {number, values} = frameAt(current);
  drawFace(values);
  valueCells.forEach((cell, column) => { cell.textContent = values[column]; });
  slider.value = current;
  counter.textContent = "frame " + current + " of " + frameCount + " (number " + number +
    ", " + (current / fps).toFixed(2) + " s)";
  cursor.setAttribute("x1", frameX(current));
  cursor.setAttribute("x2", frameX(current));
  document.body.dataset.frame = current;
}
function restartClock() { startTime = performance.now(); startFrame = current; }
function tick() {
  if (!playing) return;
  const speed = Number(speedChoice.value);
  let frame = startFrame + Math.floor((performance.now() - startTime) / 1000 * fps * speed);
  if (frame >= frameCount) {
    if (loopChoice.checked) frame %= frameCount;
    else { show(frameCount - 1); pause(); return; }
  }
  if (frame !== current) show(frame);
  timer = setTimeout(tick, Math.max(4, 500 / (fps * speed)));
}
function play() {
  if (frameCount < 2) return;
  if (current >= frameCount - 1 && !loopChoice.checked) show(0);
  playing = true; playButton.textContent = "Pause"; restartClock(); tick();
}
function pause() { playing = false; playButton.textContent = "Play"; clearTimeout(timer); }
function seek(frame) { show(frame); restartClock(); }
playButton.addEventListener("click", () => { if (playing) pause(); else play(); });
slider.addEventListener("input", () => seek(Number(slider.value)));
speedChoice.addEventListener("change", restartClock);
document.addEventListener("keydown", (event) => {
  if (event.code === "Space" && event.target.tagName !== "SELECT") { event.preventDefault(); playButton.click(); }
});

show(0);
drawPlot();
document.body.dataset.ready = "1";
if (document.body.dataset.autoplay === "1") play();
