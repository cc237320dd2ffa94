#include "fapkit/model/fdt_sequence.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <ostream>

#include "core/file_kind_registry.hpp"
#include "core/shortest_decimal.hpp"
#include "core/text_input.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"

namespace fapkit {
namespace {

// Output is gathered into blocks this large before it goes to the file.
constexpr std::size_t block_size = 1 << 20;

std::string csv_header() { return fmt::format("frame,region,{}\n", fmt::join(quadratic_parameter_names, ",")); }

// NPY 1.0 (numpy.lib.format): magic, version 1.0, a little-endian uint16 header length, then
// the header dict padded with spaces and ended by '\n' so that the data starts 64-aligned.
// The header is always 128 bytes, so the one written last (with the frame count) fits the
// room the first one took.
constexpr std::size_t npy_header_size = 128;
std::string npy_header(long long frames) {
  std::string dict = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}, {}), }}", frames,
                                 region_count, quadratic_parameter_count);
  const std::size_t prefix = 10;
  std::string header = "\x93NUMPY";
  header += '\x01';
  header += '\x00';
  const auto length = static_cast<std::uint16_t>(npy_header_size - prefix);
  header += static_cast<char>(length & 0xff);
  header += static_cast<char>(length >> 8);
  header += dict;
  header.resize(npy_header_size - 1, ' ');
  header += '\n';
  return header;
}

char* put_double_le(char* at, double value) {
  std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap64(bits);
  std::memcpy(at, &bits, 8);
  return at + 8;
}

}  // namespace

FdtSequenceFormat fdt_sequence_format_for_path(std::string_view path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".npy") return FdtSequenceFormat::npy;
  check_output_path(std::string(path), {".csv", ".npy"}, "a table per frame");
  return FdtSequenceFormat::csv;
}

FdtSequenceFormatter::FdtSequenceFormatter(FdtSequenceOptions options) : options_(options) {
  if (options_.decimals && (*options_.decimals < 0 || *options_.decimals > max_fdt_decimals))
    throw InvalidArgument({}, fmt::format("decimals must be 0..{}, not {}", max_fdt_decimals, *options_.decimals));
}

void FdtSequenceFormatter::append(std::string& out, long long frame, const Fdt& table) const {
  // A frame's bytes are made in a buffer on the stack and appended at once: an append per
  // number cost more than the copy.
  if (options_.format == FdtSequenceFormat::npy) {
    constexpr std::size_t map_bytes = quadratic_parameter_count * sizeof(double);
    char bytes[region_count * map_bytes];
    char* at = bytes;
    for (const QuadraticMap& map : table.regions)
      for (double value : map.parameters()) at = put_double_le(at, value);
    out.append(bytes, sizeof bytes);
    return;
  }
  // Room for the longest number: fixed decimals of the largest double take 326 characters
  // (the shortest form at most 24). The text goes to `out` whenever less than that is left.
  constexpr std::ptrdiff_t number_room = 400;  // a number, the row's end and the next row's start
  char text[8192];
  char* const text_end = text + sizeof text;
  char* at = text;
  char prefix[32];
  char* prefix_end = std::to_chars(prefix, prefix + sizeof prefix, frame).ptr;
  *prefix_end++ = ',';
  const std::size_t prefix_size = static_cast<std::size_t>(prefix_end - prefix);
  for (int region = 1; region <= region_count; ++region) {
    std::memcpy(at, prefix, prefix_size);
    at = std::to_chars(at + prefix_size, text_end, region).ptr;
    for (double value : table.region(region).parameters()) {
      if (text_end - at < number_room) out.append(text, at), at = text;
      *at++ = ',';
      value += 0.0;  // writes -0 as 0
      // Formatting the doubles is most of fap2fdt --all's cost.
      at = options_.decimals ? std::to_chars(at, text_end, value, std::chars_format::fixed, *options_.decimals).ptr
                             : detail::to_chars_shortest(at, text_end, value);
    }
    *at++ = '\n';
  }
  out.append(text, at);
}

struct FdtSequenceWriter::Impl {
  Impl(std::string path, FdtSequenceOptions options_) : options(options_), formatter(options_) {
    if (options.format == FdtSequenceFormat::npy && path == "-")
      throw InvalidArgument({}, "npy output needs a file, not standard output: its header, written last, holds the "
                                "frame count");
    if (path != "-" && std::filesystem::path(path).has_extension() && fdt_sequence_format_for_path(path) != options.format)
      throw InvalidArgument({path}, fmt::format("{} frames would be named {}, the other format's extension",
                                                to_string(options.format),
                                                std::filesystem::path(path).extension().string()));
    check_output_folder(path);
    out = std::make_unique<AtomicOutput>(std::move(path));
    block.reserve(block_size + 8192);
    block = options.format == FdtSequenceFormat::csv ? csv_header() : npy_header(0);
  }

  void write(long long frame, const Fdt& table) {
    formatter.append(block, frame, table);
    ++frames;
    if (block.size() >= block_size) flush();
  }

