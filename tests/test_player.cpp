#include <fmt/format.h>
#include <pugixml.hpp>

#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "fapkit/pictures/player.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// The page is also well-formed XML, so that it can be checked here without a browser.
pugi::xml_document parse_page(const std::string& html) { return parse_xml(html, "html"); }

pugi::xml_node by_id(const pugi::xml_document& document, const std::string& id) {
  return document.select_node(fmt::format("//*[@id='{}']", id).c_str()).node();
}

std::string embedded_data(const pugi::xml_document& document) {
  const pugi::xml_node data = by_id(document, "fap-data");
  REQUIRE(data);
  CHECK(std::string(data.attribute("type").value()) == "application/json");
  return data.child_value();
}

// The page's chunks of frames, decoded as its script decodes them (player.hpp): per chunk its
// first frame, and per column (frame numbers first, then each FAP it carries) the values.
struct Chunk {
  long long first = 0;
  std::size_t frames = 0;
  std::vector<int> faps;
  std::vector<double> numbers;
  std::map<int, std::vector<double>> values;
  std::map<int, std::pair<double, double>> range;  // data-low, data-high
  std::vector<char> kinds;                         // each column's letter
};

std::vector<std::uint8_t> from_base64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> bytes;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    const auto at = alphabet.find(c);
    REQUIRE(at != std::string::npos);
    bits = bits << 6 | std::uint32_t(at), count += 6;
    if (count >= 8) count -= 8, bytes.push_back(std::uint8_t(bits >> count));
  }
  return bytes;
}

std::vector<double> decode_column(const std::string& text, std::size_t count, char& kind) {
  REQUIRE(!text.empty());
  kind = text[0];
  const auto bytes = from_base64(text.substr(1));
  std::vector<double> values;
  std::size_t at = 0;
  if (kind == 'f') {
    REQUIRE(bytes.size() == 8 * count);
    for (std::size_t i = 0; i < count; ++i) {
      std::uint64_t bits = 0;
      for (int k = 0; k < 8; ++k) bits |= std::uint64_t(bytes[at++]) << (8 * k);
      double value;
      std::memcpy(&value, &bits, sizeof value);
      values.push_back(value);
    }
    return values;
  }
  REQUIRE(kind == 'i');
  double value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t code = 0;
    for (int shift = 0;; shift += 7) {
      REQUIRE(at < bytes.size());
      code |= std::uint64_t(bytes[at] & 127) << shift;
      if (!(bytes[at++] & 128)) break;
    }
    value += code % 2 ? -double((code + 1) / 2) : double(code / 2);
    values.push_back(value);
  }
  CHECK(at == bytes.size());
  return values;
}

std::vector<double> numbers_of(const std::string& list) {
  std::vector<double> out;
  std::istringstream in(list);
  for (double x; in >> x;) out.push_back(x);
  return out;
}

std::vector<Chunk> chunks_of(const pugi::xml_document& document) {
  std::vector<Chunk> chunks;
  for (const auto& found : document.select_nodes("//*[@class='fap-chunk']")) {
    const pugi::xml_node node = found.node();
    CHECK(std::string(node.name()) == "script");
    CHECK(std::string(node.parent().name()) == "head");
    CHECK(std::string(node.attribute("type").value()) == "application/octet-stream");
    Chunk chunk;
    chunk.first = node.attribute("data-first").as_llong();
    chunk.frames = std::size_t(node.attribute("data-frames").as_ullong());
    for (double n : numbers_of(node.attribute("data-faps").value())) chunk.faps.push_back(int(n));
    const auto low = numbers_of(node.attribute("data-low").value()), high = numbers_of(node.attribute("data-high").value());
    REQUIRE(low.size() == chunk.faps.size());
    REQUIRE(high.size() == chunk.faps.size());
    std::istringstream columns(node.child_value());
    std::string column;
    char kind = 0;
    REQUIRE(bool(columns >> column));
    chunk.numbers = decode_column(column, chunk.frames, kind);
    chunk.kinds.push_back(kind);
    for (std::size_t k = 0; k < chunk.faps.size(); ++k) {
      REQUIRE(bool(columns >> column));
      chunk.values[chunk.faps[k]] = decode_column(column, chunk.frames, kind);
      chunk.kinds.push_back(kind);
      chunk.range[chunk.faps[k]] = {low[k], high[k]};
    }
    CHECK_FALSE(bool(columns >> column));
    chunks.push_back(chunk);
  }
  return chunks;
}

PlayerOptions in_chunks_of(std::size_t frames) {
  PlayerOptions options;
  options.chunk_frames = frames;
  return options;
}

FapStream two_frames() {
  FapStream stream;
  stream.header.name = "two";
  stream.header.fps = 30;
  FapFrame first, second;
  first.number = 0;
  first.set(53, 200);
  first.set(3, 100);
  second.number = 1;
  second.set(53, -50);  // FAP 3 is not set: it holds 100
  stream.frames = {first, second};
  return stream;
}

