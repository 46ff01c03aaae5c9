cdf_add_library(algorithms
  SOURCES cases.cpp field_job.cpp offset_cases.cpp point_query.cpp surface_cases.cpp surface_mesh.cpp surface_stats.cpp voronoi_cases.cpp voronoi_edges_3d.cpp voronoi_mesh.cpp
  HEADERS case_registry.h cases.h field_job.h point_query.h surface_mesh.h surface_stats.h voronoi_edges_3d.h voronoi_mesh.h
  DEPENDS cdf::core cdf::dim2 cdf::dim3)
