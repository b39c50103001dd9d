// One battery of problems run over every registered solver plugin: certified
// optima on random feasible problems, the unique single-support answer,
// infeasibility with verified certificates, and bad input that does not break
// the next solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "forcedist/certificates.hpp"
#include "test_support.hpp"
// (after the Eigen headers: it defines posix_memalign, which mm_malloc.h declares)
#include "allocation_counter.hpp"

using namespace forcedist;

namespace {

struct Problem {
  std::unique_ptr<Program> program;
  std::unique_ptr<Solver> solver;
  VectorXd generating_x;  // an admissible point with the same wrench (feasible problems)
};

std::unique_ptr<Solver> buildSolver(Registries& registries, const std::string& name, const Program& program,
                                    double certify_tolerance = 0, int max_iterations = 0) {
  Params params = test::defaultParams(registries.solvers.get(name).params);
  if (certify_tolerance > 0) params.set("certify_tolerance", certify_tolerance);
  if (max_iterations > 0) params.set("max_iterations", max_iterations);
  auto solver = registries.solvers.get(name).build(params);
  solver->setup(program);
  return solver;
}

// 1–8 contacts mixing tilted polygons (3–6 vertices) and points at random
// poses, μ in [0.2, 1.2], optional normal-force bounds, random term weights;
// the wrench (1 N to 10 kN in total) comes from random admissible forces so
// the problem is feasible, and its reference point is random, up to 50 m away.
Problem randomProblem(std::mt19937& rng, Registries& registries, const std::string& solver,
                      bool with_margin = false, int max_contacts = 8) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const int n = 1 + static_cast<int>(max_contacts * unit(rng)) % max_contacts;
  struct Draft {
    ContactCommon common;
    std::vector<Vector3d> points;
    std::optional<ConvexPolygon> polygon;
  };
  std::vector<Draft> drafts;
  int num_forces = 0;
  for (int i = 0; i < n; ++i) {
    Draft d;
    d.common.name = "c" + std::to_string(i);
    d.common.pose = Pose::fromRpy(Vector3d(0.6 * u(rng), 0.6 * u(rng), M_PI * u(rng)),
                                  Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.3 * u(rng)));
    d.common.friction = 0.2 + unit(rng);
    d.common.effort_point = Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.05 + 0.05 * unit(rng));
    d.points = test::randomContactPoints(rng, 0.6, 4, 0.05, d.polygon);
    num_forces += static_cast<int>(d.points.size());
    drafts.push_back(std::move(d));
  }
  const double total = std::pow(10.0, 4.0 * unit(rng));  // 1 N to 10 kN
  std::vector<Vector3d> forces;
  for (Draft& d : drafts) {
    double fz = 0;
    for (size_t j = 0; j < d.points.size(); ++j) {
      forces.push_back(test::randomConeForce(rng, d.common.friction, 2.0 * total / num_forces));
      fz += forces.back().z();
    }
    if (unit(rng) < 0.25) d.common.min_normal_force = 0.5 * fz;
    if (unit(rng) < 0.25) d.common.max_normal_force = 1.5 * fz + 1e-3 * total;
  }
  std::vector<ContactModel> contacts;
  for (Draft& d : drafts)
    contacts.emplace_back(d.polygon ? "polygon" : "point", d.common, d.points, d.polygon);
  auto term = [&](const std::string& type, double weight) { return test::defaultTerm(registries, type, weight); };
  std::vector<TermItem> terms;
  terms.push_back(term("ankle_effort", 0.1 + unit(rng)));
  // force_norm makes the optimum unique; sometimes it is (almost) absent.
  terms.push_back(term("force_norm", unit(rng) < 0.2 ? 1e-9 : 1e-4 + 1e-2 * unit(rng)));
  // The CoP-margin penalties around the paper's figure-9 values, scaled to
  // this problem's load (ρ0 ≈ ρ1 × load per contact, r0 = r1/150 per newton
  // of a 500 N foot).
  const bool any_polygon = std::any_of(drafts.begin(), drafts.end(), [](const Draft& d) { return d.polygon.has_value(); });
  if (with_margin && any_polygon) {
    const TermPlugin& plugin = registries.objectives.get("cop_margin");
    Params params = test::defaultParams(plugin.params);
    const double load = total / n;
    const double r1 = 20 + 80 * unit(rng), rho1 = 1 + 19 * unit(rng);
    params.set("r1", r1);
    params.set("rho1", rho1);
    params.set("r0", r1 / 150 * 500 / load * (0.5 + unit(rng)));
    params.set("rho0", rho1 * load * (0.5 + unit(rng)));
    terms.push_back(TermItem{"cop_margin", "cop_margin", 0.1 + unit(rng), plugin.build(params)});
  }

  Problem p;
  p.program = std::make_unique<Program>(contacts, terms);
  p.generating_x = VectorXd::Zero(p.program->numVariables());
  for (int j = 0; j < p.program->numForces(); ++j) p.generating_x.segment<3>(3 * j) = forces[j];
  const Vector6d target = p.program->wrenchMap() * p.generating_x;
  Wrench w;
  w.force = target.head<3>();
  w.reference_point = p.program->momentPoint() + Vector3d(u(rng), u(rng), u(rng)) * (unit(rng) < 0.1 ? 50.0 : 1.0);
  w.moment = target.tail<3>() - w.reference_point.cross(w.force) + p.program->momentPoint().cross(w.force);
  p.program->setWrench(w);
  p.solver = buildSolver(registries, solver, *p.program);
  return p;
}

