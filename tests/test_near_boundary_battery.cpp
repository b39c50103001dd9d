// The near-boundary battery: random problems built to sit on or just beside
// the edge of feasibility — ZMPs on a polygon's edge or corner, forces on
// their friction cones, contacts that must carry nothing, normal-force bounds
// that hold with equality, and wrenches moved just outside the wrench cone —
// with 1 to 16 contacts, loads from 1e-6 N to 1e7 N, and contacts and
// reference points up to 1e8 m from the origin. Every answer is checked by
// this file alone, not by the certificate code the solvers use: the forces'
// wrench against the desired one, every force against its friction model and
// its contact's bounds (relative to the load that made the problem), the
// certificate of an infeasible answer, and the objective against the other
// solver's where both are certified.
//
// FORCEDIST_BATTERY_PROBLEMS overrides the number of problems (default 10⁵;
// 10⁴ in a sanitizer build, FORCEDIST_BATTERY_DEFAULT_PROBLEMS),
// FORCEDIST_BATTERY_SEED the first seed; a failure names the problem's seed
// (FORCEDIST_BATTERY_PROBLEMS=1 FORCEDIST_BATTERY_SEED=<it> reruns it), and
// FORCEDIST_BATTERY_DEBUG=1 prints every feasible problem not solved optimal
// and every infeasible one not certified.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

#include "forcedist/certificate_search.hpp"
#include "forcedist/certificates.hpp"
#include "test_support.hpp"

#ifndef FORCEDIST_BATTERY_DEFAULT_PROBLEMS
#define FORCEDIST_BATTERY_DEFAULT_PROBLEMS 100000
#endif

using namespace forcedist;

namespace {

/// How far a checked answer may be off and still count as right, relative to
/// the problem's load (forces) or its load times its largest lever (moments).
/// The solvers certify 1e-7 (interior_point) and 1e-6 (ipopt) on their own
/// scalings; this is what a user may rely on whatever the scale.
constexpr double kRightAnswer = 1e-6;
/// Objectives of two certified answers agree to this, relative to the larger
/// of themselves and the load's own objective scale, the stiffest Hessian
/// entry × load² (an optimum near φ = 0 is found to its load's accuracy, not
/// to its own).
constexpr double kSameObjective = 1e-6;
/// Infeasible problems lie this far (relative to load × |y|) outside the
/// wrench cone, at least: closer, a solver's tolerance cannot tell.
constexpr double kMinExcess = 1e-5, kMaxExcess = 1e-1;
/// The farthest (m) contacts lie from the world origin when the wrench is given about it.
constexpr double kFarthestOriginReference = 1e4;
/// One problem in kReferenceEvery is solved by ipopt too (milliseconds to
/// seconds each: its certificate polishes every iterate);
/// FORCEDIST_BATTERY_REFERENCE_EVERY overrides it.
constexpr int kReferenceEvery = 1000;
/// The shared certificate search alone on one problem in kSearchEvery
/// (FORCEDIST_BATTERY_SEARCH_EVERY overrides it).
constexpr int kSearchEvery = 10;

int envInt(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value ? std::atoi(value) : fallback;
}

struct Case {
  std::unique_ptr<Program> program;
  bool feasible = true;
  std::string construction;  ///< what makes it near the boundary
  double load = 0;           ///< Σ ||f|| of the forces that built the wrench, N
  double lever = 0;          ///< largest distance from a force point to the wrench's reference point, m
  double load_objective = 0; ///< the objective's scale at this load: max |∂²φ/∂x_i²| × load²
  Vector3d reference_point = Vector3d::Zero();
  Wrench wrench;
};

struct Draft {
  ContactCommon common;
  std::vector<Vector3d> points;
  std::optional<ConvexPolygon> polygon;
  std::vector<Vector3d> forces;  ///< local frame, one per point
};

double logUniform(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> e(std::log10(lo), std::log10(hi));
  return std::pow(10.0, e(rng));
}

/// Local forces for one contact carrying `normal` N in all: a mode that puts
/// it on a boundary (one edge, one corner, every force on its cone, or none
/// at all) or in the interior.
void loadContact(std::mt19937& rng, Draft& d, double normal, const Vector2d& shared_shear, bool on_cone,
                 std::string& construction) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int m = static_cast<int>(d.points.size());
  std::vector<double> share(m, 0.0);
  const double mode = unit(rng);
  if (m > 1 && mode < 0.3) {  // the ZMP on an edge, or just inside it
    const int a = static_cast<int>(m * unit(rng)) % m, b = (a + 1) % m;
    share[a] = unit(rng);
    share[b] = 1 - share[a];
    const double inside = unit(rng) < 0.5 ? 0.0 : logUniform(rng, 1e-9, 1e-3);
    for (int k = 0; k < m; ++k)
      if (k != a && k != b) share[k] = inside;
    construction += "edge ";
  } else if (m > 1 && mode < 0.45) {  // the ZMP on a corner
    share[static_cast<int>(m * unit(rng)) % m] = 1;
    construction += "corner ";
  } else {
    for (double& s : share) s = unit(rng);
  }
  double sum = 0;
  for (double s : share) sum += s;
  const double reach = d.common.friction_model.facetReach() * d.common.friction;
  for (int k = 0; k < m; ++k) {
    const double fz = sum > 0 ? normal * share[k] / sum : 0;
    // On its cone (or just inside it: 1 − δ), else anywhere in it.
    const double k_mu = on_cone ? 1 - (unit(rng) < 0.5 ? 0.0 : logUniform(rng, 1e-9, 1e-2)) : 0.95 * unit(rng);
    Vector2d direction = shared_shear;
    if (direction.isZero()) {
      const double a = 2 * M_PI * unit(rng);
      direction = Vector2d(std::cos(a), std::sin(a));
    }
    const Vector2d shear = k_mu * reach * fz * direction;
    d.forces.emplace_back(shear.x(), shear.y(), fz);
  }
}

