// The active-set polish both solvers end with (forcedist/active_set_polish.hpp,
// and forcedist/polish.hpp's driver from a primal point), on its own: exact
// KKT points from the right guess in both multiplier forms, wrong guesses
// contradicted, a guess that leaves the wrench no solution given up, no
// allocation after setup, and loosely solved answers taken to exact ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "forcedist/active_set_polish.hpp"
#include "forcedist/certificates.hpp"
#include "forcedist/polish.hpp"
#include "test_support.hpp"

#include "allocation_counter.hpp"  // (last: it replaces malloc and operator new)

using namespace forcedist;

namespace {

const std::string kTwoFeet =
    "contacts:\n"
    "  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}\n"
    "  - {name: right, type: polygon, position: [0.05, -0.12, 0.02], rpy: [0, -0.1, 0.2], rectangle: [0.22, 0.12], "
    "friction: 0.7, effort_point: [0, 0, 0.08]}\n"
    "objectives: [{type: ankle_effort}, {type: force_norm, weight: 1.0e-3}]\n";

/// A wrench whose optimum has vertex forces on their cones' surfaces and at
/// their apexes: strong shear, the ZMP near the left foot's toe edge.
Wrench demandingWrench() {
  Wrench w;
  w.force = Vector3d(200, 60, 600);
  w.reference_point = Vector3d(0.09, 0.08, 0);
  return w;
}

struct Solved {
  Stack stack;
  Solution tight, loose;
  ActiveSetGuess guess;  ///< the tight answer's active set
};

/// Newton's method itself, with steps enough from a start 1e-3 away.
PolishSettings newtonSettings() {
  PolishSettings settings;
  settings.newton_steps = 20;
  settings.chord_refactor = 0;
  return settings;
}

/// The two-foot program at `w`, solved tightly and loosely (tolerance 1e-3)
/// by interior_point, and the tight answer's active set.
Solved solveBoth(Registries& registries, const Wrench& w) {
  Solved s{test::stackFromYaml(kTwoFeet + "solver: {type: interior_point, warm_start: false}\n", registries), {}, {}, {}};
  Stack loose = test::stackFromYaml(
      kTwoFeet + "solver: {type: interior_point, tolerance: 1.0e-3, certify_tolerance: 1.0e-3, warm_start: false}\n",
      registries);
  s.stack.program->setWrench(w);
  loose.program->setWrench(w);
  s.tight = makeSolution(*s.stack.program);
  s.loose = makeSolution(*loose.program);
  EXPECT_EQ(solveInstance(*s.stack.program, *s.stack.solver, s.tight), Status::optimal);
  EXPECT_EQ(solveInstance(*loose.program, *loose.solver, s.loose), Status::optimal);
  guessActiveSet(*s.stack.program, s.tight.x, 1e-6 * s.stack.program->forceScale(), s.guess);
  return s;
}

/// Newton's polish set up for `solved`'s program, started from its loose answer.
struct FromLoose {
  explicit FromLoose(const Solved& solved) {
    const Program& program = *solved.stack.program;
    polish.setup(program, 1000, newtonSettings());
    start.resize(program);
    out.resize(program);
    start.from(solved.loose);
    units = polish.suggestScale(start.x);
  }
  ActiveSetPolish polish;
  PolishPoint start, out;
  PolishScale units;
};

int count(const ActiveSetGuess& guess, ConeGuess kind) {
  return static_cast<int>(std::count(guess.force.begin(), guess.force.end(), kind));
}

}  // namespace

TEST(ActiveSetPolish, TheRightGuessGivesAnExactKktPointInBothMultiplierForms) {
  Registries registries = test::builtinRegistries();
  Solved solved = solveBoth(registries, demandingWrench());
  const Program& program = *solved.stack.program;
  ActiveSetGuess& guess = solved.guess;
  ASSERT_GT(count(guess, ConeGuess::on_surface), 0);  // the case is a real test of the surface rows
  for (SurfaceMultiplier form : {SurfaceMultiplier::per_unit_normal, SurfaceMultiplier::per_force}) {
    SCOPED_TRACE(form == SurfaceMultiplier::per_force ? "per force" : "per unit normal");
    PolishSettings settings = newtonSettings();
    settings.surface_multiplier = form;
    ActiveSetPolish polish;
    polish.setup(program, 1000, settings);
    ASSERT_TRUE(polish.enabled());
    PolishPoint start, out;
    start.resize(program);
    out.resize(program);
    start.from(solved.loose);  // forces and multipliers 1e-3 from the answer
    ASSERT_TRUE(polish.solve(guess, start, polish.suggestScale(start.x), out));
    EXPECT_LE(polish.residual(), 1e-12);
    EXPECT_FALSE(polish.flipContradicted(guess, out)) << "the right guess was contradicted";
    Solution s = solved.tight;
    out.to(s);
    Program::Workspace ws = program.makeWorkspace();
    VectorXd scratch;
    const KktResiduals kkt = kktResiduals(program, s, ws, scratch);
    EXPECT_LE(kkt.max(), 1e-10) << "primal " << kkt.primal << " cone " << kkt.cone << " stationarity "
                                << kkt.stationarity << " dual " << kkt.dual_feasibility << " complementarity "
                                << kkt.complementarity;
    double objective = 0;
    ASSERT_TRUE(program.evalObjective(s.x, ws, objective, nullptr, nullptr));
    EXPECT_NEAR(objective, solved.tight.objective, 1e-9 * solved.tight.objective);
  }
}

