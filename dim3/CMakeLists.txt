cdf_add_library(dim3 SOURCES generators.cpp HEADERS generators.h DEPENDS cdf::core)
