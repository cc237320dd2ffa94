#include "fapkit/streams/fap_writer.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>
#include <bitset>
#include <vector>

#include "fapkit/core/io.hpp"
#include "fapkit/streams/stream_codes.hpp"

namespace fapkit {
namespace {

constexpr double int32_min = std::numeric_limits<std::int32_t>::min();
constexpr double int32_max = std::numeric_limits<std::int32_t>::max();

// Formats header and frames in one output dialect, warning once per code.
class FapFormatter {
 public:
  explicit FapFormatter(const WriteOptions& options) : options_(options) {}

  void header(std::string& out, const FapHeader& header, long long frames) const {
    std::string name = header.name.empty() ? "fapkit" : header.name;
    for (char& c : name)
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n') c = '_';
    out += fmt::format("2.1 {} {} {}\n", name, header.fps, frames);
  }

  // The most text one frame takes: 69 mask entries, the number, 68 values and the FAP 1 /
  // FAP 2 records, each at most a 32-bit integer and a separator.
  static constexpr std::size_t max_frame_text = 2 * 70 + 24 + (fap_count + 10) * 13;

  void frame(std::string& out, const FapFrame& frame) {
    char text[max_frame_text];
    out.append(text, this->frame(text, frame));
  }

  // Writes the frame's two lines at p (room for max_frame_text); returns their end.
  char* frame(char* p, const FapFrame& frame) {
    const bool greta = options_.dialect == FapOutputDialect::greta;
    const bool viseme_record = frame.has(1) && frame.viseme && !greta;
    const bool expression_record = frame.has(2) && frame.expression && !greta;
    if (greta && ((frame.has(1) && frame.viseme) || (frame.has(2) && frame.expression)))
      warn_once(warned_record_, StreamCode::greta_record, fmt::format("frame {}", frame.number));
    // The FAPs written: Greta's reader takes FAP 1 / FAP 2 as single values only.
    std::bitset<fap_count + 1> written = frame.mask;
    if (greta && frame.viseme) written.reset(1);
    if (greta && frame.expression) written.reset(2);

    // Masks rarely change: the last mask line is reused while the FAPs written stay the same.
    if (!have_mask_ || written != mask_) {
      mask_ = written;
      have_mask_ = true;
      char* q = mask_text_;
      const int mask_length = greta ? fap_count + 1 : fap_count;
      for (int fap = 1; fap <= mask_length; ++fap) {
        *q++ = fap <= fap_count && written.test(static_cast<std::size_t>(fap)) ? '1' : '0';
        q = separate(q, fap == mask_length);
      }
      mask_size_ = static_cast<std::size_t>(q - mask_text_);
    }
    p = static_cast<char*>(std::memcpy(p, mask_text_, mask_size_)) + mask_size_;
    int remaining = static_cast<int>(written.count());
    p = separate(integer(p, number(frame)), remaining == 0);
    for (int fap = 1; fap <= fap_count; ++fap) {
      if (!written.test(static_cast<std::size_t>(fap))) continue;
      const bool final_token = --remaining == 0;
      if (fap == 1 && viseme_record) {
        const Viseme& v = *frame.viseme;
        p = fields(p, {v.select1, v.select2, v.blend, v.def}, final_token);
      } else if (fap == 2 && expression_record) {
        const Expression& e = *frame.expression;
        p = fields(p, {e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def}, final_token);
      } else {
        p = separate(integer(p, rounded(frame.value(fap), fap, frame.number)), final_token);
      }
    }
    return p;
  }

 private:
  // The number a frame is written with: its index, unless the source's are kept.
  long long number(const FapFrame& frame) {
    const long long index = frames_++;
    if (options_.keep_frame_numbers || frame.number == index) return frame.number;
    warn_once(warned_renumbered_, StreamCode::renumbered, fmt::format("frame {} written as {}", frame.number, index));
    return index;
  }

  // Between tokens one space; the standard ends a line with LF, Greta with a space first.
  char* separate(char* p, bool end_of_line) const {
    if (!end_of_line) {
      *p++ = ' ';
      return p;
    }
    if (options_.dialect == FapOutputDialect::greta) *p++ = ' ';
    *p++ = '\n';
    return p;
  }

  char* fields(char* p, std::initializer_list<int> values, bool final_token) const {
    std::size_t i = 0;
    for (int value : values) p = separate(integer(p, value), final_token && ++i == values.size());
    return p;
  }

  // FAP values are mostly a few digits: those are written without to_chars' general loop.
  static char* integer(char* p, long long value) {
    if (value <= -10000 || value >= 10000) return std::to_chars(p, p + 24, value).ptr;
    if (value < 0) *p++ = '-', value = -value;
    const auto v = static_cast<unsigned>(value);
    if (v >= 1000) *p++ = static_cast<char>('0' + v / 1000);
    if (v >= 100) *p++ = static_cast<char>('0' + v / 100 % 10);
    if (v >= 10) *p++ = static_cast<char>('0' + v / 10 % 10);
    *p++ = static_cast<char>('0' + v % 10);
    return p;
  }

  long long rounded(double value, int fap, long long number) {
    if (!std::isfinite(value) || value < int32_min - 0.5 || value > int32_max + 0.5)
      throw InvalidArgument({}, fmt::format("frame {}: FAP {} value {} is not a 32-bit integer", number, fap, value));
    const auto whole = static_cast<long long>(value);
    if (static_cast<double>(whole) == value) return whole;  // the usual case, without nearbyint
    double nearest = std::nearbyint(value);
    if (nearest != value)
      warn_once(warned_rounding_, StreamCode::rounded,
                fmt::format("frame {}: FAP {} value {} rounded to {}", number, fap, value, nearest));
    return static_cast<long long>(nearest);
  }

