# Objective-term plugins. They know only the framework.
forcedist_layer_library(forcedist_objectives objectives
  SOURCES builtins.cpp ankle_effort.cpp cop_margin.cpp force_norm.cpp joint_torque.cpp wrench_tracking.cpp cop_tracking.cpp force_rate.cpp
  PUBLIC_LINK forcedist_framework)
