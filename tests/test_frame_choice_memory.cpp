// Choosing the apex or the plateau while reading holds a bounded window, not the stream: the
// heap in use stays the same for 20,000 and 200,000 frames. This executable replaces the
// global operator new to count the bytes in use.
#include <cstdlib>
#include <istream>
#include <new>
#include <streambuf>
#include <string>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

namespace {

std::size_t in_use = 0, peak = 0;

}  // namespace

// Each block carries its size in front, so that delete knows what it gives back.
void* operator new(std::size_t size) {
  auto* block = static_cast<std::size_t*>(std::malloc(size + sizeof(std::max_align_t)));
  if (!block) throw std::bad_alloc();
  *block = size;
  in_use += size;
  if (in_use > peak) peak = in_use;
  return reinterpret_cast<char*>(block) + sizeof(std::max_align_t);
}
void operator delete(void* memory) noexcept {
  if (!memory) return;
  auto* block = reinterpret_cast<std::size_t*>(static_cast<char*>(memory) - sizeof(std::max_align_t));
  in_use -= *block;
  std::free(block);
}
void operator delete(void* memory, std::size_t) noexcept { operator delete(memory); }

namespace {

// A FAP stream of `frames` frames made as it is read: every frame sets FAPs 3..68, with a
// slow swell of the lip corners, so that nothing of the stream exists beyond the reader's buffer.
class GeneratedStream : public std::streambuf {
 public:
  explicit GeneratedStream(long long frames) : frames_(frames) {
    line_ = "2.1 generated 25 " + std::to_string(frames) + "\n";
    setg(line_.data(), line_.data(), line_.data() + line_.size());
  }

 protected:
  int_type underflow() override {
    if (next_ >= frames_) return traits_type::eof();
    line_ = "0 0";
    for (int fap = 3; fap <= fapkit::fap_count; ++fap) line_ += " 1";
    line_ += "\n" + std::to_string(next_);
    const long long swell = (next_ * 7919) % 1000;  // pseudo-random, one largest value
    for (int fap = 3; fap <= fapkit::fap_count; ++fap) line_ += ' ' + std::to_string(fap == 59 ? swell : fap % 5);
    line_ += '\n';
    ++next_;
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 private:
  long long frames_, next_ = 0;
  std::string line_;
};

std::size_t peak_bytes_choosing(long long frames, fapkit::FrameChoice choice) {
  static const fapkit::FapToFdtConverter converter(fapkit::default_rig());
  GeneratedStream source(frames);
  std::istream in(&source);
  const std::size_t before = in_use;
  peak = in_use;
  fapkit::FapReader reader(in, "generated.fap");
  const fapkit::ChosenFrame chosen = fapkit::choose_frame(reader, converter, choice, 0);
  CHECK(chosen.stream_frames == std::size_t(frames));
  return peak - before;
}

}  // namespace

TEST_CASE("apex and plateau choice hold a bounded window, whatever the stream's length") {
  for (fapkit::FrameChoice choice : {fapkit::FrameChoice::apex, fapkit::FrameChoice::plateau}) {
    const std::size_t short_run = peak_bytes_choosing(20'000, choice);
    const std::size_t long_run = peak_bytes_choosing(200'000, choice);
    MESSAGE("peak heap in use: " << short_run << " bytes for 20,000 frames, " << long_run << " for 200,000");
    CHECK(long_run < 8u << 20);  // the plateau's window: 2 x 3001 frames
    CHECK(long_run <= short_run + (64u << 10));
  }
}