/// Makes p infeasible with a known certificate: a direction y whose margin is
/// finite, then w moved against y until the margin is `excess` > 0.
bool makeInfeasible(std::mt19937& rng, Problem& p) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const Program& program = *p.program;
  for (int attempt = 0; attempt < 50; ++attempt) {
    Vector6d y;
    for (int i = 0; i < 6; ++i) y[i] = u(rng);
    y.head<3>() *= 0.5;
    for (int c = 0; c < static_cast<int>(program.contacts().size()); ++c)
      y.head<3>() += program.pose(c).rotation.col(2) * unit(rng);  // mostly pushing into the contacts
    const double margin = infeasibilityMargin(program, y);
    if (!std::isfinite(margin)) continue;
    const Vector6d w0 = program.wrenchTarget();
    const double scale = std::max(1.0, w0.head<3>().norm());
    const double excess = scale * y.norm() * (1e-3 + 0.3 * unit(rng));
    const Vector6d w = w0 - y * ((excess - margin) / y.squaredNorm());
    Wrench wrench;
    wrench.force = w.head<3>();
    wrench.moment = w.tail<3>();
    wrench.reference_point = program.momentPoint();
    p.program->setWrench(wrench);
    return infeasibilityMargin(program, y) > 0;
  }
  return false;
}

Stack singleFoot(Registries& registries, const std::string& solver) {
  return test::stackFromYaml(R"(
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives: [{type: ankle_effort}]
solver: {type: )" + solver + "}\n", registries);
}

class SolverBattery : public ::testing::TestWithParam<std::string> {};

/// Margin problems a real-time solver is given (each compared with Ipopt's
/// answer), and infeasible problems the reference is given (its
/// infeasibility path retries): fewer under the sanitizers, where Ipopt runs
/// 15–25× slower.
#ifndef FORCEDIST_MARGIN_BATTERY_TRIALS
#define FORCEDIST_MARGIN_BATTERY_TRIALS 660
#endif
#ifndef FORCEDIST_REFERENCE_INFEASIBLE_PROBLEMS
#define FORCEDIST_REFERENCE_INFEASIBLE_PROBLEMS 60
#endif

// What each solver is held to: every `optimal` answer within the solver's
// certify_tolerance (interior_point 1e-7, ipopt 1e-6) on the certificates.hpp measures,
// and (interior_point) every one within 1e-8, which takes the active-set
// polish that ends an endgame stall (1990 of 2000 without it, 1998 with one
// set of guesses and the chord alone). The Ipopt reference honestly reports
// numerical_error on a few per cent of these problems, and its infeasibility
// path is slow (retries), so it runs fewer of those.
struct Limits {
  double kkt = 1e-7;
  double tight_fraction = 1.0;  ///< of the optimal answers, within 1e-8
  double min_optimal_fraction = 1.0;
  int infeasible_problems = 500;
};
// What a solver promises follows from its capabilities: a real-time solver
// certifies its answers tightly; a reference NLP solver, less so and slowly.
Limits limitsFor(const SolverCapabilities& c) {
  if (!c.real_time) return {1e-6, 0.0, 0.98, FORCEDIST_REFERENCE_INFEASIBLE_PROBLEMS};  // measured: 1996 of 2000 optimal, 60 of 60 certified
  return {};
}

