#include "fapkit/pictures/player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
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

std::string player_data(const FaceRig& rig, const std::bitset<fap_count + 1>& set, double fps, long long frames,
                        std::size_t chunk_frames, const std::string& title) {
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

  std::vector<std::string> fap_entries;
  for (int n = 3; n <= fap_count; ++n) {
    if (!set.test(std::size_t(n))) continue;
    const FapInfo& fap = fap_info(n);
    fap_entries.push_back(fmt::format("{{\"n\":{},\"name\":{},\"unit\":{},\"moves\":{}}}", n, json_string(fap.name),
                                      json_string(to_string(fap.unit)), fap_moves(rig, n, shown_index)));
  }

  auto verbatim = [](const std::string& s) { return s; };
  return fmt::format(
      "{{\"title\":{},\"face\":{},\"fps\":{},\"points\":{},\"contours\":{},\"faps\":{},\"frames\":{},\"chunk\":{}}}",
      json_string(title), json_string(face.name), json_number(fps), json_array(points, verbatim),
      json_array(contours, verbatim), json_array(fap_entries, verbatim), frames, chunk_frames);
}

constexpr std::string_view base64_alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void append_base64(std::string& out, const std::vector<std::uint8_t>& bytes) {
  const std::size_t start = out.size();
  out.resize(start + (bytes.size() + 2) / 3 * 4);
  char* to = out.data() + start;
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3, to += 4) {
    const std::uint32_t v = std::uint32_t(bytes[i]) << 16 | std::uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];
    to[0] = base64_alphabet[v >> 18], to[1] = base64_alphabet[(v >> 12) & 63];
    to[2] = base64_alphabet[(v >> 6) & 63], to[3] = base64_alphabet[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = std::uint32_t(bytes[i]) << 16 | (rest == 2 ? std::uint32_t(bytes[i + 1]) << 8 : 0);
    to[0] = base64_alphabet[v >> 18], to[1] = base64_alphabet[(v >> 12) & 63];
    to[2] = rest == 2 ? base64_alphabet[(v >> 6) & 63] : '=';
    to[3] = '=';
  }
}

// Integers up to this magnitude go as deltas: their zigzag codes stay exact in the page's
// doubles (below 2^53).
constexpr double largest_delta_coded = 0x1p50;

// One column: "i" and zigzag LEB128 deltas when every value is an integer of moderate size
// (FAP values, frame numbers), "f" and the float64s otherwise.
void append_column(std::string& out, const std::vector<double>& values, std::vector<std::uint8_t>& bytes) {
  bytes.clear();
  const bool integers = std::all_of(values.begin(), values.end(), [](double v) {
    return std::abs(v) <= largest_delta_coded && v == std::trunc(v);
  });
  if (integers) {
    std::int64_t previous = 0;
    for (double value : values) {
      const auto v = static_cast<std::int64_t>(value);
      const std::int64_t delta = v - previous;
      previous = v;
      auto zigzag = static_cast<std::uint64_t>(delta < 0 ? -2 * delta - 1 : 2 * delta);
      for (; zigzag >= 0x80; zigzag >>= 7) bytes.push_back(std::uint8_t(zigzag | 0x80));
      bytes.push_back(std::uint8_t(zigzag));
    }
  } else {
    for (double value : values) {
      std::uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      for (int k = 0; k < 8; ++k) bytes.push_back(std::uint8_t(bits >> (8 * k)));
    }
  }
  out += integers ? 'i' : 'f';
  append_base64(out, bytes);
}

// The title as the page shows it.
std::string shown_title(const std::string& title) {
  return detail::xml_escape(title.empty() ? std::string("FAP stream") : title);
}

}  // namespace

PlayerPageWriter::PlayerPageWriter(std::ostream& out, const FaceRig& rig, FapHeader header, PlayerOptions options)
    : out_(out), rig_(rig), header_(std::move(header)), options_(std::move(options)) {
  if (options_.chunk_frames == 0) throw InvalidArgument({}, "the player's chunks need at least one frame");
  if (options_.title.empty()) options_.title = header_.name;
  numbers_.reserve(options_.chunk_frames);
}

