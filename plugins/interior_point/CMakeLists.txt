# The real-time solver: our own interior-point method (Eigen only).
forcedist_layer_library(forcedist_interior_point interior_point
  SOURCES interior_point_solver.cpp block_kkt.cpp
  PUBLIC_LINK forcedist_framework)