/// The independent solver the batteries compare against (itself excepted).
constexpr const char* kReference = "ipopt";

SolverCapabilities capabilitiesOf(const Registries& registries, const std::string& name) {
  const auto& plugin = registries.solvers.get(name);
  return plugin.build(test::defaultParams(plugin.params))->capabilities();
}

// A solve with its heap allocations counted (allocation_counter.hpp) for the
// real-time solvers: the batteries reach paths the reaching motion does not
// (phase 1 and the restart after it, the polish's second guesses).
Status solveCounted(const Program& program, Solver& solver, Solution& s) {
  counting = solver.capabilities().real_time;
  const Status status = solveInstance(program, solver, s);
  counting = false;
  return status;
}

// What the default tolerance (1e-8, the wrench rows held to a tenth of it)
// promises Solution::wrench_residual: the solver measures the wrench rows
// relative to the larger of the load and the target's largest entry, moments
// in N·m per unit of force scale, where wrench_residual reads moments per
// lever (up to 1 / lever × the solver's figure when the lever is under 1 m).
double wrenchResidualLimit(const Program& program) {
  constexpr double kWrenchRows = 1e-9, kRounding = 1.01;
  const double rows = std::max(program.unitForce(), program.wrenchTarget().cwiseAbs().maxCoeff()) / program.forceScale();
  return kRounding * kWrenchRows * std::max(1.0, rows) * std::max(1.0, 1.0 / program.lever());
}

// Every inequality row (normal-force bounds, the terms' rows) holds at x, to 1e-9 of the load.
void expectInequalitiesHold(const Program& program, const VectorXd& x, double load) {
  for (const LinearRow& row : program.inequalities()) {
    double v = 0;
    for (size_t i = 0; i < row.indices.size(); ++i) v += row.coefficients[i] * x[row.indices[i]];
    EXPECT_LE(v - row.rhs, 1e-9 * load) << row.origin;
  }
}

Wrench zmpWrench(double fz, const Vector2d& zmp, const Vector2d& shear = Vector2d::Zero()) {
  Wrench w;
  w.force = Vector3d(shear.x(), shear.y(), fz);
  w.reference_point = Vector3d(zmp.x(), zmp.y(), 0);  // zero moment about the ZMP
  return w;
}

}  // namespace

