cdf_add_library(dim3
  SOURCES generators.cpp obj_io.cpp offset_surface_io.cpp offset_surfaces.cpp stl_io.cpp tetrahedra_vtu.cpp tetrahedralization.cpp voronoi_vertices.cpp
          triangle_mesh.cpp vdb_io.cpp
  HEADERS generators.h offset_surface_io.h offset_surfaces.h tetrahedra_vtu.h perturbed_in_sphere.h tetrahedralization.h triangle_mesh.h vdb_io.h voronoi_vertices.h
  DEPENDS cdf::core)
# Debian's libopenvdb-dev ships its find module in the multiarch cmake/OpenVDB folder; the module
# sets BUILD_SHARED_LIBS, so it runs after the library is made. OpenVDB stays private: no header
# of ours includes it.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
target_link_libraries(cdf_dim3 PRIVATE OpenVDB::openvdb)
