#include "dim2/image_surface.h"

#include <algorithm>
#include <array>

#include "core/errors.h"

namespace cdf {

int otsu_threshold(const GrayImage& image) {
  std::array<double, 256> histogram{};
  for (const std::uint8_t g : image.gray) ++histogram[g];
  const double n = static_cast<double>(image.gray.size());
  double total = 0;
  for (int g = 0; g < 256; ++g) total += g * histogram[g];
  double below = 0, below_sum = 0, best = -1;
  int threshold = -1;
  for (int t = 0; t < 255; ++t) {
    below += histogram[t];
    below_sum += t * histogram[t];
    const double above = n - below;
    if (below == 0 || above == 0) continue;
    const double mean_below = below_sum / below, mean_above = (total - below_sum) / above;
    const double between = below * above * (mean_below - mean_above) * (mean_below - mean_above);
    if (between > best) {
      best = between;
      threshold = t;
    }
  }
  return threshold;
}

namespace {

/// Directions of the pixel-lattice edges: +x, +y, -x, -y (counter-clockwise order).
constexpr int dx[4] = {1, 0, -1, 0};
constexpr int dy[4] = {0, 1, 0, -1};

}  // namespace

Surface image_surface(const GrayImage& image, const ImageSurfaceOptions& options,
                      const std::string& name) {
  const int w = image.width, h = image.height;
  int threshold = options.threshold >= 0 ? options.threshold : otsu_threshold(image);
  // A one-valued image has no Otsu split: it is all object when dark, all background when light.
  if (threshold < 0) threshold = 127;
  const auto object = [&](int c, int r) {
    return c >= 0 && r >= 0 && c < w && r < h && image.at(c, r) <= threshold;
  };
  // Boundary edges on the lattice of pixel corners (X, Y), Y = h - row, object on the left.
  const auto vertex = [&](int x, int y) { return std::size_t(y) * (w + 1) + x; };
  std::vector<std::uint8_t> out((w + 1) * std::size_t(h + 1), 0);
  bool any = false;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (!object(c, r)) continue;
      any = true;
      const int y0 = h - r - 1, y1 = h - r;
      if (!object(c, r + 1)) out[vertex(c, y0)] |= 1 << 0;
      if (!object(c + 1, r)) out[vertex(c + 1, y0)] |= 1 << 1;
      if (!object(c, r - 1)) out[vertex(c + 1, y1)] |= 1 << 2;
      if (!object(c - 1, r)) out[vertex(c, y1)] |= 1 << 3;
    }
  }
  if (!any)
    throw InputError(
        name + ": no object pixels (none with grey value <= " + std::to_string(threshold) + ")");
  ChainSet chains;
  // The curve through the top face of each pixel, for thick points' objects.
  std::vector<std::uint32_t> top_curve(std::size_t(w) * h, UINT32_MAX);
  std::vector<Vec<2>> curve;
  for (int y = 0; y <= h; ++y) {
    for (int x = 0; x <= w; ++x) {
      if (!out[vertex(x, y)]) continue;
      int start = 0;
      while (!(out[vertex(x, y)] & (1 << start))) ++start;
      curve.clear();
      // Each edge is taken when chosen; the first stays until its predecessor chooses it, so a
      // curve through a saddle corner twice still closes where it began.
      int cx = x, cy = y, d = start;
      for (;;) {
        curve.emplace_back(cx + 0.5 * dx[d], cy + 0.5 * dy[d]);
        if (d == 2) top_curve[std::size_t(h - cy) * w + (cx - 1)] = chains.object_count();
        cx += dx[d];
        cy += dy[d];
        const std::uint8_t here = out[vertex(cx, cy)];
        int next = -1;
        for (const int turn : {3, 0, 1}) {  // right first: diagonal pixels stay one object
          if (here & (1 << ((d + turn) % 4))) {
            next = (d + turn) % 4;
            break;
          }
        }
        if (next < 0 || (cx == x && cy == y && next == start)) break;
        out[vertex(cx, cy)] &= ~(1 << next);
        d = next;
      }
      out[vertex(x, y)] &= ~(1 << start);
      chains.add(curve, true);
    }
  }
  if (options.thick) {
    // Each 8-connected component's topmost-leftmost pixel lies under its outer curve.
    std::vector<std::uint32_t> component(std::size_t(w) * h, UINT32_MAX);
    std::vector<std::array<int, 2>> stack;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        if (!object(c, r) || component[std::size_t(r) * w + c] != UINT32_MAX) continue;
        const std::uint32_t id = top_curve[std::size_t(r) * w + c];
        std::vector<Vec<2>> body;
        stack.assign(1, {c, r});
        component[std::size_t(r) * w + c] = id;
        while (!stack.empty()) {
          const auto [pc, pr] = stack.back();
          stack.pop_back();
          body.emplace_back(pc + 0.5, h - pr - 0.5);
          for (int ddr = -1; ddr <= 1; ++ddr) {
            for (int ddc = -1; ddc <= 1; ++ddc) {
              const int nc = pc + ddc, nr = pr + ddr;
              if (!object(nc, nr) || component[std::size_t(nr) * w + nc] != UINT32_MAX) continue;
              component[std::size_t(nr) * w + nc] = id;
              stack.push_back({nc, nr});
            }
          }
        }
        chains.add_body(body, id);
      }
    }
  }
  return chains.surface();
}

}  // namespace cdf