// Paper §6 stacks: ankle effort + force norm + cop_margin with random rates
// and weights on random contacts (1–4: Ipopt, the reference, is slow here). Every answer is feasible, the
// auxiliaries are the minimum vertex / maximum edge forces, KKT holds, and the
// objective agrees with Ipopt's (certified at 1e-8).
TEST_P(SolverBattery, RandomMarginProblemsAreOptimalAndAgreeWithIpopt) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(1949);
  const std::string solver = GetParam();
  const Limits limits = limitsFor(capabilitiesOf(registries, solver));
  allocations = 0;
  const int trials = capabilitiesOf(registries, solver).real_time ? FORCEDIST_MARGIN_BATTERY_TRIALS : 60;
  int optimal = 0, compared = 0, with_margin = 0;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = randomProblem(rng, registries, solver, true, 4);
    if (p.program->terms().size() < 3) continue;  // no polygon drawn
    ++with_margin;
    Solution s = makeSolution(*p.program);
    const Status status = solveCounted(*p.program, *p.solver, s);
    if (status != Status::optimal) {
      // Never a wrong answer: a stall is reported as such (Ipopt's, here).
      EXPECT_NE(status, Status::infeasible);
      continue;
    }
    ++optimal;
    Program::Workspace ws = p.program->makeWorkspace();
    VectorXd scratch;
    const KktResiduals kkt = kktResiduals(*p.program, s, ws, scratch);
    EXPECT_LE(kkt.max(), limits.kkt) << "primal " << kkt.primal << " cone " << kkt.cone << " stationarity "
                                     << kkt.stationarity << " dual " << kkt.dual_feasibility
                                     << " complementarity " << kkt.complementarity;
    // The auxiliaries are what the paper defines (eq. 20, 21), to within the
    // tolerance: with f_min and F_max set to the smallest vertex force and the
    // largest edge force (feasible, and never worse), the objective improves
    // by less than 10× the solver's KKT limit, relative (1e-6 for
    // interior_point). (Where a penalty's slope is negligible an auxiliary
    // may sit anywhere below or above its bound.)
    const double load = std::max(1.0, p.program->wrenchTarget().head<3>().norm());
    const std::vector<std::string>& names = p.program->variableNames();
    VectorXd exact = s.x;
    for (size_t c = 0; c < p.program->contacts().size(); ++c) {
      const ContactModel& contact = p.program->contacts()[c];
      if (!contact.polygon()) continue;
      const auto f_min = std::find(names.begin(), names.end(), "cop_margin." + contact.name() + ".f_min");
      const auto F_max = std::find(names.begin(), names.end(), "cop_margin." + contact.name() + ".F_max");
      ASSERT_TRUE(f_min != names.end() && F_max != names.end());
      double low = 1e300, high = -1e300;
      const int m = contact.numForces(), offset = p.program->contactOffset(static_cast<int>(c));
      for (int j = 0; j < m; ++j) {
        low = std::min(low, s.x[offset + 3 * j + 2]);
        high = std::max(high, s.x[offset + 3 * j + 2] + s.x[offset + 3 * ((j + 1) % m) + 2]);
      }
      exact[f_min - names.begin()] = low;
      exact[F_max - names.begin()] = high;
    }
    double exact_objective = 0;
    ASSERT_TRUE(p.program->evalObjective(exact, ws, exact_objective, nullptr, nullptr));
    EXPECT_LE(s.objective - exact_objective, 10 * limits.kkt * std::max(1.0, std::abs(s.objective)));
    EXPECT_LE(s.wrench_residual, wrenchResidualLimit(*p.program));
    expectInequalitiesHold(*p.program, s.x, load);
    if (solver != kReference) {
      // (Ipopt crawls on some of these exponentials: capped, and skipped when uncertified.)
      auto reference = buildSolver(registries, kReference, *p.program, 1e-8, 300);
      Solution r = makeSolution(*p.program);
      if (solveInstance(*p.program, *reference, r) == Status::optimal) {
        // (1e-6: a non-quadratic stack stops at 5 × tolerance, and Ipopt is
        // less sure of itself on steep exponentials: up to 3.9e-7 measured.)
        EXPECT_NEAR(s.objective, r.objective, 1e-6 * std::max(1.0, std::abs(r.objective)));
        ++compared;
      }
    }
  }
  // Ipopt certifies fewer of these (it crawls on the steeper exponentials).
  // (interior_point: all 571; 566 when a restart after phase 1 began from the
  // cold start again, where three crawled out of iterations, and two cold
  // stalls were not retried from phase 1's forces.)
  EXPECT_GE(optimal, (capabilitiesOf(registries, solver).real_time ? 1.0 : 0.9) * with_margin);
  // Ipopt certifies enough of them to compare 500 of the default 660 trials
  // (fewer trials under the sanitizers: the same share).
  if (solver != kReference) {
    EXPECT_GE(compared, 500 * trials / 660);
  }
  RecordProperty("margin_problems", with_margin);
  RecordProperty("optimal", optimal);
  RecordProperty("compared", compared);
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside " << solver << "'s solves";
}

