# The DART robot plugin (Debian: libdart-utils-urdf-dev, libdart-collision-ode-dev):
# the only library of forcedist that includes DART.
forcedist_layer_library(forcedist_dart_robot dart_robot
  SOURCES dart_robot.cpp urdf_check.cpp
  PUBLIC_LINK forcedist_framework
  PRIVATE_LINK dart dart-utils-urdf PkgConfig::TINYXML2)
