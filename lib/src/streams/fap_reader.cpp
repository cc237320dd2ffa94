#include "fapkit/streams/fap_reader.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <bitset>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <istream>
#include <limits>
#include <string_view>
#include <vector>

#include "core/file_kind_registry.hpp"
#include "core/line_source.hpp"
#include "core/text_input.hpp"
#include "fapkit/core/batch.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/streams/stream_codes.hpp"
#include "streams/frame_checks.hpp"

namespace fapkit {
namespace {

constexpr int greta_mask_length = fap_count + 1;
constexpr long long int32_min = std::numeric_limits<std::int32_t>::min();
constexpr long long int32_max = std::numeric_limits<std::int32_t>::max();
// The most tokens a data line can hold: frame number, 69 slots, FAP 1 and 2 records.
constexpr std::size_t max_data_tokens = 1 + greta_mask_length + 3 + 5;

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

using detail::shown;

class Tokens {
 public:
  explicit Tokens(std::string_view line) : begin_(line.data()), p_(line.data()), end_(line.data() + line.size()) {}
  bool next(std::string_view& token) {
    while (p_ != end_ && is_blank(*p_)) ++p_;
    if (p_ == end_) return false;
    const char* start = p_;
    while (p_ != end_ && !is_blank(*p_)) ++p_;
    token = {start, static_cast<std::size_t>(p_ - start)};
    return true;
  }
  int column(std::string_view token) const { return static_cast<int>(token.data() - begin_) + 1; }
  int end_column() const { return static_cast<int>(end_ - begin_) + 1; }

 private:
  const char* begin_;
  const char* p_;
  const char* end_;
};

using detail::LineSource;

// A file the reader opened itself (or standard input, which it leaves open).
class InputFile {
 public:
  explicit InputFile(const std::string& path) : path_(path) {
    if (path == "-") return;
    std::error_code code;
    if (std::filesystem::is_directory(path, code)) throw IoError({path}, "is a folder, not a file");
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw IoError({path}, std::string("cannot open: ") + std::strerror(errno));
    ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
  }
  ~InputFile() {
    if (fd_ > 0) ::close(fd_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  LineSource::Read reader() const {
    return [fd = fd_, &path = path_](char* into, std::size_t most) -> std::size_t {
      for (;;) {
        ssize_t got = ::read(fd, into, most);
        if (got >= 0) return static_cast<std::size_t>(got);
        if (errno != EINTR) throw IoError({path}, "read failed");
      }
    };
  }

 private:
  const std::string& path_;
  int fd_ = 0;  // 0: standard input
};

bool is_mask_token(std::string_view token) { return token.size() == 1 && (token[0] == '0' || token[0] == '1'); }

}  // namespace

struct FapReader::Impl {
  Impl(std::istream& in, std::string name_, ReadOptions options_)
      : name(std::move(name_)), source(in, name, max_fap_line_length), options(std::move(options_)),
        resolver(options.unmasked.value_or(default_unmasked_policy)) {}
  Impl(const std::string& path, ReadOptions options_)
      : name(path), file(std::make_unique<InputFile>(name)), source(file->reader(), max_fap_line_length),
        options(std::move(options_)),
        resolver(options.unmasked.value_or(default_unmasked_policy)) {}
  Impl(std::string_view text, std::string name_, ReadOptions options_)
      : name(std::move(name_)), source(text, max_fap_line_length), options(std::move(options_)),
        resolver(options.unmasked.value_or(default_unmasked_policy)) {}

  std::string name;
  std::unique_ptr<InputFile> file;  // when the reader opened the input itself
  LineSource source;
  ReadOptions options;
  UnmaskedResolver resolver;
  FapHeader header;
  FapDialect dialect;
  std::bitset<stream_code_count> warned;

  int line_number = 0;
  std::string_view line;
  int header_line = 0, header_count_column = 0;

  // The mask of the frame being read.
  std::bitset<greta_mask_length + 1> mask;
  int mask_set = 0;
  int mask_line = 0;
  std::string mask_text;  // the line it was read from
  std::array<std::uint8_t, fap_count> masked{};  // the low-level FAPs it sets, in order
  int masked_faps = 0;
  std::bitset<fap_count + 1> frame_mask;  // as a frame holds it (no 69th slot)
  bool mask_pending = false;  // read while looking for the header
  std::bitset<fap_count + 1> previous_mask;