TEST_P(SolverBattery, RandomFeasibleProblemsAreOptimalAndAgreeWithIpopt) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(2024);
  const std::string solver = GetParam();
  const Limits limits = limitsFor(capabilitiesOf(registries, solver));
  allocations = 0;
  int optimal = 0, compared = 0, tight = 0;
  const int trials = 2000;
  for (int trial = 0; trial < trials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = randomProblem(rng, registries, solver);
    Solution s = makeSolution(*p.program);
    const Status status = solveCounted(*p.program, *p.solver, s);
    if (status != Status::optimal) {
      // Never a wrong answer: a failure is reported as such.
      EXPECT_NE(status, Status::infeasible);
      if (limits.min_optimal_fraction == 1.0) ADD_FAILURE() << toString(status) << ": " << s.reason;
      continue;
    }
    ++optimal;
    Program::Workspace ws = p.program->makeWorkspace();
    VectorXd scratch;
    const KktResiduals kkt = kktResiduals(*p.program, s, ws, scratch);
    tight += kkt.max() <= 1e-8;
    EXPECT_LE(kkt.max(), limits.kkt) << "primal " << kkt.primal << " cone " << kkt.cone << " stationarity "
                               << kkt.stationarity << " dual " << kkt.dual_feasibility << " complementarity "
                               << kkt.complementarity;
    EXPECT_LE(s.wrench_residual, wrenchResidualLimit(*p.program));
    const double load = std::max(1.0, p.program->wrenchTarget().head<3>().norm());
    for (const ForceBlock& f : p.program->forces()) {
      const Vector3d force = s.x.segment<3>(f.offset);
      EXPECT_LE(force.head<2>().norm() - f.friction * force.z(), 1e-9 * load);
    }
    expectInequalitiesHold(*p.program, s.x, load);
    // An independent solver's optimum (the reference Ipopt plugin).
    if (solver != kReference) {
      auto reference = buildSolver(registries, kReference, *p.program, 1e-8);
      Solution r = makeSolution(*p.program);
      if (solveInstance(*p.program, *reference, r) == Status::optimal) {
        // What the default tolerances promise: the objective within 1e-7 of
        // Ipopt's, relative (measured: 4.3e-8 at most, 2e-10 median, on 1961).
        EXPECT_NEAR(s.objective, r.objective, 1e-7 * std::max(1.0, std::abs(r.objective)));
        ++compared;
      }
    }
    // Independent of any solver: no admissible point on the segment to the
    // generating point does better.
    double best = 0;
    ASSERT_TRUE(p.program->evalObjective(s.x, ws, best, nullptr, nullptr));
    for (double t : {1e-3, 1e-2, 0.1, 0.5, 1.0}) {
      const VectorXd x = s.x + t * (p.generating_x - s.x);
      double value = 0;
      ASSERT_TRUE(p.program->evalObjective(x, ws, value, nullptr, nullptr));
      EXPECT_GE(value, best - 1e-8 * std::max(1.0, std::abs(best)));
    }
  }
  EXPECT_GE(optimal, limits.min_optimal_fraction * trials);
  EXPECT_GE(tight, limits.tight_fraction * optimal);
  RecordProperty("optimal", optimal);
  RecordProperty("kkt_within_1e-8", tight);
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside " << solver << "'s solves";
  // Ipopt certified at 1e-8 on nearly every problem, so the comparison is real.
  if (solver != kReference) {
    EXPECT_GE(compared, trials * 95 / 100);
  }
}

TEST_P(SolverBattery, RandomInfeasibleProblemsComeWithAVerifiedCertificate) {
  Registries registries = test::builtinRegistries();
  std::mt19937 rng(99);
  const std::string solver = GetParam();
  const Limits limits = limitsFor(capabilitiesOf(registries, solver));
  allocations = 0;
  int certified = 0, made = 0;
  for (int trial = 0; made < limits.infeasible_problems; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p = randomProblem(rng, registries, solver);
    if (!makeInfeasible(rng, p)) continue;
    ++made;
    Solution s = makeSolution(*p.program);
    const Status status = solveCounted(*p.program, *p.solver, s);
    if (status != Status::infeasible || !s.has_certificate) {
      EXPECT_FALSE(isFeasible(status)) << "an infeasible problem reported solved";
      if (limits.min_optimal_fraction == 1.0) ADD_FAILURE() << toString(status) << ": " << s.reason;
      continue;
    }
    EXPECT_GT(infeasibilityMargin(*p.program, s.certificate), 0.0);
    // Without normal-force bounds the margin is −yᵀw: the wrench points against y.
    if (p.program->inequalities().empty()) {
      EXPECT_LT(s.certificate.dot(p.program->wrenchTarget()), 0.0);
    }
    ++certified;
  }
  EXPECT_GE(certified, limits.min_optimal_fraction * made);
  RecordProperty("certified", certified);
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside " << solver << "'s solves";
}

