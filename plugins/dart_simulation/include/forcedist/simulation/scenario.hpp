#pragma once
// A verification scenario (`forcedist simulate SCENARIO.yaml`): a robot stack,
// the world it stands in, where its contacts start, the motion to track, the
// tracker's gains and the pass criteria. docs/simulation.md has every field.
#include <map>
#include <string>
#include <vector>

#include "forcedist/stack.hpp"

namespace forcedist::simulation {

/// A fixed box of the world (the ground is one too): pose of its centre, size, friction.
struct WorldBox {
  std::string name;
  Pose pose;
  Vector3d size = Vector3d::Ones();  ///< m
  double friction = 1.0;             ///< Coulomb coefficient of its surface
};

/// A smooth offset: 0 before `start`, `offset` over [start + ramp, end − ramp], 0 after
/// `end`, with quintic ramps (continuous up to the acceleration).
struct Window {
  Vector3d offset = Vector3d::Zero();
  double start = 0, end = 0, ramp = 0;
  Vector3d at(double t) const;
};

/// A point of a link whose position the tracker moves by a sum of windows.
struct PointTarget {
  int link = -1;
  std::string link_name;
  Vector3d point = Vector3d::Zero();  ///< link frame, m
  std::vector<Window> windows;
};

/// One task of the tracker: q̈ that gives a = a_ref + kp e + kd ė, weighted.
struct Gains {
  double kp = 0, kd = 0, weight = 0;
};

struct TrackerSettings {
  Gains com{60, 16, 100};        ///< CoM position
  Gains posture{40, 13, 0.05};   ///< every joint toward its initial angle
  Gains points{80, 18, 1};       ///< the motion's link points (a hand that reaches)
  Gains orientation{60, 16, 1};  ///< `upright_link`'s orientation kept as it starts
  std::string upright_link;      ///< e.g. the torso; empty: none
  int upright = -1;
  /// Damping of the contacts' velocity in the contact constraint J_c q̈ = −J̇_c q̇ − kd v_c (1/s).
  double contact_kd = 40;
};

struct Criteria {
  double normal_force_rms = 0.03;  ///< fraction of body weight, per contact
  double cop_rms = 0.010;          ///< m, per polygon contact
  double slip = 0.001;             ///< m, tangential travel of any contact point
  double tilt_deg = 0.5;           ///< deg, of any contact frame from its start
  double min_height = 0.7;         ///< fraction of the root's initial height; below it the robot fell
  double effort = 1.0;             ///< fraction of each joint's URDF effort limit
  double com_tracking = 0.05;      ///< m, largest distance of the CoM from its reference
  double warmup = 0.1;             ///< s at the start left out of the RMS errors (contacts settle)
};

struct Scenario {
  std::string source;
  Stack stack;                     ///< a stack with `robot:`
  double duration = 10;            ///< s
  double step = 1e-3;              ///< s, simulation and control period
  double ground_friction = 1.0;
  std::vector<WorldBox> boxes;     ///< besides the ground (top face at z = 0)
  std::map<std::string, double> posture;  ///< initial joint angles (rad); unnamed joints start at 0
  std::vector<Pose> contact_start;        ///< per stack contact: where its frame starts (world)
  /// Where the CoM starts, horizontally (world x, y): `initial.com`, by default
  /// the mean of the contacts whose normal points up (the robot over its feet).
  Vector2d com_start = Vector2d::Zero();
  std::vector<Window> com;                ///< CoM offsets from where it starts
  std::vector<PointTarget> points;
  TrackerSettings tracker;
  Criteria criteria;
  double log_interval = 0.01;             ///< s between JSONL records
};

/// Loads a scenario and its stack. Every error is a ConfigError naming the
/// file, line and field.
Scenario loadScenario(const std::string& path, Registries& registries);

}  // namespace forcedist::simulation
