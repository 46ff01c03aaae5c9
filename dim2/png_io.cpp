#include "dim2/png_io.h"

#include <algorithm>
#include <boost/gil.hpp>
#include <boost/gil/extension/io/png.hpp>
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
  boost::gil::gray8_image_t image;
  try {
    boost::gil::read_and_convert_image(path, image, boost::gil::png_tag{});
  } catch (const std::exception& e) {
    throw InputError(path + ": unreadable PNG: " + e.what());
  }
  GrayImage out{static_cast<int>(image.width()), static_cast<int>(image.height()), {}};
  if (out.width == 0 || out.height == 0) throw InputError(path + ": the image is empty");
  out.gray.reserve(std::size_t(out.width) * out.height);
  const auto view = boost::gil::const_view(image);
  for (int r = 0; r < out.height; ++r)
    for (int c = 0; c < out.width; ++c) out.gray.push_back(view(c, r)[0]);
  return out;
}

void write_png(const GrayImage& image, const std::string& path) {
  const auto view = boost::gil::interleaved_view(
      image.width, image.height,
      reinterpret_cast<const boost::gil::gray8_pixel_t*>(image.gray.data()), image.width);
  try {
    boost::gil::write_view(path, view, boost::gil::png_tag{});
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot write PNG: " + e.what());
  }
}

}  // namespace cdf
