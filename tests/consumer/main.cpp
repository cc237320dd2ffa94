// Built against an installed fapkit, as a user's program would use it: tell a FAP stream by its
// content (and refuse it as an FDT), read it, pick its apex, convert that frame to an FDT on the
// built-in face, write the table and read it back.
#include <fapkit/conversion/face_rig.hpp>
#include <fapkit/conversion/fap_to_fdt.hpp>
#include <fapkit/conversion/frame_choice.hpp>
#include <fapkit/core/error.hpp>
#include <fapkit/core/file_kind.hpp>
#include <fapkit/model/fdt.hpp>
#include <fapkit/streams/fap_reader.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer IN.fap OUT.fdt\n");
    return 2;
  }
  try {
    // The file kinds each layer registers reach a program linked with the static library.
    if (fapkit::detect_file_kind_of(argv[1]).name != "fap_stream") {
      std::fprintf(stderr, "consumer: %s not recognised as a FAP stream\n", argv[1]);
      return 1;
    }
    try {
      fapkit::read_fdt(argv[1]);
      std::fprintf(stderr, "consumer: a FAP stream was read as an FDT\n");
      return 1;
    } catch (const fapkit::WrongFileKind& wrong) {
      if (wrong.kind().family != fapkit::FileFamily::stream) return 1;
    }
    fapkit::FapReader reader(argv[1]);
    const fapkit::FapToFdtConverter converter(fapkit::default_rig());
    const fapkit::ChosenFrame apex = fapkit::choose_frame(reader, converter, fapkit::FrameChoice::apex);
    fapkit::Fdt table = converter.convert(apex.frame).table;
    table.expression = "consumer";
    fapkit::write_fdt(table, argv[2]);
    const fapkit::Fdt again = fapkit::read_fdt(argv[2]);
    if (!(again == table)) return 1;
    std::printf("consumer: apex at frame %zu of %zu, region 15 a6 = %.6f\n", apex.index, apex.stream_frames,
                again.region(15).a[5]);
    return 0;
  } catch (const fapkit::Error& error) {
    std::fprintf(stderr, "consumer: %s\n", error.what());
    return 1;
  }
}