  long long frames = 0;
  std::optional<long long> previous_number;
  bool steps_are_milliseconds = true;
  int data_line = 0;
  bool finished = false;

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw ParseError({name, line_number, column}, message);
  }

  // Sets the code's dialect flag and warns, once per code and stream.
  void warn(StreamCode code, int line, int column, std::string_view detail = {}) {
    const StreamCodeInfo& info = code_info(code);
    if (info.flag) dialect.*info.flag = true;
    auto index = static_cast<std::size_t>(code);
    if (warned.test(index)) return;
    warned.set(index);
    if (options.warnings) options.warnings(make_warning(code, {name, line, column}, detail));
  }
  void warn_here(StreamCode code, int column, std::string_view detail = {}) { warn(code, line_number, column, detail); }

  // The next line that is neither blank nor a comment; false at the end of the input.
  bool next_line() {
    for (;;) {
      bool newline = false;
      LineSource::Status status = source.next(line, newline);
      if (status == LineSource::Status::end) return false;
      ++line_number;
      if (status == LineSource::Status::too_long)
        fail(static_cast<int>(max_fap_line_length) + 1,
             fmt::format("line longer than {} bytes: expected a header, mask or data line", max_fap_line_length));
      note_line_ending(newline);
      std::size_t first = 0;
      while (first < line.size() && is_blank(line[first])) ++first;
      if (first == line.size()) {
        warn_here(StreamCode::blank_line, 0);
        continue;
      }
      if (line[first] == '#') {
        warn_here(StreamCode::comment, static_cast<int>(first) + 1);
        continue;
      }
      if (is_blank(line.back())) {
        warn_here(StreamCode::trailing_space, static_cast<int>(line.size()));
      }
      return true;
    }
  }

  // TABs are looked for where a line is tokenised the general way: the fast paths take only
  // lines without them, and a cached mask line has the text of one that was looked at.
  void note_tabs() {
    if (std::memchr(line.data(), '\t', line.size())) warn_here(StreamCode::tab, static_cast<int>(line.find('\t')) + 1);
  }

  void note_line_ending(bool newline) {
    if (!line.empty() && line.back() == '\r') {
      line.remove_suffix(1);
      warn_here(StreamCode::crlf, static_cast<int>(line.size()) + 1);
    } else if (newline) {
      dialect.lf = true;
    }
    if (!newline) {
      warn_here(StreamCode::no_final_newline, static_cast<int>(line.size()) + 1);
    }
  }

  // The first line that counts: a header, a lone integer (SEMAINE) or already a mask.
  void read_start() {
    if (!next_line())
      throw ParseError({name, line_number + 1, 1},
                       "empty file: expected a header `version name fps nframes` or a mask line");
    note_tabs();
    Tokens tokens(line);
    std::vector<std::string_view> words;
    std::string_view token;
    bool all_mask_tokens = true;
    while (tokens.next(token)) {
      words.push_back(token);
      all_mask_tokens = all_mask_tokens && is_mask_token(token);
      if (words.size() > greta_mask_length + 1) break;
    }
    if (const auto lone = words.size() == 1 ? detail::parse_long(words[0]) : std::nullopt) {
      warn_here(StreamCode::lone_integer, 1, std::to_string(*lone));
      return;
    }
    if (all_mask_tokens && words.size() > 1) {
      warn_here(StreamCode::no_header, 1);
      parse_mask();
      mask_pending = true;
      return;
    }
    parse_header(tokens, words);
  }

  // A file of another kind (an FDT, a face, landmarks) is named for what it is, with the commands
  // that take it, rather than failing as a stream. Only files are asked: standard input and
  // text in memory have no second reading.
  void refuse_other_kind() const {
    std::error_code failed;
    if (name != "-" && std::filesystem::is_regular_file(name, failed))
      require_family(detect_file_kind_of(name), FileFamily::stream, name);
  }

