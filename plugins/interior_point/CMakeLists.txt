# The real-time solver: our own interior-point method (Eigen only), in the
# parts interior_point.hpp lists.
forcedist_layer_library(forcedist_interior_point interior_point
  SOURCES interior_point_solver.cpp setup.cpp objective_model.cpp residuals.cpp newton_system.cpp step.cpp
          starting_points.cpp iteration.cpp infeasibility.cpp polish.cpp block_kkt.cpp
  PUBLIC_LINK forcedist_framework)