TEST(ActiveSetPolish, AWrongGuessIsContradictedAndFlipped) {
  Registries registries = test::builtinRegistries();
  Solved solved = solveBoth(registries, demandingWrench());
  const Program& program = *solved.stack.program;
  const ActiveSetGuess& right = solved.guess;
  FromLoose from(solved);
  ActiveSetPolish& polish = from.polish;
  const PolishPoint& start = from.start;
  PolishPoint& out = from.out;
  const PolishScale units = from.units;
  // Each kind of wrong guess for one force: the result contradicts it, and
  // flipContradicted changes that force's guess.
  int tried = 0;
  for (int j = 0; j < program.numForces(); ++j) {
    for (ConeGuess wrong : {ConeGuess::free, ConeGuess::unloaded, ConeGuess::on_surface}) {
      if (wrong == right.force[j]) continue;
      // A free force put on its surface is not always contradicted: the
      // surface may pass through its optimum's neighbourhood. The other two are.
      if (right.force[j] == ConeGuess::free && wrong == ConeGuess::on_surface) continue;
      SCOPED_TRACE("force " + std::to_string(j) + " guessed " + std::to_string(static_cast<int>(wrong)));
      ActiveSetGuess guess = right;
      guess.force[j] = wrong;
      ASSERT_TRUE(polish.solve(guess, start, units, out));
      if (polish.residual() > 1e-9) continue;  // no KKT point for that guess: relaxWorst's case
      EXPECT_TRUE(polish.flipContradicted(guess, out));
      EXPECT_NE(guess.force[j], wrong);
      ++tried;
    }
  }
  EXPECT_GE(tried, program.numForces() / 2);  // most wrong guesses still have a KKT point to contradict
}

TEST(ActiveSetPolish, OneFlipAtATimeReachesTheRightGuess) {
  // flipContradicted(worst_only): each round changes exactly one guess, the
  // violated ones first, and the rounds end at the optimum's active set.
  Registries registries = test::builtinRegistries();
  Solved solved = solveBoth(registries, demandingWrench());
  const Program& program = *solved.stack.program;
  ActiveSetGuess guess = solved.guess;
  int wrong = 0;
  for (int j = 0; j < program.numForces() && wrong < 2; ++j)
    if (guess.force[j] != ConeGuess::free) {
      guess.force[j] = ConeGuess::free;  // its polished force leaves the cone (above or below the apex)
      ++wrong;
    }
  ASSERT_EQ(wrong, 2);
  FromLoose from(solved);
  ActiveSetPolish& polish = from.polish;
  const PolishPoint& start = from.start;
  PolishPoint& out = from.out;
  const PolishScale units = from.units;
  int rounds = 0;
  for (; rounds < 10; ++rounds) {
    ASSERT_TRUE(polish.solve(guess, start, units, out));
    ASSERT_LE(polish.residual(), 1e-9);
    const ActiveSetGuess before = guess;
    if (!polish.flipContradicted(guess, out, true)) break;
    int changed = 0;
    for (int j = 0; j < program.numForces(); ++j) changed += guess.force[j] != before.force[j] ? 1 : 0;
    EXPECT_EQ(changed, 1) << "round " << rounds;
  }
  EXPECT_GE(rounds, 2);  // at least one flip per wrong guess
  EXPECT_EQ(guess.force, solved.guess.force);
  Solution s = solved.tight;
  out.to(s);
  Program::Workspace ws = program.makeWorkspace();
  double objective = 0;
  ASSERT_TRUE(program.evalObjective(s.x, ws, objective, nullptr, nullptr));
  EXPECT_NEAR(objective, solved.tight.objective, 1e-9 * solved.tight.objective);
}