/// Problem `seed` of the battery: contacts, their loads, and a wrench that is
/// feasible (the loads build it) or infeasible by a known certificate.
Case makeCase(uint32_t seed, Registries& registries) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  Case c;
  const int n = 1 + static_cast<int>(16 * unit(rng)) % 16;
  // Coplanar flat contacts with one μ: ZMP and net shear have their textbook
  // boundaries (the support polygon, μ Σ fz) and their textbook certificates.
  const bool coplanar = unit(rng) < 0.5;
  const double far = unit(rng) < 0.3 ? logUniform(rng, 1e3, 1e8) : 0.0;
  const Vector3d centre = far * Vector3d(u(rng), u(rng), 0.3 * u(rng)).normalized();
  const double shared_mu = 0.2 + unit(rng);
  const bool on_cone = unit(rng) < 0.5;
  const bool infeasible = unit(rng) < 0.4;
  // The shear of every force in one direction: the net shear then reaches μ Σ fz.
  Vector2d shared_shear = Vector2d::Zero();
  if (coplanar && on_cone && unit(rng) < 0.5) {
    const double a = 2 * M_PI * unit(rng);
    shared_shear = Vector2d(std::cos(a), std::sin(a));
  }
  c.construction = coplanar ? "coplanar " : "";
  if (far > 0) c.construction += "far ";
  if (on_cone) c.construction += shared_shear.isZero() ? "on-cone " : "net-shear-at-mu ";

  const double load = logUniform(rng, 1e-6, 1e7);
  std::vector<Draft> drafts;
  std::vector<double> weights;
  for (int i = 0; i < n; ++i) {
    Draft d;
    d.common.name = "c" + std::to_string(i);
    const Vector3d offset(0.6 * u(rng), 0.6 * u(rng), coplanar ? 0.0 : 0.3 * u(rng));
    const Vector3d rpy = coplanar ? Vector3d(0, 0, M_PI * u(rng)) : Vector3d(0.7 * u(rng), 0.7 * u(rng), M_PI * u(rng));
    d.common.pose = Pose::fromRpy(centre + offset, rpy);
    d.common.friction = coplanar ? shared_mu : 0.2 + unit(rng);
    if (!coplanar && unit(rng) < 0.15) {
      d.common.friction_model.kind = FrictionModel::Kind::pyramid;
      d.common.friction_model.facets = unit(rng) < 0.5 ? 4 : 8;
      d.common.friction_model.inner = unit(rng) < 0.5;
    }
    d.common.effort_point = Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.05 + 0.05 * unit(rng));
    d.points = test::randomContactPoints(rng, 0.7, 6, 0.04, d.polygon);
    // Some contacts must carry nothing (when there is another to carry the load).
    weights.push_back(n > 1 && unit(rng) < 0.15 ? 0.0 : unit(rng));
    drafts.push_back(std::move(d));
  }
  double weight_sum = 0;
  for (double w : weights) weight_sum += w;
  if (weight_sum == 0) weights[0] = weight_sum = 1;
  int unloaded = 0;
  for (int i = 0; i < n; ++i) {
    Draft& d = drafts[i];
    loadContact(rng, d, load * weights[i] / weight_sum, shared_shear, on_cone, c.construction);
    unloaded += weights[i] == 0;
    double fz = 0;
    for (const Vector3d& f : d.forces) fz += f.z();
    // Bounds that hold with equality at the forces that made the wrench.
    const double bound = unit(rng);
    if (bound < 0.1) d.common.min_normal_force = fz;
    else if (bound < 0.2 && fz > 0) d.common.max_normal_force = fz;
    else if (bound < 0.25 && fz > 0) d.common.min_normal_force = d.common.max_normal_force = fz;
  }
  if (unloaded) c.construction += "unloaded-contact ";

  std::vector<ContactModel> contacts;
  for (Draft& d : drafts)
    contacts.emplace_back(d.polygon ? "polygon" : "point", d.common, d.points, d.polygon);
  std::vector<TermItem> terms;  // ankle effort, and a force norm that makes the optimum unique
  terms.push_back(test::defaultTerm(registries, "ankle_effort", 0.1 + unit(rng)));
  terms.push_back(test::defaultTerm(registries, "force_norm", 1e-4 + 1e-2 * unit(rng)));
  c.program = std::make_unique<Program>(contacts, terms);
  Program& program = *c.program;

  VectorXd x = VectorXd::Zero(program.numVariables());
  int j = 0;
  for (const Draft& d : drafts)
    for (const Vector3d& f : d.forces) {
      x.segment<3>(program.forces()[j++].offset) = f;
      c.load += f.norm();
    }
  if (c.load == 0) c.load = load;
  Vector6d target = program.wrenchMap() * x;  // about momentPoint()
  Program::Workspace workspace = program.makeWorkspace();
  double phi = 0;
  MatrixXd hessian = MatrixXd::Zero(program.numVariables(), program.numVariables());
  VectorXd gradient = VectorXd::Zero(program.numVariables());
  program.evalObjective(x, workspace, phi, &gradient, &hessian);
  c.load_objective = hessian.diagonal().cwiseAbs().maxCoeff() * c.load * c.load;

  if (infeasible) {
    // y: a direction the wrench is moved against until it lies `excess`
    // outside the wrench cone (infeasibilityMargin > 0). Coplanar contacts
    // get the textbook certificates: the net shear beyond μ Σ fz, or the ZMP
    // beyond an edge of the support polygon; any geometry gets random ones.
    Vector6d y = Vector6d::Zero();
    const double kind = unit(rng);
    if (coplanar && kind < 0.35) {
      const double a = 2 * M_PI * unit(rng);
      y << -std::cos(a) / shared_mu, -std::sin(a) / shared_mu, 1, 0, 0, 0;
      c.construction += "infeasible:shear";
    } else if (coplanar && kind < 0.7) {
      const double a = 2 * M_PI * unit(rng);
      const Vector2d normal(std::cos(a), std::sin(a));
      double support = -std::numeric_limits<double>::infinity();
      for (const ForceBlock& f : program.forces()) {
        const Vector3d r = program.pose(f.contact).toWorld(f.point) - program.momentPoint();
        support = std::max(support, normal.dot(r.head<2>()));
      }
      // yᵀA f = Σ fz (support − n · r) ≥ 0 for every pushing force on the plane.
      y << 0, 0, support, -normal.y(), normal.x(), 0;
      c.construction += "infeasible:zmp";
    } else {
      for (int i = 0; i < 6; ++i) y[i] = u(rng);
      y.tail<3>() /= 0.3;
      for (int k = 0; k < n; ++k) y.head<3>() += program.pose(k).rotation.col(2) * unit(rng);
      c.construction += "infeasible:random";
    }
    Wrench probe;
    probe.force = target.head<3>();
    probe.moment = target.tail<3>();
    probe.reference_point = program.momentPoint();
    program.setWrench(probe);
    const double margin = infeasibilityMargin(program, y);
    if (std::isfinite(margin)) {
      const double excess = logUniform(rng, kMinExcess, kMaxExcess) * c.load * y.norm();
      target -= y * ((excess - margin) / y.squaredNorm());
      c.feasible = false;
    } else {
      c.construction += "(no certificate: kept feasible)";
    }
  }
  // The wrench as a user gives it: about a reference point of their own —
  // near the contacts, or the world origin while they are within
  // kFarthestOriginReference of it (about an origin 1e8 m away, the moments
  // carry rounding of 1e-8 of the load times the lever: a wrench built on
  // the boundary then lies on either side of it, for any solver).
  const double where = unit(rng);
  c.reference_point = program.momentPoint();
  if (where > 0.7) c.reference_point += 50 * Vector3d(u(rng), u(rng), u(rng));
  else if (where > 0.4 && far <= kFarthestOriginReference) c.reference_point = Vector3d::Zero();
  c.wrench.force = target.head<3>();
  c.wrench.reference_point = c.reference_point;
  c.wrench.moment = target.tail<3>() + (program.momentPoint() - c.reference_point).cross(c.wrench.force);
  program.setWrench(c.wrench);
  for (const ForceBlock& f : program.forces())
    c.lever = std::max(c.lever, (program.pose(f.contact).toWorld(f.point) - c.reference_point).norm());
  return c;
}

