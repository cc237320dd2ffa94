#include <fmt/format.h>
#include <pugixml.hpp>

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
  CHECK(data.find("\"numbers\":[0,1]") != std::string::npos);
  CHECK(data.find(fmt::format("\"points\":[[\"2.1\",{},{}]", face.at("2.1")->x, face.at("2.1")->y)) != std::string::npos);
  // FAP 53 moves 8.3 by MW0 / 1024 per unit along +x; FAP 3 moves 2.1 by MNS0 / 1024 along -y.
  const FapuDistances units = fapu(face);
  CHECK(data.find(fmt::format("{{\"n\":53,\"name\":\"stretch_l_cornerlip_o\",\"unit\":\"MW\",\"moves\":[[{},{},0]]}}",
                              shown_index(face, "8.3"), units.mw0 / 1024)) != std::string::npos);
  CHECK(data.find(fmt::format("{{\"n\":3,\"name\":\"open_jaw\",\"unit\":\"MNS\",\"moves\":[[{},0,{}]]}}",
                              shown_index(face, "2.1"), -units.mns0 / 1024)) != std::string::npos);
  // Columns in FAP order (3, then 53); unmasked FAP 3 holds its value.
  CHECK(data.find("\"values\":[[100,100],[200,-50]]") != std::string::npos);
}

TEST_CASE("names cannot break out of the page") {
  FapStream stream = two_frames();
  stream.header.name = "</script><b>&\"x\"";
  const auto document = parse_page(player_html(default_rig(), stream));
  const std::string data = embedded_data(document);
  CHECK(data.find("\\u003c/script\\u003e\\u003cb\\u003e\\u0026\\\"x\\\"") != std::string::npos);
  CHECK(document.select_nodes("//*[local-name()='b']").empty());
}

TEST_CASE("the track keeps a value per frame for each FAP the stream sets, resolved") {
  FapStream stream = two_frames();
  FapFrame third;
  third.number = 2;
  third.set(5, 7);  // first set here: 0 before it, as both unmasked policies resolve it
  stream.frames.push_back(third);
  PlayerTrack track(stream.header);
  for (const FapFrame& frame : stream.frames) track.add(frame);
  CHECK(track.size() == 3);
  CHECK(track.numbers() == std::vector<long long>{0, 1, 2});
  CHECK(track.values(3) == std::vector<double>{100, 100, 100});
  CHECK(track.values(53) == std::vector<double>{200, -50, -50});
  CHECK(track.values(5) == std::vector<double>{0, 0, 7});
  CHECK(track.sets(5));
  CHECK_FALSE(track.sets(4));
  CHECK(track.values(4).empty());
  // Read from a file in one pass, the page is the one the stream in memory gives.
  const TempDir dir;
  write_fap_file((dir / "three.fap").string(), stream);
  FapReader reader((dir / "three.fap").string());
  const FapStream written = read_fap_file((dir / "three.fap").string());
  CHECK(player_html(default_rig(), read_player_track(reader)) == player_html(default_rig(), written));
}

TEST_CASE("a stream without frames has nothing to play") {
  FapStream stream;
  CHECK_THROWS_AS(player_html(default_rig(), stream), InvalidArgument);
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
  CHECK(data.find(fmt::format("\"numbers\":[0,1,2,")) != std::string::npos);
  CHECK(std::string(document.select_node("//*[local-name()='h1']").node().child_value()).find("wave") != std::string::npos);
  CHECK(stream.frames.size() == 100);

  write_text(dir / "copy.fap", read_text(wave));
  // Without -o: refused (exit 2), nothing written beside the input.
  CHECK(run_fapkit({"player", (dir / "copy.fap").string()}).exit_code == 2);
  CHECK_FALSE(fs::exists(dir / "copy.html"));
  CHECK(run_fapkit({"player", (dir / "missing.fap").string(), "-o", (dir / "missing.html").string()}).exit_code == 1);
}
