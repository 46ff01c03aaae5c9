cdf_add_library(core
  SOURCES cell_field.cpp field.cpp leaf_sampler.cpp levels.cpp offset_nodes.cpp leaves_io.cpp nearest_candidates.cpp point_io.cpp point_set.cpp query.cpp
          refine.cpp robust_predicates.cpp root.cpp surface_out.cpp text_fields.cpp tree.cpp
  HEADERS box.h bulk_array.h cell_field.h disjoint_sets.h distinct_sites.h dominance.h edges_io.h errors.h exact_sign.h field.h huge_page_allocator.h index_pairs.h leaf_adjacency.h leaf_sampler.h levels.h offset_nodes.h leaves_io.h nearest_candidates.h nearest_refinement.h neighbours.h point_io.h
          point_set.h predicates.h query.h radix_sort.h random_points.h refine.h robust_predicates.h root.h sorted_search.h stopwatch.h surface_out.h text_fields.h text_out.h tree.h
          types.h vtu_text.h
  DEPENDS Eigen3::Eigen Boost::headers)