/// What is wrong with a solved answer, checked from the forces alone (empty: nothing).
std::string wrongWithForces(const Case& c, const Solution& s) {
  const Program& program = *c.program;
  std::ostringstream out;
  if (!s.x.allFinite()) return "non-finite forces";
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  for (const ForceBlock& f : program.forces()) {
    const Pose& pose = program.pose(f.contact);
    const Vector3d world = pose.rotation * s.x.segment<3>(f.offset);
    force += world;
    moment += (pose.toWorld(f.point) - c.reference_point).cross(world);
  }
  const double force_error = (force - c.wrench.force).cwiseAbs().maxCoeff() / c.load;
  const double moment_error =
      (moment - c.wrench.moment).cwiseAbs().maxCoeff() / (c.load * std::max(c.lever, 1e-3));
  if (force_error > kRightAnswer) out << "net force off by " << force_error << " of the load; ";
  if (moment_error > kRightAnswer) out << "net moment off by " << moment_error << " of load x lever; ";
  for (size_t ci = 0; ci < program.contacts().size(); ++ci) {
    const ContactModel& contact = program.contacts()[ci];
    double fz = 0, worst = 0;
    for (const ForceBlock& f : program.forces()) {
      if (f.contact != static_cast<int>(ci)) continue;
      const Vector3d local = s.x.segment<3>(f.offset);
      fz += local.z();
      worst = std::max(worst, contact.frictionModel().violation(local, contact.friction()));
    }
    if (worst > kRightAnswer * c.load) out << contact.name() << " outside its friction model by " << worst << " N; ";
    const double below = contact.common().min_normal_force - fz, above = fz - contact.common().max_normal_force;
    if (std::max(below, above) > kRightAnswer * c.load)
      out << contact.name() << " normal force " << fz << " N outside its bounds [" << contact.common().min_normal_force
          << ", " << contact.common().max_normal_force << "]; ";
  }
  return out.str();
}