TEST_P(SolverBattery, SingleSupportGivesTheUniqueAnswerCopEqualsZmp) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  for (const Vector2d& zmp : {Vector2d(0.03, 0.0), Vector2d(0.12, -0.05), Vector2d(-0.07, 0.055)}) {
    stack.program->setWrench(zmpWrench(600, zmp, Vector2d(40, -25)));
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
    EXPECT_LT((s.contacts[0].cop - zmp).norm(), 1e-7);
    EXPECT_LT((s.contacts[0].force - Vector3d(40, -25, 600)).norm(), 1e-6);
  }
}

TEST_P(SolverBattery, ZmpATenthOfAMillimetreInsideTheEdge) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  const Vector2d zmp(0.14 - 1e-4, 0.0);
  stack.program->setWrench(zmpWrench(600, zmp));
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  EXPECT_LT((s.contacts[0].cop - zmp).norm(), 1e-7);
  // The heel vertices carry (almost) nothing: the apex case.
  EXPECT_LT(s.contacts[0].point_forces[1].norm(), 1.0);
}

TEST_P(SolverBattery, AForceExactlyOnItsConeBoundary) {
  // One point contact: the force is the wrench, here with shear exactly μ fz.
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: hand, type: point, position: [0.3, 0.1, 0.9], rpy: [0.2, -0.1, 0.5], friction: 0.6}
objectives: [{type: force_norm}]
solver: {type: )" + GetParam() + "}\n", registries);
  Solution s = makeSolution(*stack.program);
  const Pose& pose = stack.program->pose(0);
  const Vector3d local(0.6 * 80 * std::cos(0.3), 0.6 * 80 * std::sin(0.3), 80);
  Wrench w;
  w.force = pose.rotation * local;
  w.reference_point = pose.position;
  stack.program->setWrench(w);
  const Status status = solveInstance(*stack.program, *stack.solver, s);
  // The feasible set is one point on the boundary (no interior): Ipopt, an
  // interior method on a relaxed form, may honestly fail here; it must not
  // claim a wrong answer.
  if (limitsFor(stack.solver->capabilities()).min_optimal_fraction < 1.0 && !isFeasible(status)) {
    EXPECT_NE(status, Status::infeasible);
    return;
  }
  ASSERT_EQ(status, Status::optimal) << s.reason;
  EXPECT_LT((s.contacts[0].force - local).norm(), 1e-6 * local.norm());
}

TEST_P(SolverBattery, AContactThatMustCarryNoLoad) {
  // The right foot may carry at most 0 N: everything goes through the left,
  // whose CoP is then the ZMP, and the right foot's vertices sit at the apex.
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right, type: polygon, position: [0, -0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08], max_normal_force: 0}
objectives: [{type: ankle_effort}]
solver: {type: )" + GetParam() + "}\n", registries);
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(zmpWrench(600, Vector2d(0.05, 0.12), Vector2d(30, 0)));
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  EXPECT_LT(s.contacts[1].force.norm(), 1e-6 * 600);
  EXPECT_LT((s.contacts[0].cop - Vector2d(0.05, 0.02)).norm(), 1e-7);
}

TEST_P(SolverBattery, ZeroWrenchNeedsNoForce) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(Wrench{});
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  EXPECT_LT(s.x.norm(), 1e-9);
}

