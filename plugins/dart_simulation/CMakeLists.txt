# The DART verification simulation (`forcedist simulate`): with dart_robot, the
# only code of forcedist that includes DART.
forcedist_layer_library(forcedist_dart_simulation dart_simulation
  SOURCES scenario.cpp world.cpp tracker.cpp simulation.cpp normal_force_plot.cpp
  PUBLIC_LINK forcedist_framework
  PRIVATE_LINK forcedist_dart_robot dart dart-collision-ode yaml-cpp)
