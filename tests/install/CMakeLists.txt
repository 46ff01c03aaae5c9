# A tiny outside project built against the installed package.
cmake_minimum_required(VERSION 3.22)
project(cdfmesh_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(cdfmesh 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE cdf::core cdf::dim2)
add_executable(mesher mesher.cpp)
target_link_libraries(mesher PRIVATE cdf::algorithms)
