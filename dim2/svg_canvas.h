/// @file
/// The frame the SVG pictures share: a part of the plane drawn 800 px on its longer side, y up
/// as in the thesis's figures, on a white background.
#pragma once

#include <algorithm>
#include <cstdio>
#include <ostream>

#include "core/box.h"
#include "core/tree.h"

namespace cdf {

struct SvgCanvas {
  explicit SvgCanvas(const Box<2>& view)
      : view(view),
        scale(800 / (view.hi - view.lo).maxCoeff()),
        width((view.hi - view.lo).x() * scale),
        height((view.hi - view.lo).y() * scale) {}

  double x(double v) const { return (v - view.lo.x()) * scale; }
  double y(double v) const { return height - (v - view.lo.y()) * scale; }

  /// The opening <svg> element and the background.
  void begin(std::ostream& out) const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                  "viewBox=\"0 0 %.3f %.3f\">\n<rect width=\"100%%\" height=\"100%%\" "
                  "fill=\"#ffffff\"/>\n",
                  width, height, width, height);
    out << buf;
  }

  /// Whether the box spanned by a and b meets the view: what lies outside is not written.
  bool shows(const Vec<2>& a, const Vec<2>& b) const {
    return std::max(a.x(), b.x()) >= view.lo.x() && std::min(a.x(), b.x()) <= view.hi.x() &&
           std::max(a.y(), b.y()) >= view.lo.y() && std::min(a.y(), b.y()) <= view.hi.y();
  }

  /// The tree's leaves in view as red outlines (the thesis's quadtree colour).
  void leaves(const Tree<2>& tree, std::ostream& out) const {
    char buf[256];
    out << "<g fill=\"none\" stroke=\"#e74c3c\" stroke-width=\"0.3\">\n";
    for (const NodeId n : tree.leaves()) {
      const Box<2> b = tree.box(n);
      if (!shows(b.lo, b.hi)) continue;
      std::snprintf(buf, sizeof buf,
                    "<rect x=\"%.3f\" y=\"%.3f\" width=\"%.3f\" height=\"%.3f\"/>\n", x(b.lo.x()),
                    y(b.hi.y()), (b.hi.x() - b.lo.x()) * scale, (b.hi.y() - b.lo.y()) * scale);
      out << buf;
    }
    out << "</g>\n";
  }

  Box<2> view;
  double scale, width, height;
};

}  // namespace cdf