void PlayerPageWriter::add(const FapFrame& frame) {
  FapFrame resolved = frame;
  resolver_.resolve(resolved);
  for (int n = 3; n <= fap_count; ++n) {
    const double value = resolved.value(n);
    if (!std::isfinite(value))
      throw InvalidArgument({}, fmt::format("FAP {} of frame {}: {} cannot be written to the player", n, frame.number, value));
    // Before a FAP is first set, both policies resolve it to 0.
    if (frame.has(n)) set_.set(std::size_t(n));
    columns_[std::size_t(n)].push_back(value);
  }
  numbers_.push_back(static_cast<double>(frame.number));
  ++frames_;
  if (numbers_.size() == options_.chunk_frames) flush_chunk();
}

void PlayerPageWriter::write_head() {
  out_ << fmt::format(R"html(<!DOCTYPE html>
<html xmlns="http://www.w3.org/1999/xhtml" lang="en">
<head>
<meta charset="utf-8"/>
<meta name="viewport" content="width=device-width, initial-scale=1"/>
<title>{title} - fapkit player</title>
<style>
{style}</style>
)html",
                      fmt::arg("title", shown_title(options_.title)), fmt::arg("style", detail::embedded_asset("player.css")));
  head_written_ = true;
}

void PlayerPageWriter::flush_chunk() {
  if (!head_written_) write_head();
  const long long first = frames_ - static_cast<long long>(numbers_.size());
  std::string faps, low, high;
  for (int n = 3; n <= fap_count; ++n) {
    if (!set_.test(std::size_t(n))) continue;
    const auto [smallest, largest] = std::minmax_element(columns_[std::size_t(n)].begin(), columns_[std::size_t(n)].end());
    const char* separator = faps.empty() ? "" : " ";
    faps += fmt::format("{}{}", separator, n);
    low += fmt::format("{}{}", separator, *smallest);
    high += fmt::format("{}{}", separator, *largest);
  }
  text_.clear();
  fmt::format_to(std::back_inserter(text_),
                 R"(<script type="application/octet-stream" class="fap-chunk" data-first="{}" data-frames="{}" )"
                 R"(data-faps="{}" data-low="{}" data-high="{}">)",
                 first, numbers_.size(), faps, low, high);
  std::vector<std::uint8_t> bytes;
  append_column(text_, numbers_, bytes);
  for (int n = 3; n <= fap_count; ++n)
    if (set_.test(std::size_t(n))) text_ += ' ', append_column(text_, columns_[std::size_t(n)], bytes);
  text_ += "</script>\n";
  out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
  numbers_.clear();
  for (auto& column : columns_) column.clear();
}

void PlayerPageWriter::finish() {
  if (frames_ == 0) throw InvalidArgument({}, "the stream has no frames: nothing to play");
  if (!numbers_.empty()) flush_chunk();
  out_ << fmt::format(
      R"html(</head>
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
      fmt::arg("title", shown_title(options_.title)),
      fmt::arg("autoplay", options_.autoplay ? 1 : 0), fmt::arg("face", detail::xml_escape(rig_.face().name)),
      fmt::arg("fps", header_.fps), fmt::arg("frames", frames_),
      fmt::arg("data", player_data(rig_, set_, header_.fps, frames_, options_.chunk_frames, options_.title)),
      fmt::arg("script", detail::embedded_asset("player.js")));
  out_.flush();
}

void write_player_page(FapReader& reader, const FaceRig& rig, std::ostream& out, const PlayerOptions& options) {
  PlayerOptions titled = options;
  // A stream whose header names nothing is called by its file's name.
  if (titled.title.empty() && reader.header().name.empty())
    titled.title = std::filesystem::path(reader.name()).filename().string();
  PlayerPageWriter writer(out, rig, reader.header(), titled);
  FapFrame frame;
  while (reader.next(frame)) writer.add(frame);
  writer.finish();
}

std::string player_html(const FaceRig& rig, const FapStream& stream, const PlayerOptions& options) {
  std::ostringstream page;
  PlayerPageWriter writer(page, rig, stream.header, options);
  for (const FapFrame& frame : stream.frames) writer.add(frame);
  writer.finish();
  return std::move(page).str();
}

}  // namespace fapkit
