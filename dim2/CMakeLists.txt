cdf_add_library(dim2 SOURCES generators.cpp poly_io.cpp quadtree_svg.cpp HEADERS
                    generators.h quadtree_svg.h DEPENDS cdf::core)
