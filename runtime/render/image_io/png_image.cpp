#include "render/image_io/png_image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <span>
#include <vector>

#include "core/file_io.hpp"

namespace kiosk::render {
namespace {

constexpr std::size_t kMaxPngFileBytes = std::size_t{256} << 20;
constexpr std::uint64_t kMaxPngPixels = std::uint64_t{16384} * 16384;

}  // namespace

Result<Image> read_png(const std::string& path) {
  // Through the one reader (regular file, size limit, no blocking on a FIFO), then from memory.
  auto bytes = read_file_bytes(path, kMaxPngFileBytes);
  if (!bytes) return bytes.error();
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes->data(), bytes->size()))
    return make_error(path + ": cannot read PNG: " + png.message);
  if (static_cast<std::uint64_t>(png.width) * png.height > kMaxPngPixels) {
    png_image_free(&png);
    return make_error(path + ": PNG of " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                      " pixels is over the limit");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr))
    return make_error(path + ": cannot decode PNG: " + png.message);
  return image;
}

Status write_png(const std::string& path, const Image& image) {
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    return make_error(path + ": image buffer does not match its size");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  // To memory, then the atomic replace: a reader never sees half a PNG.
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, image.rgba.data(), 0, nullptr))
    return make_error(path + ": cannot encode PNG: " + png.message);
  std::vector<std::byte> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(), 0, nullptr))
    return make_error(path + ": cannot encode PNG: " + png.message);
  bytes.resize(size);
  return write_file_atomic(path, std::span<const std::byte>(bytes));
}

Result<ImageDifference> compare_images(const Image& expected, const Image& actual, int tolerance) {
  if (expected.width != actual.width || expected.height != actual.height)
    return make_error("image sizes differ: expected " + std::to_string(expected.width) + "x" +
                      std::to_string(expected.height) + ", got " + std::to_string(actual.width) + "x" +
                      std::to_string(actual.height));
  ImageDifference d;
  d.visual = expected;
  const std::size_t n = static_cast<std::size_t>(expected.width) * expected.height;
  for (std::size_t i = 0; i < n; ++i) {
    int delta = 0;
    for (int c = 0; c < 4; ++c)
      delta = std::max(delta, std::abs(int(expected.rgba[i * 4 + c]) - int(actual.rgba[i * 4 + c])));
    d.max_channel_delta = std::max(d.max_channel_delta, delta);
    std::uint8_t* v = &d.visual.rgba[i * 4];
    if (delta > tolerance) {
      ++d.differing_pixels;
      v[0] = 255, v[1] = 0, v[2] = 0;
    } else {
      for (int c = 0; c < 3; ++c) v[c] = static_cast<std::uint8_t>(v[c] / 4);
    }
    v[3] = 255;
  }
  return d;
}

Image halve(const Image& in) {
  Image out{in.width / 2, in.height / 2, {}};
  out.rgba.resize(static_cast<std::size_t>(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        auto at = [&](int dx, int dy) {
          return int(in.rgba[((static_cast<std::size_t>(2 * y + dy) * in.width) + 2 * x + dx) * 4 + c]);
        };
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] =
            static_cast<std::uint8_t>((at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1) + 2) / 4);
      }
  return out;
}

Result<Image> read_png_at_most(const std::string& path, int max_width_px) {
  auto img = read_png(path);
  if (!img) return img.error();
  while (img->width > max_width_px && img->width >= 4 && img->height >= 4) *img = halve(*img);
  return img;
}

}  // namespace kiosk::render
