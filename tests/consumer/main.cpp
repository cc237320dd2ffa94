// Built against an installed fapkit, as a user's program would use it: read a FAP stream, pick
// its apex, convert that frame to an FDT on the built-in face, write the table and read it back.
#include <fapkit/conversion/face_rig.hpp>
#include <fapkit/conversion/fap_to_fdt.hpp>
#include <fapkit/conversion/frame_choice.hpp>
#include <fapkit/core/error.hpp>
#include <fapkit/model/fdt.hpp>
#include <fapkit/streams/fap_reader.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer IN.fap OUT.fdt\n");
    return 2;
  }
  try {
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
