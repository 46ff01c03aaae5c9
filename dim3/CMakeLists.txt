cdf_add_library(dim3
  SOURCES generators.cpp obj_io.cpp offset_surface_io.cpp offset_surfaces.cpp stl_io.cpp tetrahedra_vtu.cpp tetrahedralization.cpp voronoi_vertices.cpp
          triangle_mesh.cpp
  HEADERS generators.h offset_surface_io.h offset_surfaces.h tetrahedra_vtu.h perturbed_in_sphere.h tetrahedralization.h triangle_mesh.h vdb_io.h voronoi_vertices.h
  DEPENDS cdf::core)
# The .vdb writer is a target of its own, cdf::vdb, so that only what writes .vdb files links
# OpenVDB: its library binds some 69,000 symbols when loaded (apps/vdb_module.h), and in one
# archive with the rest of dim3 it was pulled into every program that used dim3, for the string
# functions it also defines. The installed cdf::dim3 still brings it, as it did before the split.
cdf_add_library(vdb SOURCES vdb_io.cpp DEPENDS cdf::core)
target_link_libraries(cdf_dim3 INTERFACE $<INSTALL_INTERFACE:cdf::vdb>)
# Debian's libopenvdb-dev ships its find module in the multiarch cmake/OpenVDB folder; the module
# sets BUILD_SHARED_LIBS, so it runs after the libraries are made. OpenVDB stays private: no
# header of ours includes it.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
target_link_libraries(cdf_vdb PRIVATE OpenVDB::openvdb)
