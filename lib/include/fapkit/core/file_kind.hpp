#pragma once
// What a file is: a FAP stream, a Facial Deformation Table in one of its formats, a face, a
// landmark file, an image, a video. Core keeps the families and a registry; each layer
// registers its kinds (name, description, extensions, how the content shows it) beside its
// parser, so a new format is one change in its layer. One detector serves every reader and
// command, so that a file of the wrong kind is named for what it is ("smile.fdt: this is an FDT
// (XML), not a FAP stream") instead of failing a parser it was never meant for.
//
// The content decides where it can (an image's or a video's signature bytes, an XML root
// element, a marker line, the first line, lines of numbers); the extension decides only where
// the content says nothing, and only an extension that one kind alone claims, so that a damaged
// file still reaches the parser of its kind and gets that parser's line and column.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit {

// What a kind holds, as a family of readers.
enum class FileFamily { none, stream, fdt, fdt_frames, face, landmarks, image, video, script };
// "a FAP stream", "an FDT", "a face", ...: the family in a message.
std::string_view family_description(FileFamily family);

struct FileKind {
  std::string_view name;         // stable identifier: "fap_stream", "fdt_xml", "landmarks_pts", ...
  FileFamily family = FileFamily::none;
  int format = 0;                // the family's own format (FdtFormat, LandmarkFormat, ...) as registered
  std::string_view description;  // "a FAP stream", "an FDT (XML)", ...
  // The extensions files of the kind have, each listed once, here: where the content says
  // nothing, an extension that one kind alone claims names it; a writer picks its family's
  // format by them (file_kind_for_extension).
  std::span<const std::string_view> extensions;
};

// The kind of a file that shows none (family none).
const FileKind& unknown_file_kind();
// Every registered kind.
std::vector<const FileKind*> file_kinds();
// The registered kind of that name; unknown_file_kind() for another name.
const FileKind& file_kind_named(std::string_view name);

// By content, then by the extension of `path`; unknown when neither tells.
const FileKind& detect_file_kind(std::string_view text, std::string_view path = {});
// The same from the beginning of a file (at most 64 KiB are read). Standard input ("-") is not
// read: it is taken by the extension rule (unknown). Throws IoError when the file cannot be read.
const FileKind& detect_file_kind_of(const std::string& path);
// The kind of `family` that claims the extension of `path` (case-insensitive); null when none.
const FileKind* file_kind_for_extension(std::string_view path, FileFamily family);

// A file of one kind given where another family is wanted. The message says what the file is;
// a program adds what takes it (the fapkit command names the commands).
class WrongFileKind : public ParseError {
 public:
  WrongFileKind(const std::string& path, const FileKind& kind, FileFamily wanted);
  const FileKind& kind() const noexcept { return *kind_; }
  FileFamily wanted() const noexcept { return wanted_; }

 private:
  const FileKind* kind_;
  FileFamily wanted_;
};

// Throws WrongFileKind (located at path) when `kind` is known and of another family than
// `wanted`. Unknown kinds pass, so the wanted family's parser reports what is wrong where.
void require_family(const FileKind& kind, FileFamily wanted, const std::string& path);

}  // namespace fapkit