  void write_formatted(std::string_view text, long long count) {
    frames += count;
    if (block.size() + text.size() < block_size) {
      block.append(text);
      return;
    }
    flush();  // a large text goes to the file as it is, without a copy into the block
    out->stream().write(text.data(), static_cast<std::streamsize>(text.size()));
    out->release_written();
  }

  void flush() {
    out->stream().write(block.data(), static_cast<std::streamsize>(block.size()));
    block.clear();
    out->release_written();
  }

  void finish() {
    flush();
    if (options.format == FdtSequenceFormat::npy) {
      const std::string header = npy_header(frames);
      out->stream().seekp(0);
      out->stream().write(header.data(), static_cast<std::streamsize>(header.size()));
    }
    out->commit();
  }

  FdtSequenceOptions options;
  FdtSequenceFormatter formatter;
  std::unique_ptr<AtomicOutput> out;
  std::string block;
  long long frames = 0;
  bool finished = false;
};

FdtSequenceWriter::FdtSequenceWriter(std::string path, FdtSequenceOptions options)
    : impl_(std::make_unique<Impl>(std::move(path), options)) {}

FdtSequenceWriter::~FdtSequenceWriter() = default;

void FdtSequenceWriter::write(long long frame, const Fdt& table) {
  if (impl_->finished) throw InvalidArgument({}, "write after finish");
  impl_->write(frame, table);
}

void FdtSequenceWriter::write_formatted(std::string_view text, long long frames) {
  if (impl_->finished) throw InvalidArgument({}, "write after finish");
  impl_->write_formatted(text, frames);
}

const FdtSequenceFormatter& FdtSequenceWriter::formatter() const { return impl_->formatter; }

void FdtSequenceWriter::finish() {
  if (impl_->finished) return;
  impl_->finish();
  impl_->finished = true;
}

long long FdtSequenceWriter::frames_written() const { return impl_->frames; }

std::vector<FdtSequenceFrame> parse_fdt_sequence_csv(std::string_view text, const std::string& file) {
  using detail::TextLine;
  const std::vector<TextLine> lines = detail::split_lines(text);
  const std::string header = csv_header().substr(0, csv_header().size() - 1);
  if (lines.empty() || lines.front().text != header)
    throw ParseError({file, 1, 1}, fmt::format("expected the header \"{}\"", header));
  std::vector<FdtSequenceFrame> frames;
  int expected_region = 1;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    if (detail::trim(line.text).empty()) continue;
    const std::vector<detail::Token> fields = detail::split_fields(line.text);
    if (fields.size() != 2 + quadratic_parameter_count)
      throw ParseError({file, line.number}, fmt::format("the row has {} fields, expected {} (frame, region, a1..b6)",
                                                        fields.size(), 2 + quadratic_parameter_count));
    const std::optional<long long> frame_number = detail::parse_long(fields[0].text);
    if (!frame_number)
      throw ParseError({file, line.number, fields[0].column}, fmt::format("frame \"{}\" is not a whole number", fields[0].text));
    const long long frame = *frame_number;
    const auto region = detail::parse_int(fields[1].text);
    if (!region || *region != expected_region)
      throw ParseError({file, line.number, fields[1].column},
                       fmt::format("region \"{}\": expected {} (16 rows per frame, regions 1..16 in order)",
                                   fields[1].text, expected_region));
    if (expected_region == 1) {
      frames.push_back({frame, {}});
    } else if (frames.back().frame != frame) {
      throw ParseError({file, line.number, fields[0].column},
                       fmt::format("frame {} inside the rows of frame {}", frame, frames.back().frame));
    }
    std::array<double, quadratic_parameter_count> parameters{};
    for (int j = 0; j < quadratic_parameter_count; ++j) {
      const detail::Token& field = fields[static_cast<std::size_t>(2 + j)];
      const auto value = detail::parse_double(field.text);
      if (!value)
        throw ParseError({file, line.number, field.column},
                         fmt::format("{}: \"{}\" is not a number", quadratic_parameter_names[static_cast<std::size_t>(j)],
                                     field.text));
      parameters[static_cast<std::size_t>(j)] = *value;
    }
    frames.back().table.region(*region) = QuadraticMap::from_parameters(parameters);
    expected_region = expected_region == region_count ? 1 : expected_region + 1;
  }
  if (expected_region != 1)
    throw ParseError({file, lines.back().number + 1, 1},
                     fmt::format("the rows of frame {} end at region {}: expected 16", frames.back().frame,
                                 expected_region - 1));
  return frames;
}

std::vector<FdtSequenceFrame> read_fdt_sequence_csv(const std::string& path) {
  return parse_fdt_sequence_csv(read_file(path), path);
}

namespace {
constexpr std::string_view frames_extensions[] = {".csv"};
constexpr FileKind fdt_frames_kind{"fdt_frames_csv", FileFamily::fdt_frames, int(FdtSequenceFormat::csv),
                                   "a per-frame FDT CSV", frames_extensions};
}  // namespace

namespace detail {

extern "C" void fapkit_register_fdt_sequence_file_kinds(FileKindRegistry& registry) {
  registry.add(fdt_frames_kind, [](const FileHead& head) { return first_line_starts_with(head, {"frame,region,"}); });
}

}  // namespace detail

}  // namespace fapkit
