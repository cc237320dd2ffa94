// One detector for what a file is, and the message a file of the wrong kind gets.
#include <set>

#include "fapkit/core/file_kind.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/model/fdt.hpp"
#include "fap_text.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("the content tells the kind, whatever the extension") {
  const std::string mask = test::mask_line({3});
  CHECK(detect_file_kind("2.1 joy 25 10\n" + mask + "\n0 10\n", "x.txt").name == "fap_stream");
  CHECK(detect_file_kind("# made by hand\r\n\r\n2.0 a name with spaces 30 2\r\n", "").name == "fap_stream");
  CHECK(detect_file_kind(mask + "\n0 10\n", "x").name == "fap_stream");                 // headerless
  CHECK(detect_file_kind(test::mask_line({3}, 69) + "\n0 10\n", "x").name == "fap_stream");  // Greta's 69
  CHECK(detect_file_kind("151\n" + mask + "\n", "x").name == "fap_stream");            // SEMAINE's lone count
  CHECK(detect_file_kind("\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- <face> -->\n<fdt version=\"1\">", "a.xml").name == "fdt_xml");
  CHECK(detect_file_kind("<face name=\"x\">", "a.fdt").name == "face_xml");
  CHECK(detect_file_kind("<?xml version=\"1.0\"?><xfdp>", "alice.fdp").name == "face_xface");
  CHECK(detect_file_kind("region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n", "t.txt").name == "fdt_csv");
  CHECK(detect_file_kind("Frame, Region, a1\n", "").name == "fdt_frames_csv");
  CHECK(detect_file_kind("expression: smile\n", "").name == "fdt_table");
  CHECK(detect_file_kind("FP,X,Y,Z\n2.1,0,0,0\n", "face.txt").name == "face_csv");
  CHECK(detect_file_kind("#START\nGROUP 2 14\n", "").name == "face_greta");
}

TEST_CASE("where the content says nothing, the extension does, otherwise the kind is unknown") {
  CHECK(detect_file_kind("", "empty.fap").name == "fap_stream");
  CHECK(detect_file_kind("garbage\n", "broken.fdt").name == "fdt_xml");
  CHECK(detect_file_kind("1.0\n2.1 0 0 0 0.1\n", "head.fdp").name == "face_visage");
  CHECK(detect_file_kind("garbage\n", "notes.txt").name == "unknown");
  CHECK(detect_file_kind("<svg/>", "picture.svg").name == "unknown");  // XML that is no fapkit root
  CHECK(detect_file_kind_of((test::source_dir() / "samples" / "smile.fdt").string()).name == "fdt_xml");
  CHECK(detect_file_kind_of((test::test_data() / "wave.fap").string()).name == "fap_stream");
  CHECK(detect_file_kind_of((test::source_dir() / "specs" / "neutral_face.xml").string()).name == "face_xml");
  CHECK_THROWS_AS(detect_file_kind_of("no/such/file"), IoError);
}

TEST_CASE("every layer registers its kinds once: named, described, with its extensions") {
  const std::vector<const FileKind*> kinds = file_kinds();
  std::set<std::string_view> names;
  for (const FileKind* kind : kinds) {
    CAPTURE(kind->name);
    CHECK(names.insert(kind->name).second);
    CHECK_FALSE(kind->description.empty());
    CHECK(kind->family != FileFamily::none);
    CHECK(&file_kind_named(kind->name) == kind);
    for (std::string_view extension : kind->extensions) {
      CHECK(extension.starts_with('.'));
      CHECK(file_kind_for_extension(std::string("x") + std::string(extension), kind->family)->family == kind->family);
    }
  }
  // The layers that read files (animation scripts too) and the two that read pictures and videos: all registered,
  // in a static library too (an explicit registration call, not static initialisers).
  for (const char* name : {"fap_stream", "fdt_xml", "fdt_csv", "fdt_table", "fdt_frames_csv", "face_xml", "face_csv",
                           "face_greta", "face_visage", "face_xface", "landmarks_pts", "landmarks_xy",
                           "landmarks_sequence", "landmarks_openface", "landmarks_mediapipe_text",
                           "landmarks_mediapipe_json", "animation_script", "image", "video"})
    CHECK_MESSAGE(file_kind_named(name).name == name, name);
  CHECK(kinds.size() == 19);
  CHECK(&file_kind_named("spreadsheet") == &unknown_file_kind());
}

TEST_CASE("an extension several kinds claim decides nothing, a family picks its own format by it") {
  CHECK(detect_file_kind("garbage\n", "notes.csv").name == "unknown");  // FDT, face, landmark CSVs
  CHECK(detect_file_kind("garbage\n", "notes.xml").name == "unknown");  // FDT and face XML
  CHECK(detect_file_kind("garbage\n", "PHOTO.JPG").name == "image");
  CHECK(file_kind_for_extension("t.xml", FileFamily::fdt)->name == "fdt_xml");
  CHECK(file_kind_for_extension("t.xml", FileFamily::face)->name == "face_xml");
  CHECK(file_kind_for_extension("t.txt", FileFamily::fdt)->name == "fdt_table");
  CHECK(file_kind_for_extension("t.json", FileFamily::fdt) == nullptr);
  CHECK(fdt_format_for_path("T.CSV") == FdtFormat::csv);
}

TEST_CASE("a file of the wrong kind is named for what it is, the command adds what takes it") {
  const std::string wave = (test::test_data() / "wave.fap").string();
  const std::string smile = (test::source_dir() / "samples" / "smile.fdt").string();
  // The library's message is the same for every caller (Python shows it as it is): no command names.
  try {
    read_fdt(wave);
    FAIL("no WrongFileKind");
  } catch (const WrongFileKind& error) {
    CHECK(error.message() == "this is a FAP stream, not an FDT");
    CHECK(error.kind().name == "fap_stream");
    CHECK(error.wanted() == FileFamily::fdt);
  }
  CHECK_THROWS_WITH_AS(load_face(smile), doctest::Contains("this is an FDT (XML), not a face"), ParseError);

  auto shown = test::run_fapkit({"fdt", "show", wave});
  CHECK(shown.exit_code == 1);
  CHECK(shown.err.find("wave.fap: this is a FAP stream, not an FDT; it is read by fapkit info, validate") != std::string::npos);
  auto animated = test::run_fapkit({"fdt2fap", smile, "--face", smile, "-o", "-"});
  CHECK(animated.exit_code == 1);
  CHECK(animated.err.find("smile.fdt: this is an FDT (XML), not a face; it is read by fapkit fdt show") != std::string::npos);
  // In a batch too: each failing file gets the same advice.
  auto info = test::run_fapkit({"info", smile});
  CHECK(info.exit_code == 1);
  CHECK(info.err.find("this is an FDT (XML), not a FAP stream; it is read by fapkit fdt show") != std::string::npos);
}