TEST(ActiveSetPolish, AGuessThatLeavesTheWrenchNoSolutionIsGivenUp) {
  // One point contact carries the whole wrench: guessed unloaded (as from
  // x = 0), the wrench rows cannot hold; relaxWorst frees the force and the
  // next solve is exact.
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(
      "contacts: [{name: hand, type: point, position: [0.2, 0, 1], friction: 0.5}]\n"
      "objectives: [{type: force_norm}]\nsolver: {type: interior_point}\n",
      registries);
  const Program& program = *stack.program;
  Wrench w;
  w.force = Vector3d(10, -5, 80);
  w.reference_point = Vector3d(0.2, 0, 1);
  stack.program->setWrench(w);
  ActiveSetPolish polish;
  polish.setup(program, 100);
  ActiveSetGuess guess;
  guess.reset(program);
  guess.force[0] = ConeGuess::unloaded;
  PolishPoint start, out;
  start.resize(program);
  out.resize(program);
  ASSERT_TRUE(polish.solve(guess, start, polish.suggestScale(start.x), out));
  EXPECT_GT(polish.residual(), 1e-3);
  ASSERT_TRUE(polish.relaxWorst(guess));
  EXPECT_EQ(guess.force[0], ConeGuess::free);
  ASSERT_TRUE(polish.solve(guess, start, polish.suggestScale(start.x), out));
  EXPECT_LE(polish.residual(), 1e-12);
  EXPECT_LT((out.x.head<3>() - w.force).norm(), 1e-9 * w.force.norm());
  EXPECT_FALSE(polish.relaxWorst(guess)) << "nothing is guessed any more";
}

TEST(ActiveSetPolish, DampedStepsThatStallStopEarly) {
  // The damped-Newton fallback on wrong guesses of the two-foot optimum (one
  // or two forces guessed otherwise): where its steps each leave more than
  // stall_ratio of the residual, stall_steps in a row, it stops instead of
  // spending a factorisation per step on a guess without a KKT point. Most
  // such guesses have none; a start far from one that creeps and then
  // converges is rare. The right guess is solved exactly as without the rule.
  Registries registries = test::builtinRegistries();
  Solved solved = solveBoth(registries, demandingWrench());
  const Program& program = *solved.stack.program;
  PolishPoint start, out, out_without;
  start.resize(program);
  out.resize(program);
  out_without.resize(program);
  start.from(solved.loose);
  ActiveSetPolish without, with;
  PolishSettings settings;
  settings.surface_multiplier = SurfaceMultiplier::per_force;  // as interior_point solves it
  settings.fallback_above = 1e-9;
  settings.stall_steps = 0;
  without.setup(program, 1000, settings);
  settings.stall_steps = PolishSettings{}.stall_steps;
  with.setup(program, 1000, settings);
  const PolishScale units = with.suggestScale(start.x);

  ASSERT_TRUE(without.solve(solved.guess, start, units, out_without));
  ASSERT_TRUE(with.solve(solved.guess, start, units, out));
  EXPECT_LE(with.residual(), 1e-12);
  EXPECT_EQ(with.factorizations(), without.factorizations());
  EXPECT_EQ(out.x, out_without.x);

  int guesses = 0, stopped = 0, converged_without = 0, converged_with = 0, lost = 0;
  int factorizations_without = 0, factorizations_with = 0;
  const ConeGuess kinds[] = {ConeGuess::free, ConeGuess::unloaded, ConeGuess::on_surface};
  for (int j = 0; j < program.numForces(); ++j)
    for (int i = j; i < program.numForces(); ++i)
      for (ConeGuess a : kinds)
        for (ConeGuess b : kinds) {
          ActiveSetGuess guess = solved.guess;
          guess.force[j] = a;
          guess.force[i] = b;
          if (guess.force == solved.guess.force) continue;
          ++guesses;
          const bool ok_without = without.solve(guess, start, units, out_without);
          const bool ok_with = with.solve(guess, start, units, out);
          ASSERT_EQ(ok_with, ok_without);
          factorizations_without += without.factorizations();
          factorizations_with += with.factorizations();
          EXPECT_LE(with.factorizations(), without.factorizations());
          const bool c_without = without.residual() <= 1e-9, c_with = with.residual() <= 1e-9;
          converged_without += c_without;
          converged_with += c_with;
          lost += c_without && !c_with;
          EXPECT_FALSE(c_with && !c_without);  // an early stop never converges where all the steps do not
          if (with.factorizations() < without.factorizations()) ++stopped;
          else EXPECT_EQ(out.x, out_without.x);  // the rule did not fire: the same steps
        }
  std::printf("%d wrong guesses: %d fallbacks stopped early; factorisations %d -> %d; converged %d -> %d\n", guesses,
              stopped, factorizations_without, factorizations_with, converged_without, converged_with);
  EXPECT_GT(stopped, guesses / 10);
  EXPECT_LT(factorizations_with, 0.85 * factorizations_without);
  EXPECT_LE(lost, std::max(1, converged_without / 20));

  // A caller's budget ends the steps where they would factor once more.
  ActiveSetGuess guess = solved.guess;
  guess.force[0] = guess.force[1] = ConeGuess::unloaded;
  for (int budget : {1, 3, 5}) {
    ASSERT_TRUE(without.solve(guess, start, units, out, true, budget));
    EXPECT_EQ(without.factorizations(), budget);
  }
}

