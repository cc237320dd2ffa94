#pragma once
// What a file is: a FAP stream, a Facial Deformation Table in one of its formats, or a face in
// one of its formats. One detector, used by every reader and command, so that a file of the
// wrong kind is named for what it is ("smile.fdt is an FDT (XML), not a FAP stream: fapkit
// render, fdt show, fdt2fap take it") instead of failing a parser it was never meant for.
//
// The content decides where it can (an XML root element, a CSV header, a FAP header or mask
// line, Greta's #START, a .pts header, two numbers, a MediaPipe block or JSON, an image's or a
// video container's signature bytes); the extension
// decides only where the content says nothing, so that
// a damaged file still reaches the parser of its kind and gets that parser's line and column.
#include <span>
#include <string>
#include <string_view>

namespace fapkit {

enum class FileKind {
  unknown,
  fap_stream,
  fdt_xml,
  fdt_csv,
  fdt_table,
  fdt_frames_csv,  // one table per frame (fap2fdt --all)
  face_xml,
  face_csv,
  face_greta,   // Greta *_FDPs.txt
  face_visage,  // visage text .fdp
  face_xface,   // Xface XML .fdp: vertex indices only, refused by the face reader
  // Landmark files (fapkit/landmarks/landmark_reader.hpp); a face CSV is a feature-point set too.
  landmarks_pts,             // 300-W / menpo .pts
  landmarks_xy,              // "x y" lines (CK+)
  landmarks_sequence,        // frame,fp,x,y
  landmarks_openface,        // OpenFace FeatureExtraction CSV
  landmarks_mediapipe_text,  // NormalizedLandmarkList, protobuf text
  landmarks_mediapipe_json,  // NormalizedLandmarkList, JSON
  // Pictures and videos, whose landmarks the face tracker finds (fapkit/tracking/).
  image,  // PNG or JPEG
  video,  // a container FFmpeg reads (MP4, QuickTime, Matroska, WebM, AVI, Ogg, FLV, MPEG, ASF)
  animation_script,  // a timeline of expressions (.anim, fapkit/expressions/animation_script.hpp)
};

// What a kind holds, as a family of readers.
enum class FileFamily { none, stream, fdt, fdt_frames, face, landmarks, image, video, script };

struct FileKindInfo {
  FileKind kind;
  FileFamily family;
  std::string_view description;  // "a FAP stream", "an FDT (XML)", ...
  std::string_view commands;     // the fapkit commands that take it
};

const FileKindInfo& file_kind_info(FileKind kind);
std::span<const FileKindInfo> file_kinds();

// By content, then by the extension of `path`; unknown when neither tells.
FileKind detect_file_kind(std::string_view text, std::string_view path = {});
// The same from the beginning of a file (at most 64 KiB are read). Standard input ("-") is not
// read: it is taken by the extension rule (unknown). Throws IoError when the file cannot be read.
FileKind detect_file_kind_of(const std::string& path);

// Throws ParseError (located at path) when `kind` is known and of another family than
// `wanted`: the message says what the file is and which commands take it. Unknown kinds pass,
// so the wanted family's parser reports what is wrong where.
void require_family(FileKind kind, FileFamily wanted, const std::string& path);

}  // namespace fapkit