  void parse_header(Tokens& tokens, std::vector<std::string_view>& words) {
    std::string_view token;
    while (tokens.next(token)) words.push_back(token);
    auto version_ok = [](std::string_view v) { return v == "2.0" || v == "2.1"; };
    if (!detail::parse_double(words[0]) || words.size() < 3) {
      refuse_other_kind();
      fail(1, fmt::format("expected a header `version name fps nframes` or a mask line of 68 0/1 entries, found {}",
                          shown(line.substr(0, 40))));
    }
    if (!version_ok(words[0])) {
      refuse_other_kind();  // an animation script's first line, "0.0 joy intensity 0.9", starts as a header
      fail(1, fmt::format("unsupported version {}: FAP files are 2.0 or 2.1 (3.x are BAP files)", shown(words[0])));
    }
    header.present = true;
    header.version = std::string(words[0]);
    header_line = line_number;
    if (header.version == "2.0") {
      warn_here(StreamCode::version_2_0, 1);
    }

    std::string_view fps_token = words[words.size() - 2];
    std::string_view count_token = words.back();
    const std::optional<double> fps = detail::parse_double(fps_token);
    if (!fps)
      fail(tokens.column(fps_token), fmt::format("expected the frame rate (a number), found {}", shown(fps_token)));
    if (*fps <= 0)
      fail(tokens.column(fps_token), fmt::format("frame rate must be positive, found {}", shown(fps_token)));
    const std::optional<long long> count = detail::parse_long(count_token);
    if (!count || *count < 0)
      fail(tokens.column(count_token),
           fmt::format("expected the frame count (an integer 0 or more), found {}", shown(count_token)));
    header.fps = *fps;
    header.declared_frames = *count;
    header_count_column = tokens.column(count_token);

    const char* name_begin = words[0].data() + words[0].size();
    std::string_view name_text(name_begin, static_cast<std::size_t>(fps_token.data() - name_begin));
    while (!name_text.empty() && is_blank(name_text.front())) name_text.remove_prefix(1);
    while (!name_text.empty() && is_blank(name_text.back())) name_text.remove_suffix(1);
    header.name = std::string(name_text);
    if (name_text.empty()) {
      warn_here(StreamCode::no_name, 1);
    } else if (words.size() > 4) {
      warn_here(StreamCode::name_spaces, tokens.column(words[1]), shown(name_text));
    }
  }

  void parse_mask() {
    mask_line = line_number;
    // Masks rarely change: a line with the text of the last mask line is that mask.
    if (line == mask_text) return;
    note_tabs();
    mask.reset();
    mask_set = 0;
    Tokens tokens(line);
    std::string_view token;
    int entries = 0;
    while (tokens.next(token)) {
      ++entries;
      if (!is_mask_token(token))
        fail(tokens.column(token),
             fmt::format("expected a mask line (68 entries of 0 or 1), found {} (mask and data lines alternate: "
                         "is a line missing?)",
                         shown(token)));
      if (entries > greta_mask_length)
        fail(tokens.column(token), fmt::format("mask line has more than {} entries: expected 68 (or 69)", greta_mask_length));
      if (token[0] == '1') {
        mask.set(static_cast<std::size_t>(entries));
        ++mask_set;
      }
    }
    if (entries < fap_count)
      fail(tokens.end_column(), fmt::format("mask line has {} entries, expected 68 (one 0/1 per FAP)", entries));
    if (entries == fap_count) {
      dialect.mask68 = true;
    } else {
      warn_here(StreamCode::mask69, tokens.end_column());
      if (mask.test(greta_mask_length)) {
        warn_here(StreamCode::mask69_set, 0);
      }
    }
    masked_faps = 0;
    for (int fap = 3; fap <= fap_count; ++fap)
      if (mask.test(static_cast<std::size_t>(fap))) masked[masked_faps++] = static_cast<std::uint8_t>(fap);
    frame_mask.reset();
    for (int fap = 1; fap <= fap_count; ++fap) frame_mask[static_cast<std::size_t>(fap)] = mask.test(static_cast<std::size_t>(fap));
    mask_text.assign(line);
  }

