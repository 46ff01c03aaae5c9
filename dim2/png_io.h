/// @file
/// PNG files as grey images: read with libpng's simplified API (it fails by return value on
/// corrupt data, where GIL's reader longjmps through C++ frames), written with Boost.GIL. The
/// source keeps to C++17: Boost 1.74's GIL PNG headers do not compile as C++20.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cdf {

/// 8-bit grey pixels, row 0 at the top as image files store them.
struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> gray;

  std::uint8_t at(int column, int row) const { return gray[std::size_t(row) * width + column]; }
};

/// Images beyond this many pixels are refused before any pixel memory is taken (1 GiB).
inline constexpr std::uint64_t max_png_pixels = std::uint64_t{1} << 30;

/// Reads a PNG of any colour type, converted to grey.
/// @throw InputError naming the file if it cannot be opened or is not a readable PNG
/// @throw LimitError if it has more than max_png_pixels pixels
GrayImage read_png(const std::string& path);
/// Writes an 8-bit grey PNG.
/// @throw InputError naming the file if it cannot be written
void write_png(const GrayImage& image, const std::string& path);

}  // namespace cdf
