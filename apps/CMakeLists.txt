add_executable(cdfmesh
  case_command.cpp command_line.cpp field_command.cpp heap.cpp main.cpp query_command.cpp
  spatial_input.cpp staged_output.cpp surface_command.cpp voronoi_command.cpp write_field.cpp write_surface.cpp
  write_voronoi.cpp)
target_compile_definitions(cdfmesh PRIVATE CDFMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(cdfmesh PRIVATE cdf::algorithms Boost::program_options cdf_warnings)
install(TARGETS cdfmesh)
