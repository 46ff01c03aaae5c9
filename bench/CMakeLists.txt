find_package(benchmark REQUIRED)
add_executable(cdf_bench core/field_bench.cpp)
target_link_libraries(cdf_bench PRIVATE cdf::core cdf::dim2 cdf::dim3 benchmark::benchmark cdf_warnings)
target_include_directories(cdf_bench PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(cdf_distance_bench core/distance_bench.cpp)
target_link_libraries(cdf_distance_bench PRIVATE cdf::core cdf::dim2 cdf::dim3 benchmark::benchmark
                      cdf_warnings)
target_include_directories(cdf_distance_bench PRIVATE ${PROJECT_SOURCE_DIR})