TEST(ActiveSetPolish, SolvesAndFlipsAllocateNothingAfterSetup) {
  Registries registries = test::builtinRegistries();
  Solved solved = solveBoth(registries, demandingWrench());
  const Program& program = *solved.stack.program;
  ActiveSetPolish polish;
  polish.setup(program, 1000);
  ActiveSetGuess& guess = solved.guess;
  PolishPoint start, out;
  start.resize(program);
  out.resize(program);
  start.from(solved.loose);
  allocations = 0;
  counting = true;
  const PolishScale units = polish.suggestScale(start.x);
  bool solved_all = true;
  for (int round = 0; round < 3; ++round) {
    solved_all = polish.solve(guess, start, units, out) && solved_all;
    polish.flipContradicted(guess, out);
    polish.relaxWorst(guess);
  }
  guessActiveSet(program, start.x, 1e-6 * program.forceScale(), guess);
  counting = false;
  EXPECT_TRUE(solved_all);
  EXPECT_EQ(allocations.load(), 0);
}

// interior_point stopped early (tolerance 1e-3) leaves answers a long way
// from exact; the polish takes them to KKT points certificates.hpp accepts at
// 1e-9, with the objective of the tightly solved answer (to its tolerance).
TEST(Polish, TakesLooselySolvedAnswersToExactKktPoints) {
  Registries registries = test::builtinRegistries();
  const std::string contacts =
      "contacts:\n"
      "  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}\n"
      "  - {name: right, type: polygon, position: [0.05, -0.12, 0.02], rpy: [0, -0.1, 0.2], rectangle: [0.22, 0.12], "
      "friction: 0.7, effort_point: [0, 0, 0.08]}\n"
      "objectives: [{type: ankle_effort}, {type: force_norm, weight: 1.0e-3}]\n";
  Stack loose = test::stackFromYaml(
      contacts + "solver: {type: interior_point, tolerance: 1.0e-3, certify_tolerance: 1.0e-3, warm_start: false}\n",
      registries);
  Stack tight = test::stackFromYaml(contacts + "solver: {type: interior_point, warm_start: false}\n", registries);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Program::Workspace workspace = loose.program->makeWorkspace();
  VectorXd scratch;
  int polished = 0, loose_before = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Wrench w;
    w.force = Vector3d(60 * u(rng), 60 * u(rng), 500 + 200 * u(rng));
    w.reference_point = Vector3d(0.04 * u(rng), 0.08 * u(rng), 0);
    loose.program->setWrench(w);
    tight.program->setWrench(w);
    Solution s = makeSolution(*loose.program), reference = makeSolution(*tight.program);
    if (solveInstance(*loose.program, *loose.solver, s) != Status::optimal) continue;
    ASSERT_EQ(solveInstance(*tight.program, *tight.solver, reference), Status::optimal);
    if (kktResiduals(*loose.program, s, workspace, scratch).max() > 1e-6) ++loose_before;
    ASSERT_TRUE(polishSolution(*loose.program, s, loose.program->forceScale()));
    const KktResiduals kkt = kktResiduals(*loose.program, s, workspace, scratch);
    EXPECT_LE(kkt.max(), 1e-9) << "primal " << kkt.primal << " cone " << kkt.cone << " stationarity "
                               << kkt.stationarity << " dual " << kkt.dual_feasibility << " complementarity "
                               << kkt.complementarity;
    double objective = 0;  // (the polish replaces x and the duals; the objective is the caller's to evaluate)
    ASSERT_TRUE(loose.program->evalObjective(s.x, workspace, objective, nullptr, nullptr));
    // Within the tight solve's own tolerance, and never worse than it by more than rounding.
    EXPECT_NEAR(objective, reference.objective, 1e-7 * std::max(1.0, reference.objective));
    EXPECT_LE(objective, reference.objective + 1e-12 * std::max(1.0, reference.objective));
    ++polished;
  }
  EXPECT_GE(polished, 190);
  EXPECT_GE(loose_before, polished / 2);  // the polish had work to do
  RecordProperty("loose_before_polish", loose_before);
}