  // The common data line, read without tokenising it first: FAP 1 and 2 unmasked, the frame
  // number and every value plain integers, single spaces or runs of them between. false
  // for anything else, which the general path then reads (and reports, when it is wrong).
  bool parse_plain_data(FapFrame& frame) const {
    const char* p = line.data();
    const char* const end = p + line.size();
    long long number = 0;
    if (!detail::scan_long(p, end, number, false)) return false;
    frame.values.fill(0);
    // The 69th slot's value, when set, is read and dropped.
    const int values = masked_faps + (mask.test(greta_mask_length) ? 1 : 0);
    for (int i = 0; i < values; ++i) {
      if (p == end || *p != ' ') return false;
      do ++p;
      while (p != end && *p == ' ');
      long long value = 0;
      if (!detail::scan_long(p, end, value, true) || value < int32_min || value > int32_max) return false;
      if (i < masked_faps) frame.values[masked[static_cast<std::size_t>(i)]] = static_cast<double>(value);
    }
    while (p != end && *p == ' ') ++p;
    if (p != end) return false;
    frame.number = number;
    frame.mask = frame_mask;
    frame.viseme.reset();
    frame.expression.reset();
    return true;
  }

  double value_at(std::string_view token, const Tokens& tokens) {
    if (const std::optional<long long> integer = detail::parse_long(token)) {
      if (*integer < int32_min || *integer > int32_max) out_of_range(token, tokens);
      return static_cast<double>(*integer);
    }
    const std::optional<double> value = detail::parse_double(token);
    if (!value) fail(tokens.column(token), fmt::format("expected a number, found {}", shown(token)));
    if (!(*value >= int32_min && *value <= int32_max)) out_of_range(token, tokens);
    warn_here(StreamCode::decimal, tokens.column(token), shown(token));
    return *value;
  }

  [[noreturn]] void out_of_range(std::string_view token, const Tokens& tokens) const {
    fail(tokens.column(token), fmt::format("value {} does not fit a 32-bit integer", shown(token)));
  }

  int field_at(std::string_view token, const Tokens& tokens, const char* what) {
    const std::optional<long long> integer = detail::parse_long(token);
    if (!integer) fail(tokens.column(token), fmt::format("expected an integer {} field, found {}", what, shown(token)));
    if (*integer < int32_min || *integer > int32_max) out_of_range(token, tokens);
    return static_cast<int>(*integer);
  }

  void parse_data(FapFrame& frame) {
    if (!mask.test(1) && !mask.test(2) && parse_plain_data(frame)) return;
    note_tabs();
    Tokens tokens(line);
    std::array<std::string_view, max_data_tokens> words;
    std::size_t count = 0;
    std::string_view token;
    while (tokens.next(token)) {
      if (count == words.size()) {
        count = max_data_tokens + 1;
        break;
      }
      words[count++] = token;
    }
    const bool fap1 = mask.test(1), fap2 = mask.test(2);
    const long long values = static_cast<long long>(count) - 1;
    const long long extra = values - mask_set;
    bool viseme_record = false, expression_record = false;
    if (extra == 3 && fap1) viseme_record = true;
    else if (extra == 5 && fap2) expression_record = true;
    else if (extra == 8 && fap1 && fap2) viseme_record = expression_record = true;
    else if (extra != 0) data_count_error(values, tokens, words, count);

    const std::optional<long long> number = detail::parse_long(words[0]);
    if (!number)
      fail(tokens.column(words[0]), fmt::format("expected the frame number (an integer), found {}", shown(words[0])));
    if (*number < 0) fail(tokens.column(words[0]), fmt::format("frame number {} is negative", *number));

    frame.number = *number;
    frame.mask.reset();
    frame.values.fill(0);
    frame.viseme.reset();
    frame.expression.reset();
    std::size_t at = 1;
    for (int fap = 1; fap <= greta_mask_length; ++fap) {
      if (!mask.test(static_cast<std::size_t>(fap))) continue;
      if (fap == 1 && viseme_record) {
        Viseme v;
        v.select1 = field_at(words[at], tokens, "viseme_select1");
        v.select2 = field_at(words[at + 1], tokens, "viseme_select2");
        v.blend = field_at(words[at + 2], tokens, "viseme_blend");
        v.def = field_at(words[at + 3], tokens, "viseme_def");
        frame.mask.set(1);
        frame.viseme = v;
        at += 4;
        continue;
      }
      if (fap == 2 && expression_record) {
        Expression e;
        e.select1 = field_at(words[at], tokens, "expression_select1");
        e.intensity1 = field_at(words[at + 1], tokens, "expression_intensity1");
        e.select2 = field_at(words[at + 2], tokens, "expression_select2");
        e.intensity2 = field_at(words[at + 3], tokens, "expression_intensity2");
        e.init_face = field_at(words[at + 4], tokens, "init_face");
        e.def = field_at(words[at + 5], tokens, "expression_def");
        frame.mask.set(2);
        frame.expression = e;
        at += 6;
        continue;
      }
      double value = value_at(words[at++], tokens);
      if (fap <= fap_count) frame.set(fap, value);
    }
    if (fap1 && !viseme_record) {
      warn_here(StreamCode::viseme_single, 0);
    }
    if (fap2 && !expression_record) {
      warn_here(StreamCode::expression_single, 0);
    }
    dialect.viseme_records = dialect.viseme_records || viseme_record;
    dialect.expression_records = dialect.expression_records || expression_record;
  }

