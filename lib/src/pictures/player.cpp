#include "fapkit/pictures/player.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/streams/fap_unmasked.hpp"
#include "fapkit/pictures/render.hpp"
#include "core/json_text.hpp"
#include "pictures/svg_text.hpp"

namespace fapkit {
namespace {

using detail::json_string;

// Shortest text that reads back as the same double; JSON has no NaN or infinity.
std::string json_number(double value) {
  if (!std::isfinite(value)) throw InvalidArgument({}, fmt::format("{} cannot be written to the player", value));
  return fmt::format("{}", value);
}

template <typename Range, typename Format>
std::string json_array(const Range& items, Format format) {
  std::string out = "[";
  for (const auto& item : items) {
    if (out.size() > 1) out += ',';
    out += format(item);
  }
  return out + "]";
}

// The frontal step of each point a FAP moves, per unit of its value; empty for FAPs that move
// no point in the frontal plane.
std::string fap_moves(const FaceRig& rig, int fap, const std::vector<int>& shown_index) {
  std::vector<std::string> moves;
  if (fap_info(fap).in_plane())
    for (const FapStep& step : rig.steps(fap))
      moves.push_back(fmt::format("[{},{},{}]", shown_index[std::size_t(step.point)], json_number(step.model.x),
                                  json_number(step.model.y)));
  return json_array(moves, [](const std::string& s) { return s; });
}

std::string player_data(const FaceRig& rig, const PlayerTrack& track, const std::string& title) {
  const Face& face = rig.face();
  std::vector<int> shown_index(feature_point_count, -1);
  std::vector<std::string> points;
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (const auto& p = face.points[i]) {
      shown_index[i] = int(points.size());
      points.push_back(fmt::format("[{},{},{}]", json_string(feature_point_table()[i].id), json_number(p->x),
                                   json_number(p->y)));
    }

  std::vector<std::string> contours;
  for (const auto& contour : face_contours()) {
    std::vector<int> indices;
    for (const auto& id : contour)
      if (const int shown = shown_index[std::size_t(feature_point_index(id))]; shown >= 0) indices.push_back(shown);
    if (indices.size() >= 2) contours.push_back(json_array(indices, [](int i) { return std::to_string(i); }));
  }

  std::vector<std::string> fap_entries, value_columns;
  for (int n = 3; n <= fap_count; ++n) {
    if (!track.sets(n)) continue;
    const FapInfo& fap = fap_info(n);
    fap_entries.push_back(fmt::format("{{\"n\":{},\"name\":{},\"unit\":{},\"moves\":{}}}", n, json_string(fap.name),
                                      json_string(to_string(fap.unit)), fap_moves(rig, n, shown_index)));
    value_columns.push_back(json_array(track.values(n), [](double value) { return json_number(value); }));
  }

  auto verbatim = [](const std::string& s) { return s; };
  return fmt::format(
      "{{\"title\":{},\"face\":{},\"fps\":{},\"points\":{},\"contours\":{},\"faps\":{},\"numbers\":{},\"values\":{}}}",
      json_string(title), json_string(face.name), json_number(track.header().fps), json_array(points, verbatim),
      json_array(contours, verbatim), json_array(fap_entries, verbatim),
      json_array(track.numbers(), [](long long number) { return std::to_string(number); }),
      json_array(value_columns, verbatim));
}

constexpr std::string_view page_style = R"css(
body { font-family: system-ui, sans-serif; margin: 16px; color: #1d1d1f; background: #fafafa; }
h1 { font-size: 18px; margin: 0 0 10px 0; }
#main { display: flex; gap: 16px; align-items: flex-start; }
#face { width: 460px; height: 540px; background: #ffffff; border: 1px solid #d0d0d0; }
#side { flex: 1; min-width: 360px; }
#controls { display: flex; flex-wrap: wrap; gap: 8px; align-items: center; margin-bottom: 8px; }
#controls button { width: 72px; }
#slider { width: 100%; margin: 4px 0 8px 0; }
#frame-counter { font-variant-numeric: tabular-nums; font-weight: bold; }
#table-box { max-height: 430px; overflow-y: auto; border: 1px solid #d0d0d0; background: #ffffff; }
#values { border-collapse: collapse; width: 100%; font-size: 13px; }
#values td, #values th { padding: 2px 8px; text-align: left; }
#values td.value { text-align: right; font-variant-numeric: tabular-nums; }
#values tr { cursor: pointer; }
#values tr.chosen { background: #e6efff; }
#plot { width: 100%; height: 220px; margin-top: 12px; background: #ffffff; border: 1px solid #d0d0d0; }
#errors { color: #b00020; white-space: pre-wrap; }
.hint { font-size: 12px; color: #666666; }
)css";

constexpr std::string_view page_script = R"js(
"use strict";
const errors = document.getElementById("errors");
function report(message) { errors.hidden = false; errors.textContent += message + "\n"; }
window.onerror = (message, source, line, column) => { report(message + " (line " + line + ":" + column + ")"); };
window.addEventListener("unhandledrejection", (event) => { report("unhandled rejection: " + event.reason); });

const data = JSON.parse(document.getElementById("fap-data").textContent);
const svgNS = "http://www.w3.org/2000/svg";
const frameCount = data.numbers.length;
const fps = data.fps > 0 ? data.fps : 25;
const radiansPerAU = 1e-5;
const palette = ["#c0182a", "#1c4fa0", "#198038", "#b28600", "#8a3ffc", "#007d79", "#ee5396", "#6f6f6f"];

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
function pose(frame) {
  const at = data.points.map(([, x, y]) => [x, y]);
  data.faps.forEach((fap, column) => {
    const value = data.values[column][frame];
    if (value === 0) return;
    for (const [point, dx, dy] of fap.moves) { at[point][0] += value * dx; at[point][1] += value * dy; }
  });
  return at;
}
function drawFace(frame) {
  const at = pose(frame);
  at.forEach(([x, y], i) => { markers[i].setAttribute("cx", x); markers[i].setAttribute("cy", -y); });
  data.contours.forEach((contour, c) => {
    contours[c].setAttribute("points", contour.map((i) => at[i][0] + "," + -at[i][1]).join(" "));
  });
  // Positive roll tilts the top of the head toward the subject's right, the image's left.
  const roll = rollColumn >= 0 ? data.values[rollColumn][frame] * radiansPerAU * 180 / Math.PI : 0;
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
const peakOf = (column) => data.values[column].reduce((peak, v) => Math.max(peak, Math.abs(v)), 0);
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
    const points = data.values[column].map((v, frame) => frameX(frame) + "," + valueY(v)).join(" ");
    element("polyline", {points, fill: "none", stroke: colour, "stroke-width": 1.5, class: "series"}, plotLayer);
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
  drawFace(current);
  valueCells.forEach((cell, column) => { cell.textContent = data.values[column][current]; });
  slider.value = current;
  counter.textContent = "frame " + current + " of " + frameCount + " (number " + data.numbers[current] +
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
)js";

}  // namespace

void PlayerTrack::add(const FapFrame& frame) {
  FapFrame resolved = frame;
  resolver_.resolve(resolved);
  for (int n = 3; n <= fap_count; ++n) {
    auto& column = columns_[std::size_t(n)];
    if (frame.has(n) && !set_.test(std::size_t(n))) {
      // Before a FAP is first set, both policies resolve it to 0.
      set_.set(std::size_t(n));
      column.assign(numbers_.size(), 0.0);
    }
    if (set_.test(std::size_t(n))) column.push_back(resolved.value(n));
  }
  numbers_.push_back(frame.number);
}

PlayerTrack read_player_track(FapReader& reader) {
  PlayerTrack track(reader.header());
  FapFrame frame;
  while (reader.next(frame)) track.add(frame);
  return track;
}

std::string player_html(const FaceRig& rig, const FapStream& stream, const PlayerOptions& options) {
  PlayerTrack track(stream.header);
  for (const FapFrame& frame : stream.frames) track.add(frame);
  return player_html(rig, track, options);
}

std::string player_html(const FaceRig& rig, const PlayerTrack& track, const PlayerOptions& options) {
  if (track.size() == 0) throw InvalidArgument({}, "the stream has no frames: nothing to play");
  const std::string title = options.title.empty() ? track.header().name : options.title;
  const std::string shown_title = detail::svg_escape(title.empty() ? std::string("FAP stream") : title);
  return fmt::format(
      R"html(<!DOCTYPE html>
<html xmlns="http://www.w3.org/1999/xhtml" lang="en">
<head>
<meta charset="utf-8"/>
<meta name="viewport" content="width=device-width, initial-scale=1"/>
<title>{title} - fapkit player</title>
<style>{style}</style>
</head>
<body data-autoplay="{autoplay}">
<h1>{title} <span class="hint">on {face}, {fps} fps, {frames} frames</span></h1>
<pre id="errors" hidden="hidden"></pre>
<div id="main">
<svg id="face" xmlns="http://www.w3.org/2000/svg"></svg>
<div id="side">
<div id="controls">
<button id="play" type="button">Play</button>
<label>speed <select id="speed">
<option value="0.25">0.25x</option><option value="0.5">0.5x</option>
<option value="1" selected="selected">1x</option><option value="2">2x</option><option value="4">4x</option>
</select></label>
<label><input id="loop" type="checkbox" checked="checked"/> loop</label>
<span id="frame-counter">frame 0 of {frames}</span>
</div>
<input id="slider" type="range" min="0" max="0" step="1" value="0"/>
<div class="hint">Click rows to add or remove FAPs from the plot; space plays and pauses.</div>
<div id="table-box"><table id="values">
<thead><tr><th>FAP</th><th>name</th><th>unit</th><th>value</th></tr></thead><tbody id="value-rows"></tbody>
</table></div>
</div>
</div>
<svg id="plot" xmlns="http://www.w3.org/2000/svg"></svg>
<script type="application/json" id="fap-data">{data}</script>
<script>//<![CDATA[
{script}
//]]></script>
</body>
</html>
)html",
      fmt::arg("title", shown_title), fmt::arg("style", page_style), fmt::arg("autoplay", options.autoplay ? 1 : 0),
      fmt::arg("face", detail::svg_escape(rig.face().name)), fmt::arg("fps", track.header().fps),
      fmt::arg("frames", track.size()), fmt::arg("data", player_data(rig, track, title)),
      fmt::arg("script", page_script));
}

}  // namespace fapkit