struct Tally {
  std::map<std::string, int> statuses;  ///< "feasible/optimal" …
  std::vector<std::string> wrong;
  int numerical_error_on_feasible = 0;
  int compared = 0;
  double worst_objective_gap = 0;
  std::vector<int> optimal_iterations;  ///< of the feasible problems answered optimal
};

/// Checks one answer; adds what is wrong to `tally`.
void check(const Case& c, const Solution& s, uint32_t seed, const std::string& solver, Tally& tally) {
  tally.statuses[std::string(c.feasible ? "feasible/" : "infeasible/") + toString(s.status)]++;
  if (c.feasible && s.status == Status::optimal) tally.optimal_iterations.push_back(s.iterations);
  auto wrong = [&](const std::string& what) {
    std::ostringstream out;
    out << solver << " seed " << seed << " (" << c.construction << ", " << c.program->contacts().size()
        << " contacts, load " << c.load << " N, lever " << c.lever << " m): " << toString(s.status) << ": " << what;
    tally.wrong.push_back(out.str());
  };
  if (isFeasible(s.status)) {
    if (!c.feasible) wrong("a solved status on an infeasible problem");
    const std::string what = wrongWithForces(c, s);
    if (!what.empty()) wrong(what);
    if (!std::isfinite(s.objective)) wrong("non-finite objective");
  } else if (s.status == Status::infeasible) {
    if (c.feasible) wrong("infeasible, but the forces that built the wrench are admissible");
    else if (!s.has_certificate || !(infeasibilityMargin(*c.program, s.certificate) > 0))
      wrong("its certificate proves nothing");
  } else if (c.feasible && s.status == Status::numerical_error) {
    ++tally.numerical_error_on_feasible;
    wrong("numerical_error on a feasible problem");
  }
}