  [[noreturn]] void data_count_error(long long values, const Tokens& tokens,
                                     const std::array<std::string_view, max_data_tokens>& words,
                                     std::size_t count) const {
    std::string forms;
    if (mask.test(1)) forms += fmt::format(", or {} with FAP 1 as a 4-field viseme", mask_set + 3);
    if (mask.test(2)) forms += fmt::format(", or {} with FAP 2 as a 6-field expression", mask_set + 5);
    if (mask.test(1) && mask.test(2)) forms += fmt::format(", or {} with both records", mask_set + 8);
    bool looks_like_mask = count >= fap_count && count <= greta_mask_length &&
                           std::all_of(words.begin(), words.begin() + static_cast<long>(count), is_mask_token);
    std::string hint = looks_like_mask ? " (this looks like a mask line: is a data line missing?)" : "";
    std::string what = fmt::format("{} values for the {} FAPs masked at line {}: expected {}{}", values < 0 ? 0 : values,
                                   mask_set, mask_line, mask_set, forms);
    if (count > max_data_tokens) fail(tokens.column(words.back()), "data line has too many values: " + what + hint);
    if (values < mask_set) fail(tokens.end_column(), "data line ends early: " + what + hint);
    fail(tokens.column(words[static_cast<std::size_t>(mask_set) + 1]), "data line has too many values: " + what + hint);
  }

  bool next(FapFrame& frame) {
    if (finished) return false;
    if (mask_pending) {
      mask_pending = false;
    } else {
      if (!next_line()) return finish();
      parse_mask();
    }
    if (!next_line())
      throw ParseError({name, line_number + 1, 1},
                       fmt::format("file ends after the mask line at line {}: expected its data line", mask_line));
    parse_data(frame);
    data_line = line_number;
    if (options.check_content) {
      detail::check_errors(frame, previous_number, [&](StreamCode code, int, auto&& detail) {
        throw StreamError(code, {name, data_line, 0}, detail());
      });
    }
    note_frame(frame);
    if (options.unmasked) resolver.resolve(frame);
    return true;
  }

  void note_frame(const FapFrame& frame) {
    if (frames == 0) {
      dialect.first_frame = frame.number;
    } else {
      if (frame.mask != previous_mask) dialect.mask_changes = true;
      if (steps_are_milliseconds && frame.number - *previous_number != millisecond_step())
        steps_are_milliseconds = false;
    }
    if (frame.mask.none()) dialect.empty_frames = true;
    previous_mask = frame.mask;
    previous_number = frame.number;
    ++frames;
  }

  long long millisecond_step() const { return std::llround(1000.0 / header.fps); }