int shown_index(const Face& face, const std::string& id) {
  int index = 0;
  for (int i = 0; i < feature_point_index(id); ++i)
    if (face.points[std::size_t(i)]) ++index;
  return index;
}

}  // namespace

TEST_CASE("the player is one self-contained page with its controls") {
  const std::string html = player_html(default_rig(), two_frames());
  const auto document = parse_page(html);
  for (const char* id : {"face", "frame-counter", "play", "slider", "speed", "loop", "values", "plot", "errors"})
    CHECK_MESSAGE(by_id(document, id), id);
  CHECK(std::string(by_id(document, "slider").attribute("type").value()) == "range");
  CHECK(document.select_nodes("//*[@src]").empty());
  CHECK(document.select_nodes("//*[@href]").empty());
  CHECK(document.select_nodes("//*[local-name()='link']").empty());
  for (const char* outside : {"http://", "https://", "url(", "@import", "fetch(", "XMLHttpRequest"}) {
    // Namespace names are identifiers, not addresses the page loads.
    std::string stripped = html;
    for (const char* ns : {"http://www.w3.org/1999/xhtml", "http://www.w3.org/2000/svg"})
      for (std::size_t at; (at = stripped.find(ns)) != std::string::npos;) stripped.erase(at, std::string(ns).size());
    CHECK_MESSAGE(stripped.find(outside) == std::string::npos, outside);
  }
  CHECK(std::string(document.select_node("//*[local-name()='title']").node().child_value()).find("two") != std::string::npos);
}

TEST_CASE("the page carries the player's style and script files byte for byte, embedded at build time") {
  const std::string html = player_html(default_rig(), two_frames());
  const std::string style = read_text(source_dir() / "lib/src/pictures/player/player.css");
  const std::string script = read_text(source_dir() / "lib/src/pictures/player/player.js");
  REQUIRE(style.find("#face") != std::string::npos);
  REQUIRE(script.find("\"use strict\";") == 0);
  CHECK(html.find("<style>\n" + style + "</style>") != std::string::npos);
  CHECK(html.find("//<![CDATA[\n\n" + script + "\n//]]>") != std::string::npos);
}

TEST_CASE("the page carries the face, each FAP's steps and the resolved values") {
  const Face& face = default_face();
  const std::string data = embedded_data(parse_page(player_html(default_rig(), two_frames())));
  CHECK(data.find("\"fps\":30") != std::string::npos);
  CHECK(data.find(fmt::format("\"points\":[[\"2.1\",{},{}]", face.at("2.1")->x, face.at("2.1")->y)) != std::string::npos);
  // FAP 53 moves 8.3 by MW0 / 1024 per unit along +x; FAP 3 moves 2.1 by MNS0 / 1024 along -y.
  const FapuDistances units = fapu(face);
  CHECK(data.find(fmt::format("{{\"n\":53,\"name\":\"stretch_l_cornerlip_o\",\"unit\":\"MW\",\"moves\":[[{},{},0]]}}",
                              shown_index(face, "8.3"), units.mw0 / 1024)) != std::string::npos);
  CHECK(data.find(fmt::format("{{\"n\":3,\"name\":\"open_jaw\",\"unit\":\"MNS\",\"moves\":[[{},0,{}]]}}",
                              shown_index(face, "2.1"), -units.mns0 / 1024)) != std::string::npos);
  CHECK(data.find("\"frames\":2,\"chunk\":1024") != std::string::npos);
  // One chunk: columns in FAP order (3, then 53); unmasked FAP 3 holds its value.
  const auto chunks = chunks_of(parse_page(player_html(default_rig(), two_frames())));
  REQUIRE(chunks.size() == 1);
  CHECK(chunks[0].first == 0);
  CHECK(chunks[0].faps == std::vector<int>{3, 53});
  CHECK(chunks[0].numbers == std::vector<double>{0, 1});
  CHECK(chunks[0].values.at(3) == std::vector<double>{100, 100});
  CHECK(chunks[0].values.at(53) == std::vector<double>{200, -50});
  CHECK(chunks[0].range.at(53).first == -50);
  CHECK(chunks[0].range.at(53).second == 200);
  CHECK(chunks[0].kinds == std::vector<char>{'i', 'i', 'i'});
}

TEST_CASE("names cannot break out of the page") {
  FapStream stream = two_frames();
  stream.header.name = "</script><b>&\"x\"";
  const auto document = parse_page(player_html(default_rig(), stream));
  const std::string data = embedded_data(document);
  CHECK(data.find("\\u003c/script\\u003e\\u003cb\\u003e\\u0026\\\"x\\\"") != std::string::npos);
  CHECK(document.select_nodes("//*[local-name()='b']").empty());
}

