cdf_add_library(dim2
  SOURCES crossing_free.cpp delaunay.cpp delaunay_faces.cpp edge_collapse.cpp generators.cpp ghost_points.cpp half_edge_faces.cpp image_surface.cpp merged_regions.cpp mesh_io.cpp mesh_quality.cpp
          mesh_svg.cpp nested_components.cpp normal_correspondences.cpp offset_contours.cpp planar_subdivision.cpp voronoi_edge.cpp voronoi_io.cpp
          png_io.cpp poly_io.cpp quadtree_svg.cpp surface.cpp
  HEADERS crossing_free.h delaunay.h delaunay_faces.h edge_collapse.h svg_canvas.h edge_grid.h generators.h ghost_points.h image_surface.h merged_regions.h mesh_graph.h mesh_io.h
          mesh_quality.h mesh_svg.h normal_correspondences.h offset_contours.h
          planar_subdivision.h png_io.h poly_io.h quadtree_svg.h segment_conflict.h surface.h voronoi_edge.h voronoi_io.h
  DEPENDS cdf::core PNG::PNG)
# Boost 1.74's GIL PNG headers spell constructors as template-ids, which C++20 rejects.
set_source_files_properties(png_io.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