TEST_P(SolverBattery, InfeasibleWrenchesComeBackInfeasibleWithACertificate) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  const std::pair<Wrench, const char*> cases[] = {
      {zmpWrench(600, Vector2d(0.25, 0.0)), "ZMP"},                        // ahead of the toes
      {zmpWrench(600, Vector2d(0.0, -0.1)), "ZMP"},                        // beside the foot
      {zmpWrench(600, Vector2d(0.03, 0), Vector2d(500, 0)), "friction"},   // shear beyond μ fz
      {zmpWrench(-100, Vector2d(0.03, 0)), "pulls"}};                      // pulling on the ground
  for (const auto& [w, cause] : cases) {
    stack.program->setWrench(w);
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::infeasible) << s.reason;
    ASSERT_TRUE(s.has_certificate);
    EXPECT_GT(infeasibilityMargin(*stack.program, s.certificate), 0.0);
    EXPECT_NE(std::string(s.reason).find(cause), std::string::npos) << s.reason;
  }
  // And the next feasible instance is solved normally.
  stack.program->setWrench(zmpWrench(600, Vector2d(0.03, 0)));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

TEST_P(SolverBattery, NanWrenchIsInvalidInputAndTheNextSolveWorks) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  Wrench bad = zmpWrench(600, Vector2d(0.03, 0));
  bad.moment.x() = std::numeric_limits<double>::quiet_NaN();
  stack.program->setWrench(bad);
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::invalid_input);
  stack.program->setWrench(zmpWrench(600, Vector2d(0.03, 0)));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

/// Two feet `offset` from the origin, ankle effort and a force norm: strictly
/// convex (one optimum) and quadratic with no linear part (it scales with the load).
Stack twoFeetAt(Registries& registries, const std::string& solver, const Vector3d& offset) {
  auto at = [&](double y) {
    std::ostringstream p;
    p.precision(17);
    p << "[" << offset.x() << ", " << offset.y() + y << ", " << offset.z() << "]";
    return p.str();
  };
  return test::stackFromYaml(R"(
contacts:
  - {name: left, type: polygon, position: )" + at(0.1) + R"(, rectangle: [0.22, 0.12], rectangle_center: [0.03, 0], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right, type: polygon, position: )" + at(-0.1) + R"(, rpy: [0.1, -0.15, 0.3], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives: [{type: ankle_effort}, {type: force_norm, weight: 1.0e-3}]
solver: {type: )" + solver + "}\n", registries);
}

// The same problem at every load: the answer to λ w is λ times the answer to
// w, to the same relative accuracy, from a nanonewton to a meganewton (the
// tolerances' floors count in the load's units, not in newtons).
TEST_P(SolverBattery, TheAnswerScalesWithTheLoadFromMicronewtonsToMeganewtons) {
  Registries registries = test::builtinRegistries();
  Stack stack = twoFeetAt(registries, GetParam(), Vector3d::Zero());
  Solution reference = makeSolution(*stack.program), s = makeSolution(*stack.program);
  Wrench w = zmpWrench(600, Vector2d(0.06, 0.03), Vector2d(60, -40));
  stack.program->setWrench(w);
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, reference), Status::optimal) << reference.reason;
  for (double lambda : {1e-9, 1e-6, 1e-3, 1e3, 1e6}) {
    Wrench scaled = w;
    scaled.force *= lambda;
    scaled.moment *= lambda;
    stack.program->setWrench(scaled);
    ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << "load x " << lambda << ": " << s.reason;
    // The objective to the tolerance; the forces to what a flat optimum (the
    // force norm's weight is 1e-3) lets the tolerance fix (4e-5 measured).
    EXPECT_NEAR(s.objective / (lambda * lambda), reference.objective, 1e-6 * reference.objective) << "load x " << lambda;
    EXPECT_LT((s.x - lambda * reference.x).cwiseAbs().maxCoeff(), 1e-3 * lambda * 600) << "load x " << lambda;
  }
}

