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

  void frame(std::string& out, const FapFrame& frame) {
    const bool greta = options_.dialect == FapOutputDialect::greta;
    const bool viseme_record = frame.has(1) && frame.viseme && !greta;
    const bool expression_record = frame.has(2) && frame.expression && !greta;
    if (greta && ((frame.has(1) && frame.viseme) || (frame.has(2) && frame.expression)))
      warn_once(warned_record_, StreamCode::greta_record, fmt::format("frame {}", frame.number));
    auto written = [&](int fap) {
      if (!frame.has(fap)) return false;
      if (greta && fap == 1) return !frame.viseme;
      if (greta && fap == 2) return !frame.expression;
      return true;
    };

    const int mask_length = greta ? fap_count + 1 : fap_count;
    for (int fap = 1; fap <= mask_length; ++fap) {
      out += fap <= fap_count && written(fap) ? '1' : '0';
      separate(out, fap == mask_length);
    }
    int remaining = 0;
    for (int fap = 1; fap <= fap_count; ++fap) remaining += written(fap);
    integer(out, number(frame));
    separate(out, remaining == 0);
    for (int fap = 1; fap <= fap_count; ++fap) {
      if (!written(fap)) continue;
      const bool final_token = --remaining == 0;
      if (fap == 1 && viseme_record) {
        const Viseme& v = *frame.viseme;
        fields(out, {v.select1, v.select2, v.blend, v.def}, final_token);
      } else if (fap == 2 && expression_record) {
        const Expression& e = *frame.expression;
        fields(out, {e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def}, final_token);
      } else {
        integer(out, rounded(frame.value(fap), fap, frame.number));
        separate(out, final_token);
      }
    }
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
  void separate(std::string& out, bool end_of_line) const {
    if (end_of_line) {
      if (options_.dialect == FapOutputDialect::greta) out += ' ';
      out += '\n';
    } else {
      out += ' ';
    }
  }

  void fields(std::string& out, std::initializer_list<int> values, bool final_token) const {
    std::size_t i = 0;
    for (int value : values) {
      integer(out, value);
      separate(out, final_token && ++i == values.size());
    }
  }

  static void integer(std::string& out, long long value) {
    char digits[24];
    auto [end, error] = std::to_chars(digits, digits + sizeof digits, value);
    out.append(digits, end);
  }

  long long rounded(double value, int fap, long long number) {
    if (!std::isfinite(value) || value < int32_min - 0.5 || value > int32_max + 0.5)
      throw InvalidArgument({}, fmt::format("frame {}: FAP {} value {} is not a 32-bit integer", number, fap, value));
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
};

}  // namespace

namespace {
struct NamedDialect {
  FapOutputDialect dialect;
  const char* name;
};
constexpr NamedDialect output_dialects[] = {{FapOutputDialect::mpeg4, "mpeg4"}, {FapOutputDialect::greta, "greta"}};
}  // namespace

std::vector<std::string> output_dialect_names() {
  std::vector<std::string> names;
  for (const NamedDialect& d : output_dialects) names.emplace_back(d.name);
  return names;
}

FapOutputDialect parse_output_dialect(const std::string& name) {
  for (const NamedDialect& d : output_dialects)
    if (name == d.name) return d.dialect;
  throw InvalidArgument({}, fmt::format("unknown dialect '{}': expected {}", name, fmt::join(output_dialect_names(), " or ")));
}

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
    body = std::tmpfile();
    if (!body) throw IoError({path}, std::string("cannot create a temporary file: ") + std::strerror(errno));
  }
  ~Impl() {
    if (body) std::fclose(body);
  }

  void write(const FapFrame& frame) {
    line.clear();
    formatter.frame(line, frame);
    if (std::fwrite(line.data(), 1, line.size(), body) != line.size())
      throw IoError({path}, std::string("cannot write the temporary file: ") + std::strerror(errno));
    ++frames;
  }

  void finish() {
    AtomicOutput out(path);
    std::string head;
    formatter.header(head, header, frames);
    std::ostream& stream = out.stream();
    stream.write(head.data(), static_cast<std::streamsize>(head.size()));
    if (std::fflush(body) != 0 || std::fseek(body, 0, SEEK_SET) != 0)
      throw IoError({path}, "cannot read back the temporary file");
    std::vector<char> block(1 << 20);
    while (std::size_t got = std::fread(block.data(), 1, block.size(), body))
      stream.write(block.data(), static_cast<std::streamsize>(got));
    if (std::ferror(body)) throw IoError({path}, "cannot read back the temporary file");
    out.commit();
  }

  std::string path;
  FapHeader header;
  WriteOptions options;
  FapFormatter formatter;
  std::FILE* body = nullptr;
  std::string line;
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
