find_package(benchmark REQUIRED)
add_executable(cdf_bench core/field_bench.cpp)
target_link_libraries(cdf_bench PRIVATE cdf::core cdf::dim2 cdf::dim3 benchmark::benchmark cdf_warnings)
target_include_directories(cdf_bench PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(cdf_output_bench core/output_bench.cpp)
target_link_libraries(cdf_output_bench PRIVATE cdf::core benchmark::benchmark cdf_warnings)
target_include_directories(cdf_output_bench PRIVATE ${PROJECT_SOURCE_DIR})

# Debian's libopenvdb-dev ships its find module in the multiarch cmake/OpenVDB folder.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
add_library(cdf_openvdb_baseline STATIC baselines/openvdb_band.cpp)
target_link_libraries(cdf_openvdb_baseline PRIVATE cdf::core OpenVDB::openvdb)
target_include_directories(cdf_openvdb_baseline PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(cdf_distance_bench core/distance_bench.cpp)
target_link_libraries(cdf_distance_bench PRIVATE cdf::algorithms cdf::core cdf::dim2 cdf::dim3 cdf_openvdb_baseline
                      benchmark::benchmark cdf_warnings)
target_include_directories(cdf_distance_bench PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(cdf_surface_bench algorithms/surface_bench.cpp)
target_link_libraries(cdf_surface_bench PRIVATE cdf::algorithms benchmark::benchmark cdf_warnings)
target_include_directories(cdf_surface_bench PRIVATE ${PROJECT_SOURCE_DIR})

# CGAL (Debian's libcgal-dev, header-only) joins the comparison where it is installed.
find_package(CGAL QUIET)
add_executable(cdf_voronoi_bench algorithms/voronoi_bench.cpp)
target_link_libraries(cdf_voronoi_bench PRIVATE cdf::algorithms benchmark::benchmark cdf_warnings)
target_include_directories(cdf_voronoi_bench PRIVATE ${PROJECT_SOURCE_DIR})
add_executable(cdf_voronoi3d_bench algorithms/voronoi3d_bench.cpp)
target_link_libraries(cdf_voronoi3d_bench PRIVATE cdf::algorithms benchmark::benchmark cdf_warnings)
target_include_directories(cdf_voronoi3d_bench PRIVATE ${PROJECT_SOURCE_DIR})
if(CGAL_FOUND)
  foreach(bench cdf_voronoi_bench cdf_voronoi3d_bench)
    target_compile_definitions(${bench} PRIVATE CDF_HAVE_CGAL)
    target_link_libraries(${bench} PRIVATE CGAL::CGAL)
  endforeach()
endif()

add_executable(cdf_offset_surface_bench algorithms/offset_surface_bench.cpp)
target_link_libraries(cdf_offset_surface_bench PRIVATE cdf::dim3 benchmark::benchmark cdf_warnings)
target_include_directories(cdf_offset_surface_bench PRIVATE ${PROJECT_SOURCE_DIR})