// Contacts 10⁷ m from the origin (a robot on a large map): the same answer as
// at the origin, and every force within its cone relative to the load.
TEST_P(SolverBattery, ContactsFarFromTheOriginGetTheAnswerTheyGetAtTheOrigin) {
  Registries registries = test::builtinRegistries();
  const Vector3d far(1e7, -3e6, 200);
  Stack here = twoFeetAt(registries, GetParam(), Vector3d::Zero());
  Stack there = twoFeetAt(registries, GetParam(), far);
  Solution a = makeSolution(*here.program), b = makeSolution(*there.program);
  Wrench w = zmpWrench(600, Vector2d(0.06, 0.03), Vector2d(60, -40));
  here.program->setWrench(w);
  w.reference_point += far;  // the same wrench about the same point of the robot
  there.program->setWrench(w);
  ASSERT_EQ(solveInstance(*here.program, *here.solver, a), Status::optimal) << a.reason;
  ASSERT_EQ(solveInstance(*there.program, *there.solver, b), Status::optimal) << b.reason;
  // Doubles hold positions 1e7 m away to ~2e-9 m: the moments carry that.
  EXPECT_LT((a.x - b.x).cwiseAbs().maxCoeff(), 1e-4 * 600);
  for (const ForceBlock& f : there.program->forces()) {
    const Vector3d local = b.x.segment<3>(f.offset);
    EXPECT_LE(local.head<2>().norm() - f.friction * local.z(), 1e-7 * 600);
  }
}

// A wrench whose squares would overflow is refused, not answered with NaN; the
// next instance is solved as usual.
TEST_P(SolverBattery, AWrenchBeyondDoublePrecisionIsInvalidInputAndTheNextSolveWorks) {
  Registries registries = test::builtinRegistries();
  Stack stack = singleFoot(registries, GetParam());
  Solution s = makeSolution(*stack.program);
  for (double fz : {1e31, 1e155, 1e300}) {
    stack.program->setWrench(zmpWrench(fz, Vector2d(0.03, 0)));
    EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::invalid_input) << fz;
    EXPECT_NE(std::string(s.reason).find("1e30"), std::string::npos) << s.reason;
  }
  stack.program->setWrench(zmpWrench(1e29, Vector2d(0.03, 0)));
  const Status status = solveInstance(*stack.program, *stack.solver, s);
  if (isFeasible(status)) {
    EXPECT_TRUE(s.x.allFinite());
  }
  stack.program->setWrench(zmpWrench(600, Vector2d(0.03, 0)));
  EXPECT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal);
}

TEST_P(SolverBattery, DoubleSupportWithAFootOnARamp) {
  Registries registries = test::builtinRegistries();
  Registries fresh = test::builtinRegistries();
  Stack ramp = loadStack(test::sourcePath("examples/stacks/ramp.yaml"), fresh);
  // The same ramp stack with the solver under test.
  Stack stack = test::stackFromYaml(R"(
contacts:
  - {name: left_foot, type: polygon, position: [0.0, 0.1, 0.0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0.0], friction: 0.7, effort_point: [0.0, 0.0, 0.08]}
  - {name: right_foot, type: polygon, position: [0.0, -0.1, 0.02], rpy: [0, -0.17453292519943295, 0], rectangle: [0.22, 0.12], rectangle_center: [0.03, 0.0], friction: 0.7, effort_point: [0.0, 0.0, 0.08]}
objectives: [{type: ankle_effort}]
solver: {type: )" + GetParam() + "}\n", registries);
  ASSERT_EQ(stack.program->numVariables(), ramp.program->numVariables());
  Solution s = makeSolution(*stack.program);
  stack.program->setWrench(zmpWrench(588.6, Vector2d(0.03, 0.0)));
  ASSERT_EQ(solveInstance(*stack.program, *stack.solver, s), Status::optimal) << s.reason;
  // The ramp foot's force, rotated to the world, plus the level foot's, is the wrench.
  const Vector3d world = stack.program->pose(1).rotation * s.contacts[1].force + s.contacts[0].force;
  EXPECT_LT((world - Vector3d(0, 0, 588.6)).norm(), 1e-6);
}

// Every solver that takes Contact Vertices programs (by its own whyNotApplicable
// on the double-support stack); `analytic` takes only surface contacts and has
// its own suite.
std::vector<std::string> generalSolvers() {
  Registries registries = test::builtinRegistries();
  const Stack stack = loadStack(test::sourcePath("examples/stacks/double_support.yaml"), registries);
  std::vector<std::string> names;
  for (const std::string& name : registries.solvers.names()) {
    const auto& plugin = registries.solvers.get(name);
    if (plugin.build(test::defaultParams(plugin.params))->whyNotApplicable(*stack.program).empty())
      names.push_back(name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(EverySolver, SolverBattery, ::testing::ValuesIn(generalSolvers()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });
