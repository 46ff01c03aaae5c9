cdf_add_library(algorithms
  SOURCES cases.cpp field_job.cpp
  HEADERS cases.h field_job.h
  DEPENDS cdf::core cdf::dim2 cdf::dim3)
