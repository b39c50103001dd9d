// Contact switching: a switched-off contact carries exactly nothing and the
// rest is the optimum without it (checked against Ipopt on a stack without the
// contact); a ramp bounds each tick's change of the normal force; infeasible
// instances while a contact is off carry a certificate over the contacts left;
// terms whose contacts are all off drop out; bad switching input is refused
// with its place; nothing allocates while switching.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "forcedist/activity_series.hpp"
#include "forcedist/error.hpp"
#include "test_support.hpp"
#include "allocation_counter.hpp"  // after Eigen: it replaces malloc

using namespace forcedist;

namespace {

constexpr double kMass = 60, kGravity = 9.81;

std::string feetAnd(const std::string& hand, const std::string& extra_terms = "", const std::string& solver = "") {
  return "contacts:\n" + test::twoFeetContacts() + hand + R"(
objectives:
  - {type: ankle_effort}
)" + extra_terms + solver;
}

const std::string kHand =
    "  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, max_normal_force: 150, switchable: true}\n";
const std::string kHandTerm = "  - {type: force_norm, weight: 1.0e-3, contacts: [hand]}\n";

/// The weight of the robot with its centre of mass over (x, y), as a wrench about the origin.
Wrench leaning(double x, double y, double weight = kMass * kGravity) {
  Wrench w;
  w.force = Vector3d(0, 0, weight);
  w.moment = Vector3d(weight * y, -weight * x, 0);
  return w;
}

int contactIndex(const Program& program, const std::string& name) {
  for (size_t c = 0; c < program.contacts().size(); ++c)
    if (program.contacts()[c].name() == name) return static_cast<int>(c);
  return -1;
}

}  // namespace

TEST(ContactSwitching, AContactSwitchedOffCarriesNothingAndTheRestIsTheOptimumWithoutIt) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(feetAnd(kHand, kHandTerm), registries);
  Stack feet = test::stackFromYaml(feetAnd("", "", "solver: {type: ipopt}\n"), registries);  // independent reference
  ASSERT_TRUE(stack.switching);
  const int hand = contactIndex(*stack.program, "hand");
  Solution solution = makeSolution(*stack.program), reference = makeSolution(*feet.program);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> x(-0.04, 0.11), y(-0.07, 0.07), load(0.5, 1.5);
  int loaded_on = 0;
  for (int k = 0; k < 40; ++k) {
    const Wrench w = leaning(x(rng), y(rng), load(rng) * kMass * kGravity);
    const bool on = k % 2 == 1;
    stack.switching->setActive(hand, on);
    stack.program->setWrench(w);
    ASSERT_EQ(solveStackInstance(stack, 0.01 * k, solution), Status::optimal)
        << "k = " << k << " on " << on << " w " << w.force.transpose() << " " << w.moment.transpose() << ": " << solution.reason;
    EXPECT_LT(solution.wrench_residual, 1e-8);
    const ContactResult& h = solution.contacts[static_cast<size_t>(hand)];
    if (on) {
      EXPECT_EQ(h.phase, ContactPhase::on);
      loaded_on += h.normal_force > 1.0;
      continue;
    }
    EXPECT_EQ(h.phase, ContactPhase::off);
    EXPECT_EQ(h.force, Vector3d::Zero());  // exactly, not approximately
    EXPECT_EQ(h.point_forces[0], Vector3d::Zero());
    feet.program->setWrench(w);
    ASSERT_EQ(solveStackInstance(feet, 0.0, reference), Status::optimal) << reference.reason;
    EXPECT_NEAR(solution.objective, reference.objective, 1e-6 * std::max(1.0, reference.objective));
    EXPECT_NEAR(solution.contacts[0].normal_force + solution.contacts[1].normal_force, w.force.z(), 1e-6 * w.force.z());
  }
  EXPECT_GT(loaded_on, 15);  // on, the hand helps the ankles: the switching is not a no-op
}