TEST_CASE("the page carries the frames in chunks, each with the FAPs set so far, resolved") {
  FapStream stream = two_frames();
  for (int i = 2; i < 7; ++i) {
    FapFrame frame;
    frame.number = 1000 * i;  // numbers need not count from 0 or by 1
    if (i == 3) frame.set(5, 7);  // first set here: 0 before it, as both unmasked policies resolve it
    if (i == 4) frame.set(53, 0.25);  // a fraction: its chunk's column goes as float64s
    stream.frames.push_back(frame);
  }
  const auto chunks = chunks_of(parse_page(player_html(default_rig(), stream, in_chunks_of(3))));
  REQUIRE(chunks.size() == 3);
  CHECK(chunks[0].first == 0);
  CHECK(chunks[1].first == 3);
  CHECK(chunks[2].first == 6);
  CHECK(chunks[2].frames == 1);
  CHECK(chunks[0].faps == std::vector<int>{3, 53});
  CHECK(chunks[1].faps == std::vector<int>{3, 5, 53});
  CHECK(chunks[0].numbers == std::vector<double>{0, 1, 2000});
  CHECK(chunks[1].numbers == std::vector<double>{3000, 4000, 5000});
  CHECK(chunks[0].values.at(53) == std::vector<double>{200, -50, -50});
  CHECK(chunks[1].values.at(5) == std::vector<double>{7, 7, 7});
  CHECK(chunks[1].values.at(53) == std::vector<double>{-50, 0.25, 0.25});
  CHECK(chunks[1].kinds == std::vector<char>{'i', 'i', 'i', 'f'});
  CHECK(chunks[1].range.at(53).first == -50);
  CHECK(chunks[1].range.at(53).second == 0.25);
  CHECK(chunks[2].values.at(3) == std::vector<double>{100});

  // Read from a file in one pass, the page is the one the stream in memory gives.
  const TempDir dir;
  write_fap_file((dir / "seven.fap").string(), stream);
  FapReader reader((dir / "seven.fap").string());
  std::ostringstream page;
  write_player_page(reader, default_rig(), page, in_chunks_of(3));
  CHECK(page.str() == player_html(default_rig(), read_fap_file((dir / "seven.fap").string()), in_chunks_of(3)));
}

TEST_CASE("the page's writer holds one chunk: it writes each as it fills") {
  std::ostringstream page;
  PlayerPageWriter writer(page, default_rig(), two_frames().header, in_chunks_of(2));
  FapFrame frame;
  frame.set(3, 10);
  writer.add(frame);
  CHECK(page.str().empty());  // nothing before the first chunk is whole
  writer.add(frame);
  const std::size_t after_one = page.str().size();
  CHECK(page.str().find("class=\"fap-chunk\"") != std::string::npos);
  writer.add(frame);
  CHECK(page.str().size() == after_one);
  writer.finish();
  CHECK(writer.frames() == 3);
  CHECK(page.str().find("3 frames") != std::string::npos);
  CHECK_THROWS_AS(PlayerPageWriter(page, default_rig(), {}, in_chunks_of(0)), InvalidArgument);
}

TEST_CASE("a stream without frames has nothing to play") {
  FapStream stream;
  CHECK_THROWS_AS(player_html(default_rig(), stream), InvalidArgument);
  std::ostringstream page;
  PlayerPageWriter writer(page, default_rig(), {});
  CHECK_THROWS_AS(writer.finish(), InvalidArgument);
  CHECK(page.str().empty());
}

TEST_CASE("fapkit player writes the page") {
  TempDir dir;
  const std::string wave = (test_data() / "wave.fap").string();
  const auto result = run_fapkit({"player", wave, "-o", (dir / "wave.html").string()});
  REQUIRE(result.exit_code == 0);
  const auto document = parse_page(read_text(dir / "wave.html"));
  const std::string data = embedded_data(document);
  CHECK(data.find("\"n\":50,\"name\":\"head_roll\"") != std::string::npos);
  const FapStream stream = read_fap_file(wave);
  CHECK(data.find("\"frames\":100,") != std::string::npos);
  const auto chunks = chunks_of(document);
  REQUIRE(chunks.size() == 1);
  CHECK(chunks[0].numbers.size() == 100);
  CHECK(chunks[0].numbers[2] == 2);
  CHECK(std::string(document.select_node("//*[local-name()='h1']").node().child_value()).find("wave") != std::string::npos);
  CHECK(stream.frames.size() == 100);

  write_text(dir / "copy.fap", read_text(wave));
  // Without -o: refused (exit 2), nothing written beside the input.
  CHECK(run_fapkit({"player", (dir / "copy.fap").string()}).exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "copy.html"));
  CHECK(run_fapkit({"player", (dir / "missing.fap").string(), "-o", (dir / "missing.html").string()}).exit_code == 1);
}
