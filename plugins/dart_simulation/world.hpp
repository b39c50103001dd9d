#pragma once
// The scenario's DART world: the ground, its boxes, and the robot standing
// with every contact frame where the scenario starts it.
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include "forcedist/simulation/scenario.hpp"

namespace forcedist::simulation {

struct SimulationWorld {
  dart::simulation::WorldPtr world;
  dart::dynamics::SkeletonPtr robot;  ///< the simulated copy of the stack's robot
};

/// Builds the world and places the robot by inverse kinematics (the root and
/// every joint free, the posture as regularisation). Throws ConfigError when the
/// contacts' start poses cannot all be reached.
SimulationWorld buildWorld(const Scenario& scenario);

}  // namespace forcedist::simulation
