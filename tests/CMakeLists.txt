find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(cdf_tests
  core/bulk_array_test.cpp core/field_test.cpp core/index_pairs_test.cpp core/leaf_sampler_test.cpp core/levels_test.cpp core/nearest_candidates_test.cpp core/neighbours_test.cpp core/point_io_test.cpp
  core/query_test.cpp core/radix_sort_test.cpp core/robust_predicates_test.cpp core/sorted_search_test.cpp core/text_fields_test.cpp core/tree_test.cpp
  algorithms/point_query_test.cpp algorithms/surface_mesh_test.cpp algorithms/voronoi_edges_3d_test.cpp algorithms/voronoi_mesh_test.cpp dim2/generators_test.cpp dim2/image_surface_test.cpp
  dim2/crossing_free_test.cpp dim2/grid_cells_test.cpp dim2/half_edge_faces_test.cpp dim2/delaunay_test.cpp dim2/mesh_io_test.cpp dim2/planar_subdivision_test.cpp dim2/point_grid_test.cpp dim2/poly_io_test.cpp dim3/offset_surfaces_test.cpp dim3/tetrahedralization_test.cpp dim3/triangle_mesh_test.cpp dim3/voronoi_vertices_test.cpp)
# CGAL (GPL, header-only) is the 3D Delaunay oracle of the tests, never linked into cdfmesh.
find_package(CGAL REQUIRED)
target_link_libraries(cdf_tests PRIVATE cdf::algorithms CGAL::CGAL GTest::gtest_main cdf_warnings)
target_include_directories(cdf_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(cdf_tests DISCOVERY_TIMEOUT 60)

# The .vdb tests read grids back with OpenVDB itself: a program of their own, as loading OpenVDB
# costs every process that links it some 35 ms (apps/vdb_module.h), and ctest runs each test
# as a process.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
add_executable(cdf_vdb_tests dim3/vdb_io_test.cpp)
target_link_libraries(cdf_vdb_tests PRIVATE cdf::core cdf::dim3 cdf::vdb OpenVDB::openvdb
                                            GTest::gtest_main cdf_warnings)
target_include_directories(cdf_vdb_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(cdf_vdb_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/cli_test.sh $<TARGET_FILE:cdfmesh>)

# VTK's Python module comes with Debian's python3-vtk9, for the system interpreter.
find_program(CDF_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME vtu_reads_back_in_vtk
         COMMAND ${CDF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/vtu_check.py $<TARGET_FILE:cdfmesh>)

# Gmsh reads mesh.msh and checks its coherence headless (Debian's gmsh package).
find_program(CDF_GMSH gmsh)
if(CDF_GMSH)
  add_test(NAME gmsh_checks_mesh
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/gmsh_check.sh $<TARGET_FILE:cdfmesh> ${CDF_GMSH})
endif()

# The installed package is only meaningful for an uninstrumented build.
if(NOT CDF_SANITIZE)
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
endif()
