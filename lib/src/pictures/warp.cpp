#include "fapkit/pictures/warp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "fapkit/core/error.hpp"
#include "fapkit/pictures/field_overlay.hpp"
#include "fapkit/pictures/side_by_side.hpp"

namespace fapkit {

Image warp_image(const Image& image, const PixelField& field) {
  if (image.width != field.width() || image.height != field.height())
    throw InvalidArgument({}, fmt::format("a field over {}x{} pixels cannot warp an image of {}x{}", field.width(),
                                          field.height(), image.width, image.height));
  Image out = image;
  const int channels = image.channels;
  for (int y = 0; y < image.height; ++y) {
    // Newton starts from the neighbour's answer, one pixel on: a few steps fewer than from q - d(q).
    std::optional<Vec2> guess;
    for (int x = 0; x < image.width; ++x) {
      const Vec2 q{double(x), double(y)};
      const Vec2 p = field.source(q, guess);
      guess.reset();
      if (p == q) continue;
      guess = p + Vec2{1, 0};
      const double fx = std::clamp(p.x, 0.0, double(image.width - 1)), fy = std::clamp(p.y, 0.0, double(image.height - 1));
      const int x0 = std::min(int(fx), image.width - 2 < 0 ? 0 : image.width - 2);
      const int y0 = std::min(int(fy), image.height - 2 < 0 ? 0 : image.height - 2);
      const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
      const double u = fx - x0, v = fy - y0;
      const std::uint8_t *p00 = image.at(x0, y0), *p10 = image.at(x1, y0), *p01 = image.at(x0, y1), *p11 = image.at(x1, y1);
      std::uint8_t* target = out.at(x, y);
      for (int c = 0; c < channels; ++c) {
        const double value = (1 - v) * ((1 - u) * p00[c] + u * p10[c]) + v * ((1 - u) * p01[c] + u * p11[c]);
        target[c] = std::uint8_t(std::clamp(std::lround(value), 0L, 255L));
      }
    }
  }
  return out;
}

FaceWarp::FaceWarp(Image image, ImageFace face, const Fdt& table, WarpOptions options)
    : image_(std::move(image)),
      face_(std::move(face)),
      table_(table),
      options_(options),
      field_(DeformationField(face_.anchors(table_), table_, options_.intensity, options_.field), face_, options_.step),
      check_(field_.check()) {
  if (image_.width != face_.width || image_.height != face_.height)
    throw InvalidArgument({}, fmt::format("the face was located in a {}x{} image, not in this {}x{} one", face_.width,
                                          face_.height, image_.width, image_.height));
}

Image FaceWarp::picture(double fraction) const {
  Image warped = warp_image(image_, fraction == 1 ? field_ : field_.scaled(fraction));
  if (options_.grid)
    warped = draw_field_overlay(
        warped, face_, DeformationField(face_.anchors(table_), table_, options_.intensity * fraction, options_.field));
  if (!options_.side_by_side) return warped;
  const Image neutral =
      options_.grid ? draw_field_overlay(image_, face_, DeformationField(face_.anchors(), Fdt{}, 1, options_.field)) : image_;
  return side_by_side(neutral, warped);
}

}  // namespace fapkit
