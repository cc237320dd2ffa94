#pragma once
// `fapkit warp` as one operation: a face picture deformed by a table through its dense field,
// the fold check, the refusal of a field that folds the picture, and the files written (a PNG;
// an animation as a looping GIF or numbered PNGs). The command and the Python module call it and
// print its report; what is refused, and the defaults, are decided here once.
#include <functional>
#include <optional>
#include <string>

#include "fapkit/core/error.hpp"
#include "fapkit/pictures/pixel_field.hpp"
#include "fapkit/pictures/warp.hpp"
#include "fapkit/tracking/face_detector.hpp"

namespace fapkit {

// A GIF's rate when none is asked for (its delays are whole hundredths of a second: 8).
inline constexpr double default_clip_fps = 12.5;

struct WarpImageRequest {
  std::string image;      // PNG or JPEG
  std::string landmarks;  // the image's landmarks in pixels; empty: the face tracker finds them
  std::string table;      // the FDT
  std::string output;     // a .png; with animate, a .gif or OUT.png for OUT-000.png ...
  std::optional<std::string> layout;
  std::string shape_model = default_shape_model;
  WarpOptions warp;
  int animate = 0;            // 0: one picture; N (2..1000): N pictures from neutral to the intensity
  std::optional<double> fps;  // of the GIF
  bool allow_folds = false;   // write a picture whose field folds (with W-WARP-FOLD) instead of refusing it
};

struct WarpImageReport {
  std::string image, expression;  // the expression: the table's name, or its file's stem
  double intensity = 1;
  FieldCheck check;
  std::string summary() const;  // the one line the command prints on stderr
};

// The field folds the picture and folds were not allowed: fold_refusal's words, the source the
// table; the caller adds the remedy in its own terms (an option, an argument).
class FoldRefused : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

// Refuses (FoldRefused) a field that folds unless allowed, then warns W-WARP-FOLD: the one rule,
// for pictures in files and in memory alike.
void check_warp_folds(const FieldCheck& check, double intensity, bool allow_folds, const std::string& table,
                      const WarningSink& warnings);

// Throws InvalidArgument before any work for an output name of another format, a folder that
// does not exist, an animation to standard output or a rate without a GIF; then what reading,
// locating the face and the fold check throw. `checked` hears the report once the fold check is
// known, before a fold is refused; `progress` hears (pictures written, pictures in all).
WarpImageReport warp_image_file(const WarpImageRequest& request, const WarningSink& warnings,
                                const std::function<void(const WarpImageReport&)>& checked = {},
                                const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace fapkit
