#include "fapkit/pictures/player.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/streams/fap_unmasked.hpp"
#include "fapkit/pictures/render.hpp"
#include "core/json_text.hpp"
#include "pictures/embedded_assets.hpp"
#include "core/xml_text.hpp"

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
  const std::string shown_title = detail::xml_escape(title.empty() ? std::string("FAP stream") : title);
  return fmt::format(
      R"html(<!DOCTYPE html>
<html xmlns="http://www.w3.org/1999/xhtml" lang="en">
<head>
<meta charset="utf-8"/>
<meta name="viewport" content="width=device-width, initial-scale=1"/>
<title>{title} - fapkit player</title>
<style>
{style}</style>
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
      fmt::arg("title", shown_title), fmt::arg("style", detail::embedded_asset("player.css")), fmt::arg("autoplay", options.autoplay ? 1 : 0),
      fmt::arg("face", detail::xml_escape(rig.face().name)), fmt::arg("fps", track.header().fps),
      fmt::arg("frames", track.size()), fmt::arg("data", player_data(rig, track, title)),
      fmt::arg("script", detail::embedded_asset("player.js")));
}

}  // namespace fapkit
