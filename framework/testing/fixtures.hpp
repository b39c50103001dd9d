#pragma once
// The kit's fixtures: contacts built from each contact plugin at poses of
// its own, a quadratic objective over forces only, random admissible points.
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "forcedist/program.hpp"
#include "forcedist/registry.hpp"

namespace forcedist::conformance {

/// Two contacts of one plugin's kind (feet-like: apart, tilted, with effort
/// points), or nullopt with why_not when the plugin cannot be built from its
/// defaults (a `rectangle` parameter is given a foot's size).
std::optional<std::vector<ContactModel>> contactPair(const ContactPlugin& plugin, std::string& why_not);

/// Every contact plugin's pair that can be built, named "two <plugin> contacts"
/// (a plugin that cannot be built is left out: its own report says why).
struct ContactFixture {
  std::string name;
  std::vector<ContactModel> contacts;
};
std::vector<ContactFixture> contactFixtures(const Registries& registries);

/// Σ ||f||² over every force of every contact (extras untouched): the kit's
/// objective for solvers, independent of the term plugins.
TermItem forceNormItem();

/// A robot for terms that need one (needsRobot()): a floating base and
/// kFixtureJoints joints with effort limits (one of them unlimited), whose
/// state the kit never sets: what such a term reads is the program's
/// RobotInstance, which setFixtureInstance fills.
constexpr int kFixtureJoints = 5;
std::shared_ptr<Robot> fixtureRobot();
/// A random robot instance for `program` (built with fixtureRobot()): τ̃ and
/// each contact's Jacobian drawn, then Program::instanceChanged().
void setFixtureInstance(Program& program, std::mt19937& rng);

/// A random point of `program` that its contacts admit: forces inside their
/// cones (shear ≤ 0.8 μ fz, fz in [10, 300] N), extras at their start values.
VectorXd admissiblePoint(const Program& program, std::mt19937& rng);

/// A random point to evaluate a term at: normal forces positive, lengths
/// (a CoP) near their start values, the rest anywhere.
VectorXd evaluationPoint(const Program& program, std::mt19937& rng);

}  // namespace forcedist::conformance
