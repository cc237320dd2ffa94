// The only file that includes dlib's headers (they are heavy: one translation unit compiles them).
#include "fapkit/tracking/face_detector.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/image_transforms.h>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

// A grey Image as dlib's generic image (dlib/image_processing/generic_image.h), without a copy.
struct GreyView {
  const Image* image;
};
long num_rows(const GreyView& view) { return view.image->height; }
long num_columns(const GreyView& view) { return view.image->width; }
const void* image_data(const GreyView& view) { return view.image->pixels.data(); }
long width_step(const GreyView& view) { return view.image->width; }

}  // namespace
}  // namespace fapkit

namespace dlib {
template <>
struct image_traits<fapkit::GreyView> {
  using pixel_type = unsigned char;
};
}  // namespace dlib

namespace fapkit {
namespace {

dlib::rectangle to_dlib(const FaceBox& box) {
  return {long(std::lround(box.left)), long(std::lround(box.top)), long(std::lround(box.right)) - 1,
          long(std::lround(box.bottom)) - 1};
}

FaceBox from_dlib(const dlib::rectangle& box, double scale, double x0, double y0) {
  return {double(box.left()) / scale + x0, double(box.top()) / scale + y0, double(box.right() + 1) / scale + x0,
          double(box.bottom() + 1) / scale + y0};
}

// The face's width in the picture the shape predictor reads: a pixel of it is 1/500 of the face.
constexpr double landmark_face_width = 300;

}  // namespace

double detection_confidence(double score) { return 1 / (1 + std::exp(-2 * (score + 0.5))); }

Image to_grey(const Image& image) {
  if (image.channels == 1) return image;
  Image grey = blank_image(image.width, image.height, 1);
  const bool colour = image.channels >= 3;
  for (std::size_t i = 0, n = grey.pixels.size(); i < n; ++i) {
    const std::uint8_t* p = image.pixels.data() + i * std::size_t(image.channels);
    grey.pixels[i] = colour ? std::uint8_t(std::lround(0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2])) : p[0];
  }
  return grey;
}

struct FaceDetector::Impl {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  std::vector<Vec2> mean_shape;
};

FaceDetector::FaceDetector(const std::string& model) : impl_(std::make_unique<Impl>()) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(model, error))
    throw MissingShapeModel({model}, model == default_shape_model
                                         ? "the 68-landmark shape predictor model is not installed: Debian's package "
                                           "libdlib-data provides it (apt-get install libdlib-data)"
                                         : "no such shape predictor model (Debian's libdlib-data provides one at " +
                                               std::string(default_shape_model) + ")");
  std::ifstream in(model, std::ios::binary);
  if (!in) throw IoError({model}, "cannot open the shape predictor model");
  try {
    dlib::deserialize(impl_->predictor, in);
  } catch (const std::exception& e) {
    throw ParseError({model}, fmt::format("not a dlib shape predictor model ({})", e.what()));
  }
  if (impl_->predictor.num_parts() != 68)
    throw ParseError({model}, fmt::format("a shape predictor of {} landmarks, not the 68 of the iBUG layout",
                                          impl_->predictor.num_parts()));
  // dlib keeps the mean shape private; its serialisation starts with a version and that shape.
  in.clear();
  in.seekg(0);
  int version = 0;
  dlib::matrix<float, 0, 1> initial;
  dlib::deserialize(version, in);
  dlib::deserialize(initial, in);
  for (long i = 0; i + 1 < initial.size(); i += 2) impl_->mean_shape.push_back({initial(i), initial(i + 1)});
}

const std::vector<Vec2>& FaceDetector::mean_shape() const { return impl_->mean_shape; }

FaceDetector::~FaceDetector() = default;
FaceDetector::FaceDetector(FaceDetector&&) noexcept = default;
FaceDetector& FaceDetector::operator=(FaceDetector&&) noexcept = default;

