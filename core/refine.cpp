#include "core/refine.h"

#include <cmath>

#include "core/cell_field.h"
#include "core/root.h"
#include "core/text_fields.h"

namespace cdf {

void validate(const RefineOptions& options, double root_side, double root_magnitude,
              int tree_max_depth) {
  if (!std::isfinite(options.min_leaf) || !(options.min_leaf > 0))
    throw InputError("--min-leaf: must be a positive finite number, not " +
                     format_real(options.min_leaf, 6));
  if (options.subsamples < 1 || options.subsamples > CellEvaluator<2>::max_subsamples)
    throw InputError("--subsamples: must be a whole number from 1 to " +
                     std::to_string(CellEvaluator<2>::max_subsamples) + ", not " +
                     std::to_string(options.subsamples));
  if (options.max_depth > tree_max_depth)
    throw InputError("maximum depth " + std::to_string(options.max_depth) + " exceeds the tree's " +
                     std::to_string(tree_max_depth));
  // An explicit smaller max_depth accepts larger leaves; the tree's own depth cannot be passed.
  if (std::ldexp(root_side, -tree_max_depth) > options.min_leaf)
    throw InputError("--min-leaf: " + format_real(options.min_leaf, 6) + " needs more than " +
                     std::to_string(tree_max_depth) + " levels below a root of side " +
                     format_real(root_side, 6));
  require_normal_squares(root_side, options.min_leaf, "--min-leaf");
  if (const double finest = finest_leaf_at(root_magnitude); options.min_leaf < finest) {
    throw InputError("--min-leaf: " + format_real(options.min_leaf, 6) +
                     " is finer than doubles resolve at coordinates near " +
                     format_real(root_magnitude, 6) + " (at least " + format_real(finest, 2) +
                     "): move the points nearer the origin or raise --min-leaf");
  }
}

}  // namespace cdf
