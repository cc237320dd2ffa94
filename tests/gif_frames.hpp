#pragma once
// GIF files read back with stb_image (an independent decoder): the frames as RGB images and
// each frame's delay.
#include <stb_image.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "fapkit/pictures/image.hpp"

namespace fapkit::test {

struct DecodedGif {
  std::vector<Image> frames;
  std::vector<int> delays_ms;  // stb_image gives centiseconds x 10
};

struct StbGifFree {
  void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
  void operator()(int* delays) const { std::free(delays); }  // stb_image allocates them with malloc
};

// No frames when stb_image cannot decode the data.
inline DecodedGif decode_gif(const std::string& bytes) {
  int* delays = nullptr;
  int width = 0, height = 0, count = 0, channels = 0;
  const std::unique_ptr<stbi_uc, StbGifFree> pixels(stbi_load_gif_from_memory(
      reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &delays, &width, &height, &count, &channels, 3));
  const std::unique_ptr<int, StbGifFree> owned_delays(delays);
  DecodedGif gif;
  if (!pixels) return gif;
  const std::size_t frame_bytes = std::size_t(width) * std::size_t(height) * 3;
  for (int k = 0; k < count; ++k) {
    const stbi_uc* frame = pixels.get() + std::size_t(k) * frame_bytes;
    gif.frames.push_back(Image{width, height, 3, std::vector<std::uint8_t>(frame, frame + frame_bytes)});
    gif.delays_ms.push_back(delays ? delays[k] : -1);
  }
  return gif;
}

}  // namespace fapkit::test