std::vector<FaceDetection> FaceDetector::find(const Image& image, const DetectOptions& options) const {
  if (!well_formed(image) || image.width < 1 || image.height < 1)
    throw InvalidArgument({}, fmt::format("no faces in a {}x{} image", image.width, image.height));
  if (!(options.scale > 0) || !std::isfinite(options.scale))
    throw InvalidArgument({}, fmt::format("a detection scale of {}", options.scale));
  Image converted;
  const GreyView view{image.channels == 1 ? &image : &(converted = to_grey(image))};
  FaceBox region{0, 0, double(image.width), double(image.height)};
  if (options.region) {
    region.left = std::clamp(std::floor(options.region->left), 0.0, double(image.width));
    region.top = std::clamp(std::floor(options.region->top), 0.0, double(image.height));
    region.right = std::clamp(std::ceil(options.region->right), region.left, double(image.width));
    region.bottom = std::clamp(std::ceil(options.region->bottom), region.top, double(image.height));
  }
  const long width = long(std::lround(region.width() * options.scale));
  const long height = long(std::lround(region.height() * options.scale));
  if (width < 1 || height < 1) return {};
  dlib::array2d<unsigned char> searched(height, width);
  const auto part = dlib::sub_image(view, dlib::rectangle(long(region.left), long(region.top), long(region.right) - 1,
                                                           long(region.bottom) - 1));
  dlib::resize_image(part, searched);
  double scale_x = double(width) / region.width();
  for (int k = 0; k < options.upsample; ++k) {
    dlib::pyramid_up(searched);
    scale_x *= 2;
  }
  std::vector<dlib::rect_detection> found;
  impl_->detector(searched, found, options.threshold);
  std::vector<FaceDetection> faces;
  for (const dlib::rect_detection& d : found)
    faces.push_back({from_dlib(d.rect, scale_x, region.left, region.top), d.detection_confidence});
  std::stable_sort(faces.begin(), faces.end(),
                   [](const FaceDetection& a, const FaceDetection& b) { return a.box.area() > b.box.area(); });
  return faces;
}

std::vector<Vec2> FaceDetector::landmarks(const Image& image, const FaceBox& box) const {
  if (!well_formed(image) || image.width < 1 || image.height < 1)
    throw InvalidArgument({}, fmt::format("no landmarks in a {}x{} image", image.width, image.height));
  if (!(box.width() > 0) || !(box.height() > 0) || !std::isfinite(box.area()))
    throw InvalidArgument({}, fmt::format("no landmarks in a box of {}x{} pixels", box.width(), box.height()));
  Image converted;
  const GreyView view{image.channels == 1 ? &image : &(converted = to_grey(image))};
  // dlib places whole pixels: the face is enlarged (around its box, which the predictor's
  // features stay near) until a pixel is a fraction of the face's, for sub-pixel landmarks.
  const double scale = std::max(1.0, landmark_face_width / box.width());
  const FaceBox around{std::clamp(std::floor(box.left - box.width() / 2), 0.0, double(image.width - 1)),
                       std::clamp(std::floor(box.top - box.height() / 2), 0.0, double(image.height - 1)),
                       std::clamp(std::ceil(box.right + box.width() / 2), 1.0, double(image.width)),
                       std::clamp(std::ceil(box.bottom + box.height() / 2), 1.0, double(image.height))};
  const long width = std::max(1L, long(std::lround(around.width() * scale)));
  const long height = std::max(1L, long(std::lround(around.height() * scale)));
  const double sx = double(width) / around.width(), sy = double(height) / around.height();
  dlib::array2d<unsigned char> enlarged(height, width);
  dlib::resize_image(dlib::sub_image(view, dlib::rectangle(long(around.left), long(around.top), long(around.right) - 1,
                                                             long(around.bottom) - 1)),
                     enlarged);
  // resize_image maps pixel centres so that the corners meet: x' = x * (width - 1) / (w - 1).
  const double cx = around.width() > 1 ? double(width - 1) / (around.width() - 1) : sx;
  const double cy = around.height() > 1 ? double(height - 1) / (around.height() - 1) : sy;
  const FaceBox scaled{(box.left - around.left) * cx, (box.top - around.top) * cy, (box.right - around.left) * cx,
                       (box.bottom - around.top) * cy};
  const dlib::full_object_detection shape = impl_->predictor(enlarged, to_dlib(scaled));
  std::vector<Vec2> points;
  points.reserve(shape.num_parts());
  for (unsigned long i = 0; i < shape.num_parts(); ++i)
    points.push_back({double(shape.part(i).x()) / cx + around.left, double(shape.part(i).y()) / cy + around.top});
  return points;
}

std::vector<DetectedFace> FaceDetector::detect(const Image& image, const DetectOptions& options) const {
  std::vector<DetectedFace> faces;
  for (const FaceDetection& detection : find(image, options)) faces.push_back({detection, landmarks(image, detection.box)});
  return faces;
}

}  // namespace fapkit
