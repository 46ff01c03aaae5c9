add_executable(cdfmesh
  case_command.cpp command_line.cpp field_command.cpp heap.cpp main.cpp query_command.cpp
  spatial_input.cpp staged_output.cpp surface_command.cpp vdb_module_loader.cpp voronoi_command.cpp
  write_field.cpp write_surface.cpp write_voronoi.cpp)
target_compile_definitions(cdfmesh PRIVATE CDFMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(cdfmesh PRIVATE cdf::algorithms Boost::program_options ${CMAKE_DL_LIBS}
                                      cdf_warnings)

# The .vdb writer, and with it OpenVDB, is a module loaded only for --out-vdb (vdb_module.h
# says why): beside the executable when built, in the library folder's cdfmesh/ when installed.
add_library(cdfmesh_vdb MODULE vdb_module.cpp)
target_link_libraries(cdfmesh_vdb PRIVATE cdf::vdb cdf_warnings)
set_target_properties(cdfmesh_vdb PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(cdfmesh cdfmesh_vdb)
file(RELATIVE_PATH bin_to_module ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/cdfmesh)
target_compile_definitions(cdfmesh PRIVATE CDFMESH_BIN_TO_MODULE="${bin_to_module}")
install(TARGETS cdfmesh)
install(TARGETS cdfmesh_vdb LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/cdfmesh)
