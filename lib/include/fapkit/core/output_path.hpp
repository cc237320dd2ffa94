#pragma once
// Where an output may go, decided before any work: a file holds what its name says (warp -o
// out.jpg, render -o x.png are refused rather than written with bytes that contradict their
// name), and its folder must exist (no command creates folders on the way, so that a typo in
// a path fails at once instead of after minutes of tracking). "-" (standard output) passes;
// a name without an extension passes the name check.
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

namespace fapkit {

// Throws InvalidArgument naming the path when its extension (any case) is not one of
// `extensions` (".png"; `what` says what is written: "a PNG image"), or when the folder it
// would be written in does not exist.
void check_output_path(const std::string& path, std::span<const std::string_view> extensions, std::string_view what);
void check_output_path(const std::string& path, std::initializer_list<std::string_view> extensions, std::string_view what);

// The output of every command that writes a FAP stream: .fap.
void check_fap_output_path(const std::string& path);

// Throws InvalidArgument naming the path when the folder `path` would be written in (its
// parent; the current folder for a bare name) does not exist or is not a folder.
void check_output_folder(const std::string& path);

// An output that is a folder of files (a trained model, a rebuilt library): its parent must
// exist, as for a file, and no file may stand in its place (InvalidArgument). The check before
// any work, and the same check then the folder made when absent.
void check_output_folder_target(const std::string& folder);
void prepare_output_folder(const std::string& folder);

}  // namespace fapkit
