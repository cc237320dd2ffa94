#pragma once
// Reading text input a line at a time in constant memory, shared by the stream readers (FAP
// streams, landmark tracks).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <istream>
#include <memory>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

// Whole lines through a bounded buffer, so that memory stays constant: from any input a chunk
// at a time (a file descriptor, a stream), or straight from text in memory (no copy). A line
// longer than max_length is reported as too long rather than held.
class LineSource {
 public:
  enum class Status { line, end, too_long };
  // Fills into with up to most bytes; 0 at the end of the input. Throws IoError.
  using Read = std::function<std::size_t(char* into, std::size_t most)>;

  // The buffer is left uninitialised: zero-filling it costs more than reading a short file.
  LineSource(Read read, std::size_t max_length)
      : read_(std::move(read)), max_length_(max_length), buffer_(new char[first_chunk]), capacity_(first_chunk) {
    data_ = buffer_.get();
  }
  // name: the stream's name for the message of a read failure (kept by reference).
  LineSource(std::istream& in, const std::string& name, std::size_t max_length)
      : LineSource(stream_read(in, name), max_length) {}
  LineSource(std::string_view text, std::size_t max_length)
      : max_length_(max_length), data_(text.data()), end_(text.size()), eof_(true) {}

  // The next line without its LF; newline tells whether an LF ended it.
  Status next(std::string_view& line, bool& newline) {
    for (;;) {
      if (const void* lf = std::memchr(data_ + scanned_, '\n', end_ - scanned_)) {
        std::size_t at = static_cast<std::size_t>(static_cast<const char*>(lf) - data_);
        line = {data_ + begin_, at - begin_};
        begin_ = scanned_ = at + 1;
        newline = true;
        return line.size() > max_length_ ? Status::too_long : Status::line;
      }
      scanned_ = end_;
      if (end_ - begin_ > max_length_) return Status::too_long;
      if (eof_) {
        if (begin_ == end_) return Status::end;
        line = {data_ + begin_, end_ - begin_};
        begin_ = scanned_ = end_;
        newline = false;
        return Status::line;
      }
      refill();
    }
  }

 private:
  // Large reads: a syscall per MiB costs nothing beside parsing it. A reader starts at 64 KiB,
  // since most inputs are short: under the sanitizers every 1 MiB block is mapped afresh with
  // its shadow, which made the fuzzers' readers of short inputs ten times slower.
  static constexpr std::size_t chunk = 1 << 20;
  static constexpr std::size_t first_chunk = 1 << 16;

  static Read stream_read(std::istream& in, const std::string& name) {
    return [&in, &name](char* into, std::size_t most) -> std::size_t {
      in.read(into, static_cast<std::streamsize>(most));
      if (in.bad()) throw IoError({name}, "read failed");
      return static_cast<std::size_t>(in.gcount());
    };
  }

  void refill() {
    if (begin_ > 0) {
      std::memmove(buffer_.get(), buffer_.get() + begin_, end_ - begin_);
      end_ -= begin_;
      scanned_ -= begin_;
      begin_ = 0;
    }
    // Grows while reads come back full, up to a chunk, and past it only while one line is
    // longer than a chunk, never past the line limit.
    if (capacity_ < step_ || capacity_ - end_ < step_ / 2) {
      std::unique_ptr<char[]> larger(new char[end_ + step_]);
      std::memcpy(larger.get(), buffer_.get(), end_);
      buffer_ = std::move(larger);
      capacity_ = end_ + step_;
      data_ = buffer_.get();
    }
    const std::size_t most = capacity_ - end_;
    const std::size_t got = read_(buffer_.get() + end_, most);
    end_ += got;
    eof_ = got == 0;
    if (got == most && step_ < chunk) step_ *= 2;
  }

  Read read_;
  std::size_t max_length_;
  std::unique_ptr<char[]> buffer_;
  std::size_t capacity_ = 0;
  std::size_t step_ = first_chunk;
  const char* data_ = nullptr;
  std::size_t begin_ = 0, end_ = 0, scanned_ = 0;
  bool eof_ = false;
};

// The stream of a path: standard input for "-", otherwise the file opened into `file`.
// Throws IoError for a folder or a file that cannot be opened.
inline std::istream& open_input(const std::string& path, std::unique_ptr<std::ifstream>& file) {
  if (path == "-") return std::cin;
  std::error_code code;
  if (std::filesystem::is_directory(path, code)) throw IoError({path}, "is a folder, not a file");
  file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw IoError({path}, std::string("cannot open: ") + std::strerror(errno));
  return *file;
}

}  // namespace fapkit::detail
