// When the wrench cannot be met: wrench_tracking makes it a soft target (both
// solvers agree on the optimum); each infeasibility policy returns its
// documented answer beside the certificate, and least_violation's is the true
// minimiser of the unmet wrench (checked against Ipopt on the soft program);
// the policies allocate nothing; bad policy settings are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "forcedist/error.hpp"
#include "test_support.hpp"
#include "allocation_counter.hpp"  // after Eigen: it replaces malloc

using namespace forcedist;

namespace {

constexpr double kWeight = 60 * 9.81;

std::string feet(const std::string& tail, const std::string& objectives = "  - {type: ankle_effort}\n",
                 const std::string& more_contacts = "") {
  return "contacts:\n" + test::twoFeetContacts() + more_contacts + "objectives:\n" + objectives + tail;
}

/// The weight with the centre of mass over (x, y), plus a horizontal push.
Wrench standing(double x, double y, double push = 0) {
  Wrench w;
  w.force = Vector3d(push, 0, kWeight);
  w.moment = Vector3d(kWeight * y, -kWeight * x, 0);
  return w;
}

double weightedNorm2(const Vector6d& unmet, double force_weight, double moment_weight) {
  return force_weight * unmet.head<3>().squaredNorm() + moment_weight * unmet.tail<3>().squaredNorm();
}

/// Every vertex force inside its exact cone (to rounding).
void expectAdmissible(const Program& program, const std::vector<ContactResult>& contacts) {
  for (size_t c = 0; c < contacts.size(); ++c)
    for (const Vector3d& f : contacts[c].point_forces) {
      EXPECT_GE(f.z(), -1e-9 * kWeight);
      EXPECT_LE(f.head<2>().norm(), program.contacts()[c].friction() * f.z() + 1e-7 * kWeight);
    }
}

const Wrench kBeyondTheToes = standing(0.2, -0.03), kBeyondFriction = standing(0.03, 0.0, 0.9 * kWeight);

}  // namespace

TEST(WrenchTracking, TheSoftWrenchIsMetWhenItCanBeAndBothSolversAgreeWhenItCannot) {
  Registries registries = test::builtinRegistries();
  const std::string terms = "  - {type: ankle_effort, weight: 1.0e-4}\n  - {type: wrench_tracking, force_weight: 2, moment_weight: 5}\n";
  Stack ip = test::stackFromYaml(feet("", terms), registries);
  Stack ipopt = test::stackFromYaml(feet("solver: {type: ipopt}\n", terms), registries);
  ASSERT_TRUE(ip.program->hasWrenchSlack());
  Solution a = makeSolution(*ip.program), b = makeSolution(*ipopt.program);
  for (const Wrench& w : {standing(0.03, 0.02), kBeyondTheToes, kBeyondFriction}) {
    ip.program->setWrench(w);
    ipopt.program->setWrench(w);
    ASSERT_EQ(solveStackInstance(ip, 0, a), Status::optimal) << a.reason;  // never infeasible: the wrench is soft
    ASSERT_EQ(solveStackInstance(ipopt, 0, b), Status::optimal) << b.reason;
    EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, b.objective));
    expectAdmissible(*ip.program, a.contacts);
    // unmet_wrench is what the contacts leave: their wrench plus it is the desired one.
    Vector6d produced = Vector6d::Zero();
    for (size_t c = 0; c < a.contacts.size(); ++c) {
      const Pose& pose = ip.program->pose(static_cast<int>(c));
      const Vector3d f = pose.rotation * a.contacts[c].force;
      produced.head<3>() += f;
      produced.tail<3>() += pose.rotation * a.contacts[c].moment + (pose.position - w.reference_point).cross(f);
    }
    Vector6d desired;
    desired << w.force, w.moment;
    EXPECT_LT((produced + a.unmet_wrench - desired).cwiseAbs().maxCoeff(), 1e-7 * kWeight);
  }
  ip.program->setWrench(standing(0.03, 0.02));
  ASSERT_EQ(solveStackInstance(ip, 0, a), Status::optimal);
  EXPECT_LT(a.unmet_wrench.norm(), 1e-2);  // feasible: only the tiny ankle term pulls it off
  ip.program->setWrench(kBeyondTheToes);
  ASSERT_EQ(solveStackInstance(ip, 0, a), Status::optimal);
  EXPECT_GT(std::abs(a.unmet_wrench[4]), 10.0);  // the pitch moment the feet cannot make
}

TEST(InfeasibilityPolicy, LeastViolationIsTheTrueMinimiserOfTheUnmetWrench) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(feet("infeasibility: {policy: least_violation, force_weight: 1, moment_weight: 4}\n"),
                                    registries);
  // Independent: Ipopt on the soft program with nothing but the unmet wrench.
  Stack direct = test::stackFromYaml(
      feet("solver: {type: ipopt}\n", "  - {type: wrench_tracking, force_weight: 1, moment_weight: 4}\n"), registries);
  Solution s = makeSolution(*stack.program), d = makeSolution(*direct.program);
  for (const Wrench& w : {kBeyondTheToes, kBeyondFriction, standing(0.05, 0.3)}) {
    stack.program->setWrench(w);
    direct.program->setWrench(w);
    ASSERT_EQ(solveStackInstance(stack, 0, s), Status::infeasible);
    EXPECT_TRUE(s.has_certificate);  // the status and its proof stay
    ASSERT_STREQ(s.fallback.policy, "least_violation");
    ASSERT_EQ(solveStackInstance(direct, 0, d), Status::optimal) << d.reason;
    const double found = weightedNorm2(s.fallback.unmet_wrench, 1, 4), best = d.objective;
    EXPECT_GT(best, 1.0);  // really infeasible
    EXPECT_LE(found, best * (1 + 1e-5) + 1e-6);
    EXPECT_GE(found, best * (1 - 1e-5) - 1e-6);
    expectAdmissible(*stack.program, s.fallback.contacts);
  }
  stack.program->setWrench(standing(0.03, 0.0));
  ASSERT_EQ(solveStackInstance(stack, 0, s), Status::optimal);
  EXPECT_STREQ(s.fallback.policy, "");  // a feasible instance has no fallback
}