TEST(ContactSwitching, ARampBoundsEachTicksChangeAndEndsInExactlyNothing) {
  for (const std::string limit : {"max_normal_force: 150, ", ""}) {  // F_ref: the bound, or the desired force
    SCOPED_TRACE(limit.empty() ? "ramp of the desired force" : "ramp of max_normal_force");
    Registries registries = test::builtinRegistries();
    Stack stack = test::stackFromYaml(
        feetAnd("  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, " + limit +
                    "ramp_time: 0.1, active: false}\n",
                kHandTerm),
        registries);
    const int hand = contactIndex(*stack.program, "hand");
    const Wrench w = leaning(0.09, 0.0);
    const double reference = limit.empty() ? w.force.norm() : 150.0;
    constexpr double dt = 1e-3, kMake = 0.2, kBreak = 0.6, kRamp = 0.1;
    const double step = reference * dt / kRamp;  // what the ramp lets the normal force move per tick
    Solution solution = makeSolution(*stack.program);
    stack.program->setWrench(w);
    double previous = 0, peak = 0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = k * dt;
      stack.switching->setActive(hand, t >= kMake - 1e-12 && t < kBreak - 1e-12);
      ASSERT_EQ(solveStackInstance(stack, t, solution), Status::optimal) << "t = " << t << ": " << solution.reason;
      ASSERT_LT(solution.wrench_residual, 1e-8);
      const ContactResult& h = solution.contacts[static_cast<size_t>(hand)];
      EXPECT_LE(h.normal_force, h.normal_force_limit + 1e-6 * reference) << "t = " << t;
      EXPECT_LE(std::abs(h.normal_force - previous), step * (1 + 1e-6) + 1e-6) << "t = " << t;
      if (t < kMake - 1e-12 || t > kBreak + kRamp + 1e-9) {
        EXPECT_EQ(h.force, Vector3d::Zero()) << "t = " << t;
        EXPECT_EQ(h.phase, ContactPhase::off) << "t = " << t;
      }
      if (std::abs(t - (kMake + kRamp / 2)) < 1e-9) {  // α grows by dt / ramp_time from the tick it is made
        EXPECT_EQ(h.phase, ContactPhase::ramping);
        EXPECT_NEAR(h.normal_force_limit, reference * (kRamp / 2 + dt) / kRamp, 1e-9 * reference);
      }
      previous = h.normal_force;
      peak = std::max(peak, previous);
    }
    EXPECT_GT(peak, 10 * step);  // the hand did take load between the make and the break
  }
}

TEST(ContactSwitching, AnInfeasibleWrenchWhileOffHasACertificateOverTheContactsLeft) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(feetAnd(kHand, kHandTerm), registries);
  const Program& program = *stack.program;
  const int hand = contactIndex(program, "hand");
  Solution solution = makeSolution(program);
  stack.program->setWrench(leaning(0.2, -0.05));  // the ZMP 6 cm beyond the toes
  stack.switching->setActive(hand, true);
  ASSERT_EQ(solveStackInstance(stack, 0.0, solution), Status::optimal) << solution.reason;
  EXPECT_GT(solution.contacts[static_cast<size_t>(hand)].normal_force, 1.0);
  stack.switching->setActive(hand, false);
  ASSERT_EQ(solveStackInstance(stack, 0.001, solution), Status::infeasible);
  ASSERT_TRUE(solution.has_certificate);
  // y proves it when yᵀw < 0 and every foot force's column, Aⱼᵀ y, lies in the
  // dual cone (then yᵀA f ≥ 0 for every admissible f): read off the stack
  // program's own wrench map, in its moment convention.
  const Vector6d& y = solution.certificate;
  EXPECT_LT(y.dot(program.wrenchTarget()), 0);
  for (const ForceBlock& f : program.forces()) {
    if (f.contact == hand) continue;
    const Vector3d a = program.wrenchMap().middleCols<3>(f.offset).transpose() * y;
    EXPECT_LE(f.friction * a.head<2>().norm(), a.z() + 1e-9 * y.norm()) << "force at column " << f.offset;
  }
  EXPECT_EQ(solution.contacts[static_cast<size_t>(hand)].force, Vector3d::Zero());
}

