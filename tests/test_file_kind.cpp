// One detector for what a file is, and the message a file of the wrong kind gets.
#include "fapkit/core/file_kind.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/model/fdt.hpp"
#include "fap_text.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("the content tells the kind, whatever the extension") {
  const std::string mask = test::mask_line({3});
  CHECK(detect_file_kind("2.1 joy 25 10\n" + mask + "\n0 10\n", "x.txt") == FileKind::fap_stream);
  CHECK(detect_file_kind("# made by hand\r\n\r\n2.0 a name with spaces 30 2\r\n", "") == FileKind::fap_stream);
  CHECK(detect_file_kind(mask + "\n0 10\n", "x") == FileKind::fap_stream);                 // headerless
  CHECK(detect_file_kind(test::mask_line({3}, 69) + "\n0 10\n", "x") == FileKind::fap_stream);  // Greta's 69
  CHECK(detect_file_kind("151\n" + mask + "\n", "x") == FileKind::fap_stream);            // SEMAINE's lone count
  CHECK(detect_file_kind("\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- <face> -->\n<fdt version=\"1\">", "a.xml") ==
        FileKind::fdt_xml);
  CHECK(detect_file_kind("<face name=\"x\">", "a.fdt") == FileKind::face_xml);
  CHECK(detect_file_kind("<?xml version=\"1.0\"?><xfdp>", "alice.fdp") == FileKind::face_xface);
  CHECK(detect_file_kind("region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\n", "t.txt") == FileKind::fdt_csv);
  CHECK(detect_file_kind("Frame, Region, a1\n", "") == FileKind::fdt_frames_csv);
  CHECK(detect_file_kind("expression: smile\n", "") == FileKind::fdt_table);
  CHECK(detect_file_kind("FP,X,Y,Z\n2.1,0,0,0\n", "face.txt") == FileKind::face_csv);
  CHECK(detect_file_kind("#START\nGROUP 2 14\n", "") == FileKind::face_greta);
}

TEST_CASE("where the content says nothing, the extension does; otherwise the kind is unknown") {
  CHECK(detect_file_kind("", "empty.fap") == FileKind::fap_stream);
  CHECK(detect_file_kind("garbage\n", "broken.fdt") == FileKind::fdt_xml);
  CHECK(detect_file_kind("1.0\n2.1 0 0 0 0.1\n", "head.fdp") == FileKind::face_visage);
  CHECK(detect_file_kind("garbage\n", "notes.txt") == FileKind::unknown);
  CHECK(detect_file_kind("<svg/>", "picture.svg") == FileKind::unknown);  // XML that is no fapkit root
  CHECK(detect_file_kind_of((test::source_dir() / "samples" / "smile.fdt").string()) == FileKind::fdt_xml);
  CHECK(detect_file_kind_of((test::test_data() / "wave.fap").string()) == FileKind::fap_stream);
  CHECK(detect_file_kind_of((test::source_dir() / "specs" / "neutral_face.xml").string()) == FileKind::face_xml);
  CHECK_THROWS_AS(detect_file_kind_of("no/such/file"), IoError);
}

TEST_CASE("every kind has a description and the commands that take it") {
  for (const FileKindInfo& info : file_kinds()) {
    CHECK_FALSE(info.description.empty());
    CHECK_FALSE(info.commands.empty());
    CHECK(&file_kind_info(info.kind) == &info);
  }
}

TEST_CASE("a file of the wrong kind is named for what it is, with the commands that take it") {
  const std::string wave = (test::test_data() / "wave.fap").string();
  const std::string smile = (test::source_dir() / "samples" / "smile.fdt").string();
  CHECK_THROWS_WITH_AS(read_fdt(wave), doctest::Contains("this is a FAP stream, not an FDT: fapkit info"), ParseError);
  CHECK_THROWS_WITH_AS(load_face(smile), doctest::Contains("this is an FDT (XML), not a face"), ParseError);

  auto shown = test::run_fapkit({"fdt", "show", wave});
  CHECK(shown.exit_code == 1);
  CHECK(shown.err.find("wave.fap: this is a FAP stream, not an FDT") != std::string::npos);
  auto animated = test::run_fapkit({"fdt2fap", smile, "--face", smile, "-o", "-"});
  CHECK(animated.exit_code == 1);
  CHECK(animated.err.find("smile.fdt: this is an FDT (XML), not a face: fapkit fdt show") != std::string::npos);
}

TEST_CASE("a FAP header cut to two numbers is a damaged stream, not an x y landmark file") {
  CHECK(detect_file_kind("2.1 25\n" + test::mask_line({3}) + "\n0 1\n", "bad.fap") == FileKind::fap_stream);
  CHECK(detect_file_kind("2.1 25\n3.5 7\n", "points.txt") == FileKind::landmarks_xy);
}
