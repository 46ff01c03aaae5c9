/// @file
/// The in-sphere test under a symbolic perturbation of the lifting (Devillers and Teillaud,
/// "Perturbations for Delaunay and weighted Delaunay 3D triangulations", 2011): every site's
/// lifted height |x|^2 is raised by an infinitesimal that grows with the site's lexicographic
/// rank, so no fifth site is ever exactly on a sphere. The Delaunay tetrahedralisation it
/// defines is unique, whatever the insertion order or the subset of sites around a sphere —
/// which lets every octree leaf decide its tetrahedra alone and agree with its neighbours.
#pragma once

#include <algorithm>
#include <array>

#include "core/robust_predicates.h"

namespace cdf {

/// +1 when e lies inside the perturbed sphere of the positively oriented a, b, c, d, -1 when
/// outside; never 0 for distinct sites.
/// @pre orient(a, b, c, d) > 0 and e differs from a, b, c and d
inline int perturbed_in_sphere(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c, const Vec<3>& d,
                               const Vec<3>& e) {
  const int exact = lifted(a, b, c, d, e);
  if (exact != 0) return exact;
  // On the sphere: the leading perturbation term, from the highest-ranked site down, is the
  // orientation with that site replaced by e (raising a vertex tilts the sphere towards the side
  // of its face where it stands); raising e itself puts it outside.
  std::array<const Vec<3>*, 5> rank{&a, &b, &c, &d, &e};
  std::sort(rank.begin(), rank.end(), [](const Vec<3>* p, const Vec<3>* q) {
    return std::lexicographical_compare(p->data(), p->data() + 3, q->data(), q->data() + 3);
  });
  for (int k = 4; k >= 0; --k) {
    const Vec<3>* top = rank[std::size_t(k)];
    if (top == &e) return -1;
    const int o =
        orient(top == &a ? e : a, top == &b ? e : b, top == &c ? e : c, top == &d ? e : d);
    if (o != 0) return o;
  }
  return -1;  // unreachable: the term of e is reached at the latest
}

}  // namespace cdf