TEST(ContactSwitching, TermsWhoseContactsAreAllOffDropOutAndSingleSupportSolves) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: left_foot, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7,
     effort_point: [0, 0, 0.08], switchable: true}
  - {name: right_foot, type: polygon, position: [0, -0.1, 0], rectangle: [0.22, 0.12], friction: 0.7,
     effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort}
  - {type: cop_margin, weight: 0.01, contacts: [left_foot]}
  - {type: force_norm, weight: 1.0e-4}
)",
                                    registries);
  ASSERT_TRUE(stack.switching);
  EXPECT_EQ(stack.switching->numVariants(), 2);
  Solution solution = makeSolution(*stack.program);
  stack.switching->setActive(0, false);
  stack.program->setWrench(leaning(0.02, -0.09));  // over the right foot
  ASSERT_EQ(solveStackInstance(stack, 0.0, solution), Status::optimal) << solution.reason;
  EXPECT_EQ(solution.contacts[0].force, Vector3d::Zero());
  EXPECT_NEAR(solution.contacts[1].normal_force, kMass * kGravity, 1e-6 * kMass * kGravity);
  EXPECT_NEAR(solution.contacts[1].cop.y(), 0.01, 1e-6);  // single support: the CoP is the ZMP
  EXPECT_GT(solution.contacts[1].cop_margin, 0.0);
  stack.switching->setActive(0, true);
  ASSERT_EQ(solveStackInstance(stack, 0.001, solution), Status::optimal) << solution.reason;
  EXPECT_GT(solution.contacts[0].normal_force, 1.0);
}

TEST(ContactSwitching, EveryContactOffIsInvalidInputAndTheNextInstanceIsSolved) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: a, type: point, position: [0, 0.1, 0], friction: 0.7, switchable: true}
  - {name: b, type: point, position: [0, -0.1, 0], friction: 0.7, switchable: true}
objectives:
  - {type: force_norm}
)",
                                    registries);
  Solution solution = makeSolution(*stack.program);
  stack.program->setWrench(leaning(0, 0));
  stack.switching->setActive(0, false);
  stack.switching->setActive(1, false);
  EXPECT_EQ(solveStackInstance(stack, 0.0, solution), Status::invalid_input);
  EXPECT_NE(std::string(solution.reason).find("every contact is switched off"), std::string::npos);
  stack.switching->setActive(1, true);
  stack.program->setWrench(leaning(0, -0.1));  // over b, the one contact left
  ASSERT_EQ(solveStackInstance(stack, 0.001, solution), Status::optimal) << solution.reason;
  EXPECT_NEAR(solution.contacts[1].normal_force, kMass * kGravity, 1e-6 * kMass * kGravity);
  EXPECT_EQ(solution.contacts[0].force, Vector3d::Zero());
}

TEST(ContactSwitching, BadSwitchingInputIsRefusedWithItsPlace) {
  Registries registries = test::builtinRegistries();
  auto error = [&](const std::string& yaml) { return test::stackErrorOf(yaml, registries); };
  EXPECT_NE(error(feetAnd("  - {name: hand, type: point, position: [0.3, 0, 0.9], friction: 0.5, active: false}\n"))
                .find("contacts[2] (hand).active: a contact that starts inactive must be switchable"),
            std::string::npos);
  EXPECT_NE(error(feetAnd("  - {name: hand, type: point, position: [0.3, 0, 0.9], friction: 0.5, ramp_time: -1}\n"))
                .find("contacts[2] (hand).ramp_time"),
            std::string::npos);
  std::string many = "contacts:\n";
  for (int c = 0; c < 6; ++c)
    many += "  - {name: c" + std::to_string(c) + ", type: point, position: [" + std::to_string(0.1 * c) +
            ", 0, 0], friction: 0.7, ramp_time: 0.1}\n";
  many += "objectives:\n  - {type: force_norm}\n";
  EXPECT_NE(error(many).find("need more than 256 programs"), std::string::npos) << error(many);

  Stack stack = test::stackFromYaml(feetAnd(kHand, kHandTerm), registries);
  auto columns = [&](const std::string& csv) {
    try {
      return std::to_string(parseActivitySeries(csv, "s.csv", *stack.program).size()) + " rows";
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(columns("t,fx,fy,fz,nx,ny,nz\n0,0,0,1,0,0,0\n"), "0 rows");  // no column: nothing to switch
  EXPECT_NE(columns("t,left_foot.active\n0,1\n").find("s.csv:1: column 'left_foot.active': contact 'left_foot' is not switchable"),
            std::string::npos);
  EXPECT_NE(columns("t,elbow.active\n0,1\n").find("the stack has no contact 'elbow'; contacts are: left_foot, right_foot, hand"),
            std::string::npos);
  const std::vector<ActivityRow> rows = parseActivitySeries("t,hand.active\n0,1\n# c\n0.1,yes\n0.2,false\n0.3\n", "s.csv", *stack.program);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].active[2], 1);
  EXPECT_EQ(rows[0].active[0], -1);
  EXPECT_NE(rows[1].error.find("line 4: 'yes' is not 1, 0, true or false (column 'hand.active')"), std::string::npos);
  EXPECT_TRUE(rows[2].error.empty());
  EXPECT_EQ(rows[2].active[2], 0);
  EXPECT_NE(rows[3].error.find("line 6: missing value for 'hand.active'"), std::string::npos);
}

