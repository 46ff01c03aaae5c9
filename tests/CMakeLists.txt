find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(cdf_tests
  core/field_test.cpp core/levels_test.cpp core/neighbours_test.cpp core/point_io_test.cpp
  core/query_test.cpp core/tree_test.cpp)
target_link_libraries(cdf_tests PRIVATE cdf::algorithms GTest::gtest_main cdf_warnings)
target_include_directories(cdf_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(cdf_tests DISCOVERY_TIMEOUT 60)
