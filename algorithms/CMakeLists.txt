cdf_add_library(algorithms
  SOURCES cases.cpp field_job.cpp point_query.cpp
  HEADERS cases.h field_job.h point_query.h
  DEPENDS cdf::core cdf::dim2 cdf::dim3)