TEST(ContactSwitching, SwitchingAndRampingAllocateNothing) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(
      feetAnd("  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, ramp_time: 0.05}\n",
              kHandTerm),
      registries);
  const int hand = contactIndex(*stack.program, "hand");
  Solution solution = makeSolution(*stack.program);
  for (int warm = 0; warm < 2; ++warm) {  // every combination seen once (first solves may size caches)
    stack.switching->restart();
    for (int k = 0; k < 300; ++k) {
      stack.switching->setActive(hand, (k / 60) % 2 == 0);
      stack.program->setWrench(leaning(0.05 + 0.04 * std::sin(0.05 * k), 0.02 * std::cos(0.03 * k)));
      counting = warm == 1;
      const Status status = solveStackInstance(stack, 1e-3 * k, solution);
      counting = false;
      ASSERT_EQ(status, Status::optimal) << "k = " << k << ": " << solution.reason;
    }
  }
  EXPECT_EQ(allocations.load(), 0);
}

TEST(ContactSwitching, AManagedContactCarriesExactlyTheImposedForceAndTheRestBalancesTheWrench) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(
      feetAnd("  - {name: hand, type: point, position: [0.35, -0.25, 0.9], rpy: [0, 0, 0.3], friction: 0.5, managed: true}\n"),
      registries);
  ASSERT_TRUE(stack.switching);
  const int hand = contactIndex(*stack.program, "hand");
  Solution solution = makeSolution(*stack.program);
  const Wrench w = leaning(0.05, 0.0);
  stack.program->setWrench(w);
  for (const Vector3d& imposed : {Vector3d(0, 0, 50), Vector3d(10, -5, 80), Vector3d(0, 0, -20) /* pulling */}) {
    ASSERT_TRUE(stack.switching->setImposedForce(hand, imposed));
    ASSERT_EQ(solveStackInstance(stack, 0, solution), Status::optimal) << solution.reason;
    EXPECT_EQ(solution.contacts[static_cast<size_t>(hand)].force, imposed);  // exactly, in its own frame
    EXPECT_EQ(solution.contacts[static_cast<size_t>(hand)].phase, ContactPhase::managed);
    EXPECT_LT(solution.wrench_residual, 1e-8);  // feet plus the imposed force balance the wrench
    const Vector3d world = stack.program->pose(hand).rotation * imposed;
    EXPECT_NEAR(solution.contacts[0].normal_force + solution.contacts[1].normal_force, w.force.z() - world.z(),
                1e-6 * w.force.z());
  }
  EXPECT_FALSE(stack.switching->setImposedForce(0, Vector3d(0, 0, 1)));  // a foot is not managed

  // A series' columns: NAME.fx, NAME.fy, NAME.fz; all three or none.
  const std::vector<ActivityRow> rows =
      parseActivitySeries("t,hand.fx,hand.fy,hand.fz,left_foot.fx\n0,1,2,3,9\n0.1,1,2,nan,9\n", "s.csv", *stack.program);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].imposed[static_cast<size_t>(hand)], Vector3d(1, 2, 3));
  EXPECT_FALSE(rows[0].imposed[0].allFinite());  // a foot's .fx column is not an input
  EXPECT_NE(rows[1].error.find("'nan' is not a finite number (column 'hand.fz')"), std::string::npos);
  EXPECT_THROW(parseActivitySeries("t,hand.fx,hand.fy\n0,1,2\n", "s.csv", *stack.program), ConfigError);

  auto error = [&](const std::string& contact) { return test::stackErrorOf(feetAnd(contact), registries); };
  EXPECT_NE(error("  - {name: pad, type: polygon, position: [0.3, 0, 0.9], rectangle: [0.1, 0.1], friction: 0.5, managed: true}\n")
                .find("contacts[2] (pad).managed: only a point-like contact (one force, no other variables) can be managed"),
            std::string::npos);
  EXPECT_NE(error("  - {name: hand, type: point, position: [0.3, 0, 0.9], friction: 0.5, managed: true, ramp_time: 0.1}\n")
                .find("a managed contact is not switchable"),
            std::string::npos);
}