TEST(InfeasibilityPolicy, HoldLastGivesTheLastFeasibleAnswerAndFailGivesNone) {
  Registries registries = test::builtinRegistries();
  Stack hold = test::stackFromYaml(feet("infeasibility: {policy: hold_last}\n"), registries);
  Stack plain = test::stackFromYaml(feet(""), registries);
  Solution s = makeSolution(*hold.program), p = makeSolution(*plain.program);
  hold.program->setWrench(kBeyondTheToes);
  ASSERT_EQ(solveStackInstance(hold, 0, s), Status::infeasible);
  EXPECT_STREQ(s.fallback.policy, "");  // nothing held yet
  const Wrench last = standing(0.06, 0.01);
  hold.program->setWrench(last);
  ASSERT_EQ(solveStackInstance(hold, 1, s), Status::optimal);
  const std::vector<ContactResult> held = s.contacts;
  for (const Wrench& w : {kBeyondTheToes, kBeyondFriction}) {
    hold.program->setWrench(w);
    ASSERT_EQ(solveStackInstance(hold, 2, s), Status::infeasible);
    EXPECT_TRUE(s.has_certificate);
    ASSERT_STREQ(s.fallback.policy, "hold_last");
    for (size_t c = 0; c < held.size(); ++c) EXPECT_EQ(s.fallback.contacts[c].force, held[c].force);
    // Its unmet wrench is against this instance: the difference of the two wrenches.
    Vector6d expected;
    expected << w.force - last.force, w.moment - last.moment;
    EXPECT_LT((s.fallback.unmet_wrench - expected).cwiseAbs().maxCoeff(), 1e-6 * kWeight);
  }
  plain.program->setWrench(kBeyondTheToes);
  ASSERT_EQ(solveStackInstance(plain, 0, p), Status::infeasible);
  EXPECT_STREQ(p.fallback.policy, "");  // fail, the default
}

TEST(InfeasibilityPolicy, LeastViolationFollowsContactSwitching) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(
      feet("infeasibility: {policy: least_violation}\n",
           "  - {type: ankle_effort}\n  - {type: force_norm, weight: 1.0e-3, contacts: [hand]}\n",
           "  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, switchable: true}\n"),
      registries);
  ASSERT_TRUE(stack.switching);
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(kBeyondTheToes);
  stack.switching->setActive(2, false);
  ASSERT_EQ(solveStackInstance(stack, 0, s), Status::infeasible);
  ASSERT_STREQ(s.fallback.policy, "least_violation");
  EXPECT_EQ(s.fallback.contacts[2].force, Vector3d::Zero());  // the hand is off for the fallback too
  EXPECT_GT(s.fallback.unmet_wrench.norm(), 1.0);
  stack.switching->setActive(2, true);
  ASSERT_EQ(solveStackInstance(stack, 0.001, s), Status::optimal) << s.reason;  // the hand reaches the table
}

TEST(InfeasibilityPolicy, PoliciesAllocateNothing) {
  Registries registries = test::builtinRegistries();
  for (const char* policy : {"hold_last", "least_violation"}) {
    SCOPED_TRACE(policy);
    Stack stack = test::stackFromYaml(feet(std::string("infeasibility: {policy: ") + policy + "}\n"), registries);
    Solution s = makeSolution(*stack.program);
    for (int round = 0; round < 2; ++round) {
      for (int k = 0; k < 40; ++k) {
        stack.program->setWrench(k % 3 == 0 ? kBeyondTheToes : k % 3 == 1 ? kBeyondFriction : standing(0.03, 0.01 * (k % 5)));
        counting = round == 1;
        solveStackInstance(stack, 0.001 * k, s);
        counting = false;
      }
    }
    EXPECT_EQ(allocations.exchange(0), 0);
  }
}

TEST(InfeasibilityPolicy, BadSettingsAreRefusedWithTheirPlace) {
  Registries registries = test::builtinRegistries();
  auto error = [&](const std::string& tail) { return test::stackErrorOf(feet(tail), registries); };
  EXPECT_NE(error("infeasibility: {policy: nearest}\n").find("infeasibility.policy: expected fail, hold_last or least_violation"),
            std::string::npos);
  EXPECT_NE(error("infeasibility: {policy: least_violation, force_weight: 0}\n").find("infeasibility.force_weight"),
            std::string::npos);
  EXPECT_NE(error("infeasibility: {policy: hold_last, tolerance: 1}\n").find("infeasibility.tolerance: unknown key"),
            std::string::npos);
  EXPECT_NE(error("infeasibility: least_violation\n").find("infeasibility: expected a map"), std::string::npos);
}