/// Solves problems first_seed, first_seed + stride, … (`count` of them) with
/// each of `solvers`, checks every answer, and compares the objectives of the
/// first two solvers where both certify an optimum.
std::map<std::string, Tally> runBattery(uint32_t first_seed, int count, int stride,
                                        const std::vector<std::string>& solvers) {
  Registries registries = test::builtinRegistries();
  const bool debug = std::getenv("FORCEDIST_BATTERY_DEBUG") != nullptr;
  std::map<std::string, Tally> tallies;
  for (int i = 0; i < count; ++i) {
    const uint32_t seed = first_seed + static_cast<uint32_t>(i) * static_cast<uint32_t>(stride);
    Case c = makeCase(seed, registries);
    std::vector<Solution> answers;
    for (const std::string& name : solvers) {
      auto solver = registries.solvers.get(name).build(test::defaultParams(registries.solvers.get(name).params));
      solver->setup(*c.program);
      Solution s = makeSolution(*c.program);
      solveInstance(*c.program, *solver, s);
      check(c, s, seed, name, tallies[name]);
      if (debug && (c.feasible ? s.status != Status::optimal : s.status != Status::infeasible))
        std::cout << name << " seed " << seed << " " << toString(s.status) << " (" << c.construction << ", "
                  << c.program->contacts().size() << " contacts, load " << c.load << " N): " << s.reason
                  << "; iterations " << s.iterations << "\n";
      answers.push_back(std::move(s));
    }
    if (answers.size() < 2 || answers[0].status != Status::optimal || answers[1].status != Status::optimal) continue;
    const double a = answers[0].objective, b = answers[1].objective;
    const double gap = std::abs(a - b) / std::max({std::abs(a), std::abs(b), c.load_objective, 1e-300});
    Tally& t = tallies[solvers[1]];
    ++t.compared;
    t.worst_objective_gap = std::max(t.worst_objective_gap, gap);
    if (gap > kSameObjective) {
      std::ostringstream out;
      out << "seed " << seed << " (" << c.construction << ", load " << c.load << " N): objectives " << a << " ("
          << solvers[0] << ") and " << b << " (" << solvers[1] << ") differ by " << gap;
      t.wrong.push_back(out.str());
    }
  }
  return tallies;
}

/// Prints each solver's statuses and fails on every wrong answer (the first 30 by name).
void report(const std::map<std::string, Tally>& tallies) {
  for (const auto& [name, tally] : tallies) {
    std::ostringstream summary;
    for (const auto& [status, count] : tally.statuses) summary << status << " " << count << "; ";
    std::cout << name << ": " << summary.str() << tally.compared << " objectives compared, worst gap "
              << tally.worst_objective_gap << "\n";
    if (!tally.optimal_iterations.empty()) {
      std::vector<int> its = tally.optimal_iterations;
      std::sort(its.begin(), its.end());
      const int median = its[its.size() / 2];
      const auto beyond = std::count_if(its.begin(), its.end(), [&](int k) { return k > 3 * median; });
      const double mean = std::accumulate(its.begin(), its.end(), 0.0) / static_cast<double>(its.size());
      std::cout << name << ": iterations of the feasible problems answered optimal: mean " << mean << ", median " << median << ", p99 "
                << its[its.size() * 99 / 100] << ", max " << its.back() << "; " << beyond << " of " << its.size()
                << " beyond 3x the median\n";
    }
    ::testing::Test::RecordProperty(name + "_statuses", summary.str());
    for (size_t k = 0; k < std::min<size_t>(tally.wrong.size(), 30); ++k) ADD_FAILURE() << tally.wrong[k];
    EXPECT_EQ(tally.wrong.size(), 0u) << name << ": wrong answers";
  }
}

}  // namespace

