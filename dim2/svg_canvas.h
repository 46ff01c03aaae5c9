/// @file
/// The frame the SVG pictures share: a part of the plane drawn 800 px on its longer side, y up
/// as in the thesis's figures, on a white background.
#pragma once

#include <algorithm>

#include "core/box.h"
#include "core/text_out.h"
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
  void begin(TextOut& out) const {
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed_text(width, 0)
        << "\" height=\"" << fixed_text(height, 0) << "\" viewBox=\"0 0 " << fixed_text(width, 3)
        << ' ' << fixed_text(height, 3)
        << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  }

  /// Whether the box spanned by a and b meets the view: what lies outside is not written.
  bool shows(const Vec<2>& a, const Vec<2>& b) const {
    return std::max(a.x(), b.x()) >= view.lo.x() && std::min(a.x(), b.x()) <= view.hi.x() &&
           std::max(a.y(), b.y()) >= view.lo.y() && std::min(a.y(), b.y()) <= view.hi.y();
  }

  /// The tree's leaves in view as red outlines (the thesis's quadtree colour).
  void leaves(const Tree<2>& tree, TextOut& out) const {
    out << "<g fill=\"none\" stroke=\"#e74c3c\" stroke-width=\"0.3\">\n";
    for (const NodeId n : tree.leaves()) {
      const Box<2> b = tree.box(n);
      if (!shows(b.lo, b.hi)) continue;
      out << "<rect x=\"" << fixed_text(x(b.lo.x()), 3) << "\" y=\"" << fixed_text(y(b.hi.y()), 3)
          << "\" width=\"" << fixed_text((b.hi.x() - b.lo.x()) * scale, 3) << "\" height=\""
          << fixed_text((b.hi.y() - b.lo.y()) * scale, 3) << "\"/>\n";
    }
    out << "</g>\n";
  }

  Box<2> view;
  double scale, width, height;
};

}  // namespace cdf
