cmake_minimum_required(VERSION 3.22)
project(cdfmesh VERSION 0.1.0 DESCRIPTION "Adaptive correspondence distance fields for meshing"
        LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CDF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CDF_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(CDF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent libraries, as the command line's OpenVDB module links them too.
# cdf_add_library turns semantic interposition off, which would keep calls within a library from
# being inlined: the benchmarks run the same instruction counts as without PIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(PNG REQUIRED)

add_library(cdf_warnings INTERFACE)
target_compile_options(cdf_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CDF_SANITIZE)
  target_compile_options(cdf_warnings INTERFACE -fsanitize=address,undefined
                                                -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(cdf_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One library per source folder (and dim3's OpenVDB writer apart), dependencies pointing one
# way: core <- dim2, dim3 <- algorithms.
function(cdf_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;DEPENDS" ${ARGN})
  add_library(cdf_${name} ${ARG_SOURCES})
  add_library(cdf::${name} ALIAS cdf_${name})
  set_target_properties(cdf_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME cdf_${name})
  target_include_directories(cdf_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/cdfmesh>)
  target_link_libraries(cdf_${name} PUBLIC ${ARG_DEPENDS} PRIVATE $<BUILD_INTERFACE:cdf_warnings>)
  target_compile_options(cdf_${name} PRIVATE -fno-semantic-interposition)
  install(TARGETS cdf_${name} EXPORT cdfmeshTargets)
  install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cdfmesh/${name})
endfunction()

add_subdirectory(core)
add_subdirectory(dim2)
add_subdirectory(dim3)
add_subdirectory(algorithms)
add_subdirectory(apps)

include(CMakePackageConfigHelpers)
install(EXPORT cdfmeshTargets NAMESPACE cdf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdfmesh)
configure_package_config_file(cmake/cdfmeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cdfmeshConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdfmesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cdfmeshConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cdfmeshConfig.cmake ${PROJECT_BINARY_DIR}/cdfmeshConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cdfmesh)

if(CDF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CDF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