// interior_point on every problem: no wrong answer, and no numerical_error on
// a feasible one.
TEST(NearBoundaryBattery, InteriorPointIsRightOnEveryProblem) {
  const int problems = envInt("FORCEDIST_BATTERY_PROBLEMS", FORCEDIST_BATTERY_DEFAULT_PROBLEMS);
  const auto tallies = runBattery(static_cast<uint32_t>(envInt("FORCEDIST_BATTERY_SEED", 1)), problems, 1,
                                  {"interior_point"});
  report(tallies);
  EXPECT_EQ(tallies.at("interior_point").numerical_error_on_feasible, 0);
}

// ipopt, the reference, on one problem in kReferenceEvery (it takes
// milliseconds to seconds each): no wrong answer — certified, or honestly
// not — and where both certify an optimum, the objectives agree.
TEST(NearBoundaryBattery, IpoptIsRightOrSaysSoAndAgreesWhereBothCertify) {
  const int problems = envInt("FORCEDIST_BATTERY_PROBLEMS", FORCEDIST_BATTERY_DEFAULT_PROBLEMS);
  const int every = std::max(1, envInt("FORCEDIST_BATTERY_REFERENCE_EVERY", kReferenceEvery));
  report(runBattery(static_cast<uint32_t>(envInt("FORCEDIST_BATTERY_SEED", 1)), problems / every, every,
                    {"interior_point", "ipopt"}));
}

// The certificate search solveInstance shares among solvers, alone, on every
// problem in kSearchEvery: it proves every infeasible one and never "proves"
// a feasible one.
TEST(NearBoundaryBattery, TheSharedCertificateSearchProvesEveryInfeasibleProblemAndNoFeasibleOne) {
  const int problems = envInt("FORCEDIST_BATTERY_PROBLEMS", FORCEDIST_BATTERY_DEFAULT_PROBLEMS);
  const int every = std::max(1, envInt("FORCEDIST_BATTERY_SEARCH_EVERY", kSearchEvery));
  const uint32_t first = static_cast<uint32_t>(envInt("FORCEDIST_BATTERY_SEED", 1));
  Registries registries = test::builtinRegistries();
  int infeasible = 0, proven = 0, most_steps = 0;
  std::vector<int> steps, fruitless_steps;
  std::vector<double> fruitless_us;  // what a search costs a row it cannot prove
  for (int i = 0; i < problems / every; ++i) {
    const uint32_t seed = first + static_cast<uint32_t>(i) * static_cast<uint32_t>(every);
    Case c = makeCase(seed, registries);
    const auto start = std::chrono::steady_clock::now();
    const CertificateSearchResult r = searchCertificate(*c.program);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (c.feasible) {
      fruitless_steps.push_back(r.steps);
      fruitless_us.push_back(us);
      EXPECT_FALSE(r.found) << "seed " << seed << " (" << c.construction << "): a feasible problem 'proven' infeasible";
      continue;
    }
    ++infeasible;
    steps.push_back(r.steps);
    most_steps = std::max(most_steps, r.steps);
    if (r.found && infeasibilityMargin(*c.program, r.certificate) > 0) ++proven;
    else ADD_FAILURE() << "seed " << seed << " (" << c.construction << ", " << c.program->contacts().size()
                       << " contacts, load " << c.load << " N, lever " << c.lever << " m): no certificate in "
                       << r.steps << " steps";
  }
  auto median = [](auto v) { std::sort(v.begin(), v.end()); return v.empty() ? 0 : v[v.size() / 2]; };
  auto largest = [](const auto& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); };
  std::cout << "shared certificate search: " << proven << " of " << infeasible << " infeasible proven, steps median "
            << median(steps) << ", max " << most_steps << "; on " << fruitless_steps.size()
            << " feasible: steps median " << median(fruitless_steps) << ", max " << largest(fruitless_steps)
            << ", time median " << median(fruitless_us) << " us, max " << largest(fruitless_us) << " us\n";
  EXPECT_EQ(proven, infeasible);
}

