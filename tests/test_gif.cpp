// Animated GIF out (giflib), read back with stb_image: frames, size, delays, colours, the loop
// block, and bad frame lists refused with no file written.
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/pictures/gif.hpp"
#include "fapkit/pictures/image.hpp"
#include "gif_frames.hpp"
#include "image_samples.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

Image solid(int width, int height, std::uint8_t red, std::uint8_t green, std::uint8_t blue) {
  Image image = blank_image(width, height, 3);
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) image.pixels[i] = red, image.pixels[i + 1] = green, image.pixels[i + 2] = blue;
  return image;
}

// The application block NETSCAPE2.0, sub-block 1 (loop count 0 = forever), the block terminator.
const std::string netscape_loop_forever{"NETSCAPE2.0\x03\x01\x00\x00\x00", 16};

}  // namespace

TEST_CASE("GIF: three frames back with their size, delays and colours") {
  const std::vector<Image> frames{solid(32, 24, 255, 0, 0), blank_image(32, 24, 1, 90), gradient_image(32, 24, 3)};
  const std::string bytes = encode_gif(frames, {.delay = 7});
  CHECK(bytes.substr(0, 6) == "GIF89a");
  CHECK(bytes.back() == ';');
  CHECK(bytes.find(netscape_loop_forever) != std::string::npos);
  const DecodedGif gif = decode_gif(bytes);
  REQUIRE(gif.frames.size() == 3);
  CHECK(gif.delays_ms == std::vector<int>{70, 70, 70});
  for (const Image& frame : gif.frames) {
    CHECK(frame.width == 32);
    CHECK(frame.height == 24);
  }
  // Flat colours come back exactly (the palette entry is the mean of its pixels); grey becomes RGB.
  CHECK(gif.frames[0] == solid(32, 24, 255, 0, 0));
  CHECK(gif.frames[1] == solid(32, 24, 90, 90, 90));
  // 768 colours spread over a plane of the colour cube through a 256-entry palette (measured:
  // largest difference 30, mean 4.5).
  CHECK(largest_difference(gif.frames[2], frames[2]) <= 36);
  CHECK(mean_difference(gif.frames[2], frames[2]) < 5.5);
}

// Colours filling a volume of the cube are the hard case for 256 entries; a portrait's lie near
// a few surfaces.
TEST_CASE("GIF: pictures of many colours stay close") {
  const Image waves = wave_image(96, 80, 3);
  const Image face = to_colour(read_image((source_dir() / "samples/face.png").string()));
  for (const Image& picture : {waves, face}) {
    const DecodedGif gif = decode_gif(encode_gif(std::vector<Image>{picture}));
    REQUIRE(gif.frames.size() == 1);
    const double mean = mean_difference(gif.frames[0], picture);
    const int worst = largest_difference(gif.frames[0], picture);
    MESSAGE(picture.width, "x", picture.height, " through 256 colours: mean error ", mean, ", largest ", worst, " grey levels");
    if (picture.width == waves.width) {
      CHECK(mean < 10);  // measured 8.9
      CHECK(worst <= 60);  // 50
    } else {
      CHECK(mean < 0.8);  // 0.63
      CHECK(worst <= 20);  // 15
    }
  }
}

TEST_CASE("GIF: alpha composited over white") {
  Image rgba = blank_image(4, 1, 4);
  const std::vector<std::uint8_t> pixels{0, 0, 0, 0, 0, 0, 0, 255, 200, 100, 50, 128, 10, 20, 30, 255};
  rgba.pixels = pixels;
  Image grey_alpha = blank_image(4, 1, 2);
  grey_alpha.pixels = {0, 0, 0, 255, 100, 51, 200, 255};
  const DecodedGif gif = decode_gif(encode_gif(std::vector<Image>{rgba, grey_alpha}));
  REQUIRE(gif.frames.size() == 2);
  CHECK(gif.frames[0].pixels == std::vector<std::uint8_t>{255, 255, 255, 0, 0, 0, 227, 177, 152, 10, 20, 30});
  CHECK(gif.frames[1].pixels == std::vector<std::uint8_t>{255, 255, 255, 0, 0, 0, 224, 224, 224, 200, 200, 200});
}

TEST_CASE("GIF: no loop block when asked to play once") {
  const std::string bytes = encode_gif(std::vector<Image>{solid(2, 2, 1, 2, 3)}, {.delay = 100, .loop = false});
  CHECK(bytes.find("NETSCAPE2.0") == std::string::npos);
  const DecodedGif gif = decode_gif(bytes);
  REQUIRE(gif.frames.size() == 1);
  CHECK(gif.delays_ms.front() == 1000);
}

TEST_CASE("GIF: no frames, frames of different sizes, malformed frames, bad delays refused") {
  CHECK_THROWS_AS(encode_gif({}), InvalidArgument);
  CHECK_THROWS_AS(encode_gif(std::vector<Image>{solid(4, 4, 0, 0, 0), solid(4, 5, 0, 0, 0)}), InvalidArgument);
  Image broken = solid(4, 4, 0, 0, 0);
  broken.pixels.pop_back();
  CHECK_THROWS_AS(encode_gif(std::vector<Image>{broken}), InvalidArgument);
  CHECK_THROWS_AS(encode_gif(std::vector<Image>{blank_image(65536, 1, 1)}), InvalidArgument);
  CHECK_THROWS_AS(GifEncoder({.delay = -1}), InvalidArgument);
  CHECK_THROWS_AS(GifEncoder({.delay = 65536}), InvalidArgument);
  try {
    encode_gif(std::vector<Image>{solid(4, 4, 0, 0, 0), solid(4, 4, 0, 0, 0), solid(3, 4, 0, 0, 0)});
    FAIL("frames of different sizes accepted");
  } catch (const InvalidArgument& error) {
    CHECK(error.message() == "GIF frame 3 is 3x4 pixels, the first 4x4: all frames must have the same size");
  }

  // A refused frame leaves the encoder as it was.
  GifEncoder encoder;
  encoder.add(solid(4, 4, 9, 9, 9));
  CHECK_THROWS_AS(encoder.add(solid(5, 4, 0, 0, 0)), InvalidArgument);
  encoder.add(solid(4, 4, 200, 9, 9));
  CHECK(encoder.frames() == 2);
  const DecodedGif gif = decode_gif(encoder.finish());
  REQUIRE(gif.frames.size() == 2);
  CHECK(gif.frames[1] == solid(4, 4, 200, 9, 9));
  CHECK(encoder.frames() == 0);
  CHECK_THROWS_AS(encoder.finish(), InvalidArgument);
}

TEST_CASE("GIF: written whole or not at all") {
  const std::vector<Image> frames{solid(8, 8, 0, 0, 255), gradient_image(8, 8, 4)};
  TempDir dir;
  const std::string path = (dir / "clip.gif").string();
  CHECK_THROWS_AS(write_gif({}, path), InvalidArgument);
  CHECK_THROWS_AS(write_gif(std::vector<Image>{frames[0], solid(9, 8, 0, 0, 0)}, path), InvalidArgument);
  CHECK_THROWS_AS(write_gif(frames, (dir / "missing" / "clip.gif").string()), IoError);
  CHECK(fs::is_empty(dir.path()));
  write_gif(frames, path, {.delay = 3});
  CHECK(read_text(path) == encode_gif(frames, {.delay = 3}));
}
