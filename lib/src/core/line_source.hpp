#pragma once
// Reading text input a line at a time in constant memory, shared by the stream readers (FAP
// streams, landmark tracks).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <istream>
#include <memory>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

// Whole lines from a stream through a bounded buffer, so that memory stays constant. A line
// longer than max_length is reported as too long rather than held.
class LineSource {
 public:
  enum class Status { line, end, too_long };

  // name: the input's name for the message of a read failure.
  // The buffer is left uninitialised: zero-filling it costs more than reading a short file.
  LineSource(std::istream& in, const std::string& name, std::size_t max_length)
      : in_(in), name_(name), max_length_(max_length), buffer_(new char[chunk]), capacity_(chunk) {}

  // The next line without its LF; newline tells whether an LF ended it.
  Status next(std::string_view& line, bool& newline) {
    for (;;) {
      const char* base = buffer_.get();
      if (const void* lf = std::memchr(base + scanned_, '\n', end_ - scanned_)) {
        std::size_t at = static_cast<std::size_t>(static_cast<const char*>(lf) - base);
        line = {base + begin_, at - begin_};
        begin_ = scanned_ = at + 1;
        newline = true;
        return line.size() > max_length_ ? Status::too_long : Status::line;
      }
      scanned_ = end_;
      if (end_ - begin_ > max_length_) return Status::too_long;
      if (eof_) {
        if (begin_ == end_) return Status::end;
        line = {base + begin_, end_ - begin_};
        begin_ = scanned_ = end_;
        newline = false;
        return Status::line;
      }
      refill();
    }
  }

 private:
  static constexpr std::size_t chunk = 256 * 1024;

  void refill() {
    if (begin_ > 0) {
      std::memmove(buffer_.get(), buffer_.get() + begin_, end_ - begin_);
      end_ -= begin_;
      scanned_ -= begin_;
      begin_ = 0;
    }
    // Grows only while one line is longer than a chunk, and never past the line limit.
    if (capacity_ - end_ < chunk / 2) {
      std::unique_ptr<char[]> larger(new char[end_ + chunk]);
      std::memcpy(larger.get(), buffer_.get(), end_);
      buffer_ = std::move(larger);
      capacity_ = end_ + chunk;
    }
    in_.read(buffer_.get() + end_, static_cast<std::streamsize>(capacity_ - end_));
    std::streamsize got = in_.gcount();
    if (in_.bad()) throw IoError({name_}, "read failed");
    end_ += static_cast<std::size_t>(got);
    eof_ = got == 0 || in_.eof();
  }

  std::istream& in_;
  const std::string& name_;
  std::size_t max_length_;
  std::unique_ptr<char[]> buffer_;
  std::size_t capacity_;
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