  void warn_once(bool& warned, StreamCode code, const std::string& detail) {
    if (warned) return;
    warned = true;
    if (options_.warnings) options_.warnings(make_warning(code, {}, detail));
  }

  const WriteOptions& options_;
  bool warned_rounding_ = false;
  bool warned_record_ = false;
  bool warned_renumbered_ = false;
  long long frames_ = 0;
  std::bitset<fap_count + 1> mask_;
  bool have_mask_ = false;
  char mask_text_[2 * (fap_count + 1) + 1];  // the mask line of mask_
  std::size_t mask_size_ = 0;
};

}  // namespace

std::string format_fap(const FapStream& stream, const WriteOptions& options) {
  FapFormatter formatter(options);
  std::string out;
  out.reserve(64 + stream.frames.size() * 200);
  formatter.header(out, stream.header, static_cast<long long>(stream.frames.size()));
  for (const FapFrame& frame : stream.frames) formatter.frame(out, frame);
  return out;
}

void write_fap_file(const std::string& path, const FapStream& stream, const WriteOptions& options) {
  write_file_atomic(path, format_fap(stream, options));
}

struct FapWriter::Impl {
  Impl(std::string path_, FapHeader header_, WriteOptions options_)
      : path(std::move(path_)), header(std::move(header_)), options(std::move(options_)), formatter(options) {
    block.reserve(block_size + 16384);
    if (path != "-" && header.declared_frames) {
      // The header's count is usually right: the file is written in one go with it, and
      // rewritten at the end only where the count turns out different.
      direct = std::make_unique<AtomicOutput>(path);
      if (!direct->temporary_path().empty()) {
        formatter.header(block, header, *header.declared_frames);
        direct_header_size = block.size();
        return;
      }
      direct.reset();  // a device or a pipe, which cannot be rewritten
    }
    if (options.exact_frame_count && header.declared_frames) {
      // Standard output, a device or a pipe, with a count that holds: streamed, never rewritten.
      streamed = std::make_unique<AtomicOutput>(path);
      formatter.header(block, header, *header.declared_frames);
      return;
    }
    body = std::tmpfile();
    if (!body) throw IoError({path}, std::string("cannot create a temporary file: ") + std::strerror(errno));
  }
  ~Impl() {
    if (body) std::fclose(body);
  }

  void write(const FapFrame& frame) {
    formatter.frame(block, frame);
    ++frames;
    if (block.size() >= block_size) flush();
  }


  void flush() {
    if (streamed) {
      std::ostream& stream = streamed->stream();
      stream.write(block.data(), static_cast<std::streamsize>(block.size()));
      stream.flush();
    } else if (direct) {
      direct->stream().write(block.data(), static_cast<std::streamsize>(block.size()));
    } else if (std::fwrite(block.data(), 1, block.size(), body) != block.size()) {
      throw IoError({path}, std::string("cannot write the temporary file: ") + std::strerror(errno));
    }
    block.clear();
  }

  void finish() {
    flush();
    if (streamed) {
      if (frames != *header.declared_frames)
        throw IoError({path}, fmt::format("{} frame{} written under a header declaring {}", frames, frames == 1 ? "" : "s",
                                          *header.declared_frames));
      streamed->commit();
      return;
    }
    if (direct && frames == *header.declared_frames) {
      direct->commit();
      return;
    }
    AtomicOutput out(path);
    std::string head;
    formatter.header(head, header, frames);
    std::ostream& stream = out.stream();
    stream.write(head.data(), static_cast<std::streamsize>(head.size()));
    std::FILE* written = body;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> reopened(nullptr, std::fclose);
    if (direct) {  // the frames follow the first header in the file written so far
      direct->stream().flush();
      reopened.reset(std::fopen(direct->temporary_path().c_str(), "rb"));
      written = reopened.get();
    }
    if (!written || std::fflush(written) != 0 ||
        std::fseek(written, static_cast<long>(direct_header_size), SEEK_SET) != 0)
      throw IoError({path}, "cannot read back the temporary file");
    std::vector<char> copy(block_size);
    while (std::size_t got = std::fread(copy.data(), 1, copy.size(), written))
      stream.write(copy.data(), static_cast<std::streamsize>(got));
    if (std::ferror(written)) throw IoError({path}, "cannot read back the temporary file");
    out.commit();
  }

  static constexpr std::size_t block_size = 1 << 20;
  std::string path;
  FapHeader header;
  WriteOptions options;
  FapFormatter formatter;
  std::unique_ptr<AtomicOutput> direct;  // the output itself, when the header's count is known
  std::unique_ptr<AtomicOutput> streamed;  // standard output or a pipe, with an exact count
  std::size_t direct_header_size = 0;
  std::FILE* body = nullptr;  // otherwise the frames, until the count is
  std::string block;          // frames not yet written
  long long frames = 0;
  bool finished = false;
};

FapWriter::FapWriter(std::string path, FapHeader header, WriteOptions options)
    : impl_(std::make_unique<Impl>(std::move(path), std::move(header), std::move(options))) {}

FapWriter::~FapWriter() = default;

void FapWriter::write(const FapFrame& frame) {
  if (impl_->finished) throw InvalidArgument({impl_->path}, "write after finish");
  impl_->write(frame);
}

void FapWriter::finish() {
  if (impl_->finished) return;
  impl_->finish();
  impl_->finished = true;
}

long long FapWriter::frames_written() const { return impl_->frames; }

}  // namespace fapkit