  bool finish() {
    finished = true;
    if (!header.present && frames == 0)
      throw ParseError({name, line_number + 1, 1}, "no frames: expected a mask line");
    if (header.declared_frames) {
      long long declared = *header.declared_frames;
      if (declared > frames)
        throw StreamError(StreamCode::frame_count_short, {name, header_line, header_count_column},
                          fmt::format("header declares {} frames, the file has {}", declared, frames));
      if (declared < frames) {
        warn(StreamCode::frame_count, header_line, header_count_column,
             fmt::format("header declares {} frames, the file has {}", declared, frames));
      }
    }
    if (frames >= 2 && steps_are_milliseconds && millisecond_step() > 1) {
      warn(StreamCode::ms_frames, 0, 0, fmt::format("they step by {} at {} fps", millisecond_step(), header.fps));
    }
    return false;
  }
};

FapReader::FapReader(std::istream& in, std::string name, ReadOptions options)
    : impl_(std::make_unique<Impl>(in, std::move(name), std::move(options))) {
  impl_->read_start();
}

FapReader::FapReader(const std::string& path, ReadOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {
  impl_->read_start();
}

FapReader::FapReader(TextTag, std::string_view text, std::string name, ReadOptions options)
    : impl_(std::make_unique<Impl>(text, std::move(name), std::move(options))) {
  impl_->read_start();
}

FapReader FapReader::from_text(std::string_view text, std::string name, ReadOptions options) {
  return FapReader(TextTag{}, text, std::move(name), std::move(options));
}

FapReader::~FapReader() = default;

const FapHeader& FapReader::header() const { return impl_->header; }
bool FapReader::next(FapFrame& frame) { return impl_->next(frame); }
const FapDialect& FapReader::dialect() const { return impl_->dialect; }
long long FapReader::frames_read() const { return impl_->frames; }
int FapReader::line() const { return impl_->data_line; }
const std::string& FapReader::name() const { return impl_->name; }

namespace {
// Every frame takes at least a mask line of 68 one-character tokens.
constexpr std::uintmax_t smallest_frame_bytes = 2 * fap_count;

// input_bytes: the size of the input when known (0 otherwise).
FapStream read_all(FapReader& reader, std::uintmax_t input_bytes) {
  FapStream stream;
  stream.header = reader.header();
  // Growing a vector of large frames costs more than parsing them; trust the header's
  // count, but no further than the input could hold, so that a lying header cannot make a
  // small file allocate gigabytes.
  if (stream.header.declared_frames && input_bytes > 0) {
    auto could_hold = static_cast<long long>(input_bytes / smallest_frame_bytes + 1);
    stream.frames.reserve(static_cast<std::size_t>(std::min(*stream.header.declared_frames, could_hold)));
  }
  // Parse straight into the vector's last slot: no copy of each frame.
  while (reader.next(stream.frames.emplace_back())) {
  }
  stream.frames.pop_back();
  stream.dialect = reader.dialect();
  return stream;
}
}  // namespace

std::vector<std::string> fap_stream_paths(const std::vector<std::string>& paths) {
  std::vector<std::string> files = expand_paths(paths, std::string(file_kind_named("fap_stream").extensions.front()));
  if (files.empty()) throw InvalidArgument({paths.empty() ? std::string() : paths.front()}, "no .fap files found");
  return files;
}

FapStream read_fap_file(const std::string& path, const ReadOptions& options) {
  FapReader reader(path, options);
  std::error_code no_size;
  std::uintmax_t bytes = path == "-" ? 0 : std::filesystem::file_size(path, no_size);
  return read_all(reader, no_size ? 0 : bytes);
}

FapStream read_fap_text(const std::string& text, const std::string& name, const ReadOptions& options) {
  FapReader reader = FapReader::from_text(text, name, options);
  return read_all(reader, text.size());
}

namespace {

constexpr std::string_view stream_extensions[] = {".fap"};
constexpr FileKind stream_kind{"fap_stream", FileFamily::stream, 0, "a FAP stream", stream_extensions};

// A FAP stream starts with a header "version name... fps frames", a mask line (68 or 69 entries
// of 0/1) or, as SEMAINE writes, a lone frame count.
detail::Sniffed sniff_stream(const detail::FileHead& head) {
  const auto tokens = detail::tokenize(head.first_line);
  auto all_digits = [](std::string_view token) {
    return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  bool starts = false;
  if (tokens.size() == 1)
    starts = all_digits(tokens[0].text);
  else if (tokens.size() >= std::size_t(fap_count) &&
           std::all_of(tokens.begin(), tokens.end(), [](const detail::Token& t) { return is_mask_token(t.text); }))
    starts = true;
  else
    starts = tokens.size() >= 3 && (tokens[0].text == "2.1" || tokens[0].text == "2.0") &&
             detail::parse_double(tokens[tokens.size() - 1].text) && detail::parse_double(tokens[tokens.size() - 2].text);
  return starts ? detail::Sniffed{detail::Evidence::first_line} : detail::Sniffed{};
}

}  // namespace

namespace detail {

extern "C" void fapkit_register_stream_file_kinds(FileKindRegistry& registry) { registry.add(stream_kind, sniff_stream); }

}  // namespace detail

}  // namespace fapkit
