#pragma once
// How a layer registers its file kinds (fapkit/core/file_kind.hpp): a FileKind and a sniffer that
// says how strongly the beginning of a file shows the kind. The registry is filled once, on first
// use, by each layer's registration function in turn: explicit calls rather than static
// initialisers, which a static library would drop from a program that never names their object
// files.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "core/text_input.hpp"
#include "fapkit/core/file_kind.hpp"

namespace fapkit::detail {

// The beginning of a file as the sniffers read it.
struct FileHead {
  std::string_view bytes;     // as read: signatures
  bool xml = false;           // the text (after a byte order mark and blanks) starts with '<'
  std::string_view xml_root;  // then the name of its first element after the prolog
  // Not XML: the lines, the first that is neither blank nor a '#' comment (trimmed), that line
  // in lower case without blanks, and the next line that is not blank.
  std::vector<TextLine> lines;
  std::string_view first_line;
  std::string header;
  std::string_view next_line;
};

// How strongly the content shows a kind; the strongest wins, and among first-line matches the
// longest matched prefix. `numbers` (lines of numbers) is the weakest: a file whose extension
// one kind claims is taken by the extension instead.
enum class Evidence { none, numbers, first_line, marker, xml_root, signature };
struct Sniffed {
  Evidence evidence = Evidence::none;
  std::size_t length = 0;  // of the matched first-line prefix
};
using Sniffer = Sniffed (*)(const FileHead& head);

class FileKindRegistry {
 public:
  // The kind and its extensions must outlive the registry (static data of the layer).
  void add(const FileKind& kind, Sniffer sniff);

  struct Entry {
    const FileKind* kind;
    Sniffer sniff;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

// Each layer registers its kinds in one function beside its parsers (a new format is added
// there). The registry is filled, in layer order, by every such function the program holds
// (lib/src/file_kinds.cpp): core names them as weak symbols, and each layer's CMake target makes
// a program that links it keep its function (-Wl,--undefined, fapkit_layer in lib/CMakeLists.txt),
// so that a program linking only fapkit::streams knows the kinds of streams and the layers below,
// and the whole library knows every kind. The names are unmangled (extern "C") for that option.
void register_file_kinds(FileKindRegistry& registry);  // core/file_kinds.cpp
extern "C" {
void fapkit_register_model_file_kinds(FileKindRegistry& registry);      // model/fdt.cpp
void fapkit_register_fdt_sequence_file_kinds(FileKindRegistry& registry);  // model/fdt_sequence.cpp
void fapkit_register_face_file_kinds(FileKindRegistry& registry);       // faces/face_formats.cpp
void fapkit_register_stream_file_kinds(FileKindRegistry& registry);     // streams/fap_reader.cpp
void fapkit_register_landmark_file_kinds(FileKindRegistry& registry);   // landmarks/landmark_reader.cpp
void fapkit_register_script_file_kinds(FileKindRegistry& registry);     // expressions/animation_script.cpp
void fapkit_register_image_file_kinds(FileKindRegistry& registry);      // pictures/image.cpp
void fapkit_register_video_file_kinds(FileKindRegistry& registry);      // tracking/video_reader.cpp
}

// For sniffers: the first line starts with one of the prefixes (lower case, no blanks).
Sniffed first_line_starts_with(const FileHead& head, std::initializer_list<std::string_view> prefixes);
// The bytes at `offset` are `signature`.
Sniffed signature_at(const FileHead& head, std::size_t offset, std::string_view signature);
// The XML root element is `root`.
Sniffed xml_root_is(const FileHead& head, std::string_view root);

}  // namespace fapkit::detail
