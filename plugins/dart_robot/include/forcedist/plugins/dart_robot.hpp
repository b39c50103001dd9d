#pragma once
// The DART robot plugin: a URDF with a floating base as a forcedist::Robot.
// This library is the only code of forcedist that includes DART.
#include <memory>

#include "forcedist/registry.hpp"
#include "forcedist/robot.hpp"

namespace dart::dynamics {
class Skeleton;
}

namespace forcedist::plugins {

/// Loads `spec.urdf` (throws ConfigError naming the file, line and element).
/// Mimic joints are taken as independent joints whose positions come from the
/// state; links without <inertial> weigh spec.default_link_mass.
std::shared_ptr<Robot> loadDartRobot(const RobotSpec& spec);

/// The skeleton behind a robot made by loadDartRobot (for the simulation),
/// or nullptr for any other robot.
std::shared_ptr<dart::dynamics::Skeleton> dartSkeletonOf(const Robot& robot);

RobotPlugin dartRobotPlugin();

}  // namespace forcedist::plugins
