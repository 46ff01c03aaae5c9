/// @file
/// Surfaces from segmented images (thesis 4.1.1): a threshold splits objects from background,
/// and surface points sit at the midpoints of the pixel faces between them, in pixel units with
/// y up. The faces are traced into closed curves, one object each (thesis 3.4.2: objects are
/// the connected components of the surface).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dim2/png_io.h"
#include "dim2/surface.h"

namespace cdf {

/// Otsu's threshold: the t maximising the between-class variance of {gray <= t} and
/// {gray > t}; -1 when every pixel has the same value (no split exists).
int otsu_threshold(const GrayImage& image);

struct ImageSurfaceOptions {
  int threshold = -1;  ///< object pixels are those with gray <= threshold; -1 for Otsu's (127
                       ///< when every pixel has one value)
  bool thick = false;  ///< also a point at every object pixel's centre (thesis 5.1.4)
};

/// The surface of the object pixels; outside the image counts as background. Diagonal object
/// pixels belong to one object (the traced boundary turns right first), so a line drawn at 45
/// degrees stays one curve. Thick points take the object of their component's outer curve.
/// @param name the file name for error messages
/// @throw InputError when no pixel is an object pixel
Surface image_surface(const GrayImage& image, const ImageSurfaceOptions& options,
                      const std::string& name);

}  // namespace cdf
