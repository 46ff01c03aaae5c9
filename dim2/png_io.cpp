#include "dim2/png_io.h"

#include <png.h>

#include <algorithm>
#include <cstdint>
#include <fstream>

#include "core/errors.h"

namespace cdf {

GrayImage read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  char signature[8] = {};
  in.read(signature, 8);
  static constexpr unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() != 8 || !std::equal(signature, signature + 8, png, [](char a, unsigned char b) {
        return static_cast<unsigned char>(a) == b;
      }))
    throw InputError(path + ": not a PNG file");
  // libpng's simplified API reports corrupt data by return value; GIL's reader longjmps out of
  // its own C++ frames on it, which leaks and skips destructors.
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw InputError(path + ": unreadable PNG: " + image.message);
  if (image.width == 0 || image.height == 0) {
    png_image_free(&image);
    throw InputError(path + ": the image is empty");
  }
  if (std::uint64_t{image.width} * image.height > max_png_pixels) {
    png_image_free(&image);
    throw LimitError(path + ": " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " pixels is more than the limit of " +
                     std::to_string(max_png_pixels));
  }
  image.format = PNG_FORMAT_GRAY;
  GrayImage out{static_cast<int>(image.width), static_cast<int>(image.height), {}};
  out.gray.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.gray.data(), 0, nullptr))
    throw InputError(path + ": unreadable PNG: " + image.message);
  return out;
}

void write_png(const GrayImage& image, const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_GRAY;
  png.flags = PNG_IMAGE_FLAG_FAST;  // the cases' pictures are black and white: compressed anyway
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.gray.data(), image.width, nullptr))
    throw InputError(path + ": cannot write PNG: " + png.message);
}

}  // namespace cdf
