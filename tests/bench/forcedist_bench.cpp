// forcedist_bench: solve-time figures for docs/performance.md.
//
//   build/bin/forcedist_bench [--ipopt-stride K] [--rows N] [--only TEXT] [--passes P]
//
// For each case it runs the series cold (every row from scratch) and warm
// started with `interior_point` and then every K-th instance of the same series (default 10) with `ipopt`, in
// this process, and prints median / p99 / max µs, iterations, statuses and the
// ratio of the medians on the instances both solved. With --passes P the
// interior_point series is solved P times, each pass with a fresh solver (so
// the same warm starts and iterations), and a second line gives each row's
// fastest pass: the solver's own time, without the preemptions of a shared
// machine, which seldom hit the same row twice. Cases: the reaching
// motion with the double-support and the hands-and-feet stacks, the margin
// stack on 4-, 6- and 8-gon feet, and a sweep
// of 2, 4, 8 and 16 rectangular contacts on a smooth random wrench series.
// Then the paper's §3 on the reaching motion: the Foot CoPs stack with `ipopt`
// on every instance (paper: 73 ms mean, 620 ms worst) against Contact Vertices
// with `interior_point`, and the `analytic` closed form in solves per second
// on one core (batches of the instances it answers; paper: over 1 MHz).
// Last (`--only friction`), the friction models: the exact cone against 4- and
// 8-facet pyramids, inner and outer, on the reaching motion (times, and the
// answers' objective and CoPs against the cone's on the same rows).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "builtins.hpp"
#include "forcedist/series_run.hpp"
#include "forcedist/stack.hpp"
#include "forcedist/wrench_series.hpp"

using namespace forcedist;

namespace {

struct Figures {
  std::vector<double> us;
  std::vector<int> iterations;
  std::map<std::string, int> statuses;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

std::string statusText(const Figures& f) {
  std::string out;
  for (const auto& [name, count] : f.statuses) out += (out.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  return out;
}

void printRow(const std::string& name, const std::string& solver, const Figures& f) {
  double mean = 0;
  int max_it = 0;
  for (int it : f.iterations) {
    mean += it;
    max_it = std::max(max_it, it);
  }
  mean /= static_cast<double>(std::max<size_t>(1, f.iterations.size()));
  std::printf("%-26s %-15s %6zu %10.1f %10.1f %10.1f %7.2f %5d   %s\n", name.c_str(), solver.c_str(), f.us.size(),
              percentile(f.us, 0.5), percentile(f.us, 0.99), percentile(f.us, 1.0), mean, max_it,
              statusText(f).c_str());
}

Stack stackWithSolver(const std::string& path, const std::string& solver, Registries& registries) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("solver:");
  if (at != std::string::npos) yaml.replace(at, yaml.find('\n', at) - at, "solver: {type: " + solver + "}");
  const std::string dir = path.substr(0, path.find_last_of('/'));
  return loadStackFromString(yaml, path, dir, registries);
}

/// A ring of `n` 0.22 × 0.12 m contacts tilted up to 0.3 rad, ankle effort
/// plus a small force norm.
std::string sweepStack(int n, const std::string& solver) {
  std::ostringstream y;
  y << "contacts:\n";
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    y << "  - {name: c" << i << ", type: polygon, position: [" << 0.4 * std::cos(a) << ", " << 0.4 * std::sin(a)
      << ", " << 0.05 * (i % 3) << "], rpy: [" << 0.3 * std::sin(a) << ", " << 0.2 * std::cos(a) << ", " << a
      << "], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}\n";
  }
  y << "objectives: [{type: ankle_effort}, {type: force_norm, weight: 1.0e-4}]\n";
  y << "solver: {type: " << solver << "}\n";
  return y.str();
}

/// double_support_margin.yaml's two feet (ankle effort + cop_margin at
/// r1 = 30) as 4-, 6- or 8-gons: the 0.22 × 0.12 m rectangle, then with its
/// front and back edges bulging 1 cm, then its sides 5 mm too. Each polygon
/// contains the rectangle, so every reaching row stays feasible; what grows
/// is the vertex count (3 variables and one margin penalty per vertex).
std::string polygonFeetMarginStack(int vertices, const std::string& solver) {
  const char* outline = vertices == 4 ? "[[0.14, 0.06], [-0.08, 0.06], [-0.08, -0.06], [0.14, -0.06]]"
                        : vertices == 6
                            ? "[[0.14, 0.06], [-0.08, 0.06], [-0.09, 0.0], [-0.08, -0.06], [0.14, -0.06], [0.15, 0.0]]"
                            : "[[0.14, 0.06], [0.03, 0.065], [-0.08, 0.06], [-0.09, 0.0], [-0.08, -0.06], "
                              "[0.03, -0.065], [0.14, -0.06], [0.15, 0.0]]";
  std::ostringstream y;
  y << "reference_point: [0, 0, 0]\ncontacts:\n";
  for (const char* side : {"left", "right"})
    y << "  - {name: " << side << "_foot, type: polygon, position: [0.0, " << (side[0] == 'l' ? 0.1 : -0.1)
      << ", 0.0], rpy: [0, 0, 0], vertices: " << outline << ", friction: 0.7, effort_point: [0.0, 0.0, 0.08]}\n";
  y << "objectives: [{type: ankle_effort}, {type: cop_margin, rho0: 5000, rho1: 10, r1: 30}]\n";
  y << "solver: {type: " << solver << "}\n";
  return y.str();
}

/// A smooth, feasible series: every force is a slowly rotating interior cone force.
std::vector<Wrench> smoothSeries(const Program& program, int rows) {
  std::vector<Wrench> out;
  VectorXd x = VectorXd::Zero(program.numVariables());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 2 * M_PI);
  std::vector<double> phase(program.numForces());
  for (double& p : phase) p = u(rng);
  for (int k = 0; k < rows; ++k) {
    const double t = 0.002 * k;
    for (int j = 0; j < program.numForces(); ++j) {
      const ForceBlock& f = program.forces()[j];
      const double fz = 60 * (1.2 + std::sin(t + phase[j]));
      const double r = 0.5 * f.friction * fz * (0.5 + 0.5 * std::sin(0.7 * t + 2 * phase[j]));
      x.segment<3>(f.offset) = Vector3d(r * std::cos(t + phase[j]), r * std::sin(t + phase[j]), fz);
    }
    const Vector6d target = program.wrenchMap() * x;
    Wrench w;
    w.force = target.head<3>();
    w.moment = target.tail<3>();
    w.reference_point = program.momentPoint();
    out.push_back(w);
  }
  return out;
}

/// Solves `wrenches` `passes` times, each pass with a fresh stack from `make`
/// (so the same warm starts): the first pass's figures, each row's fastest
/// pass, and whether every pass took the same iterations on every row.
bool solvePasses(const std::function<Stack()>& make, const std::vector<Wrench>& wrenches, int passes,
                 Figures& first, Figures& fastest, std::string& solver_type) {
  bool same_iterations = true;
  for (int pass = 0; pass < passes; ++pass) {
    Stack stack = make();
    solver_type = stack.solver_type;
    Solution s = makeSolution(*stack.program);
    WrenchRows rows(wrenches);
    solveSeries(stack, rows, s, [&](const SeriesRow& row) {
      const size_t k = row.index - 1;
      if (pass == 0) {
        first.us.push_back(s.solve_us);
        first.iterations.push_back(s.iterations);
        ++first.statuses[toString(row.status)];
      } else {
        fastest.us[k] = std::min(fastest.us[k], s.solve_us);
        same_iterations = same_iterations && s.iterations == first.iterations[k];
      }
    });
    if (pass == 0) fastest = first;
  }
  return same_iterations;
}

/// Runs `wrenches` through interior_point cold (every row from scratch:
/// `make_cold`, the same stack with warm_start: false, when given), then warm
/// started (`passes` times each, with fresh stacks from `make_cold` and
/// `make_fast`), then every stride-th of them through ipopt: in that order,
/// so that Ipopt's memory traffic does not evict interior_point's working
/// set between its rows (interleaved runs inflate interior_point's worst rows).
void runCase(const std::string& name, const std::function<Stack()>& make_fast,
             const std::function<Stack()>& make_cold, Stack& reference, const std::vector<Wrench>& wrenches,
             int stride, int passes) {
  Figures ip, fastest, ref, ip_on_ref_rows, cold, cold_fastest;
  std::string solver_type;
  if (make_cold) solvePasses(make_cold, wrenches, passes, cold, cold_fastest, solver_type);
  const bool same_iterations = solvePasses(make_fast, wrenches, passes, ip, fastest, solver_type);
  for (size_t k = 0; stride > 0 && k < ip.us.size(); k += stride) ip_on_ref_rows.us.push_back(ip.us[k]);
  Solution r = makeSolution(*reference.program);
  for (size_t k = 0; stride > 0 && k < wrenches.size(); k += stride) {
    reference.program->setWrench(wrenches[k]);
    const Status rs = solveInstance(*reference.program, *reference.solver, r);
    ref.us.push_back(r.solve_us);
    ref.iterations.push_back(r.iterations);
    ++ref.statuses[toString(rs)];
  }
  printRow(name, solver_type, ip);
  if (passes > 1) {
    printRow("", "fastest of " + std::to_string(passes), fastest);
    std::printf("%-26s (each row's fastest pass%s)\n", "",
                same_iterations ? "; the same iterations in every pass" : "; the iterations DIFFERED between passes");
  }
  if (make_cold) {
    printRow("", "cold start", cold);
    if (passes > 1) printRow("", "cold, fastest of " + std::to_string(passes), cold_fastest);
    std::printf("%-26s cold / warm median = %.2fx\n", "", percentile(cold.us, 0.5) / percentile(ip.us, 0.5));
  }
  if (stride > 0) {
    printRow("", reference.solver_type + " (1/" + std::to_string(stride) + ")", ref);
    std::printf("%-26s ratio of medians on the same %zu instances: ipopt / interior_point = %.0fx\n", "",
                ref.us.size(), percentile(ref.us, 0.5) / percentile(ip_on_ref_rows.us, 0.5));
  }
}

/// `path`'s stack with every contact's `friction: …` line followed by `friction_model: model`.
Stack stackWithFrictionModel(const std::string& path, const std::string& model, Registries& registries) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string yaml, line;
  while (std::getline(in, line)) {
    yaml += line + '\n';
    const size_t indent = line.find_first_not_of(' ');
    if (indent != std::string::npos && line.compare(indent, 9, "friction:") == 0)
      yaml += std::string(indent, ' ') + "friction_model: " + model + '\n';
  }
  return loadStackFromString(yaml, path, path.substr(0, path.find_last_of('/')), registries);
}

/// The friction models on the reaching motion, warm started with interior_point,
/// one after another in this process: times, and the answers against the
/// exact cone's on the same rows (objective, CoPs).
void runFrictionModels(const std::string& root, const std::vector<Wrench>& wrenches) {
  const char* models[] = {"cone", "{type: pyramid, facets: 4, inner: true}", "{type: pyramid, facets: 4, inner: false}",
                          "{type: pyramid, facets: 8, inner: true}", "{type: pyramid, facets: 8, inner: false}"};
  std::printf("\n%-26s %-15s %6s %10s %10s %10s %7s %5s %9s %13s %15s   %s\n", "case", "friction", "rows", "median us",
              "p99 us", "max us", "iter", "max", "vs cone", "objective", "CoP to cone mm", "statuses");
  for (const char* name : {"double_support", "hands_and_feet"}) {
    const std::string path = root + "/examples/stacks/" + name + ".yaml";
    std::vector<double> cone_objective, cone_us;
    std::vector<std::vector<Vector2d>> cone_cops;
    for (const char* model : models) {
      Registries registries;
      cli::registerAllBuiltins(registries);
      Stack stack = stackWithFrictionModel(path, model, registries);
      const Program& program = *stack.program;
      Solution s = makeSolution(program);
      Figures f;
      std::vector<double> objective;
      std::vector<std::vector<Vector2d>> cops;
      WrenchRows rows(wrenches);
      solveSeries(stack, rows, s, [&](const SeriesRow& series_row) {
        ++f.statuses[toString(series_row.status)];
        f.us.push_back(s.solve_us);
        f.iterations.push_back(s.iterations);
        objective.push_back(series_row.status == Status::optimal ? s.objective : std::nan(""));
        std::vector<Vector2d> row;
        for (size_t c = 0; c < program.contacts().size(); ++c)
          if (program.contacts()[c].polygon()) row.push_back(s.contacts[c].cop);
        cops.push_back(row);
      });
      if (cone_us.empty()) cone_us = f.us, cone_objective = objective, cone_cops = cops;
      double relative = 0, distance = 0, farthest = 0;
      int compared = 0, cop_count = 0;
      for (size_t k = 0; k < wrenches.size(); ++k) {
        if (!(std::isfinite(objective[k]) && std::isfinite(cone_objective[k]))) continue;
        relative += (objective[k] - cone_objective[k]) / std::max(1.0, cone_objective[k]);
        ++compared;
        for (size_t c = 0; c < cops[k].size(); ++c) {
          if (!(cops[k][c].allFinite() && cone_cops[k][c].allFinite())) continue;
          const double d = 1e3 * (cops[k][c] - cone_cops[k][c]).norm();
          distance += d;
          farthest = std::max(farthest, d);
          ++cop_count;
        }
      }
      double mean_iterations = 0;
      int max_iterations = 0;
      for (int it : f.iterations) mean_iterations += it, max_iterations = std::max(max_iterations, it);
      mean_iterations /= static_cast<double>(std::max<size_t>(1, f.iterations.size()));
      char objective_text[32], cop_text[32];
      std::snprintf(objective_text, sizeof objective_text, "%+.2e", relative / std::max(1, compared));
      std::snprintf(cop_text, sizeof cop_text, "%.2f / %.1f", distance / std::max(1, cop_count), farthest);
      std::printf("%-26s %-15s %6zu %10.1f %10.1f %10.1f %7.2f %5d %8.2fx %13s %15s   %s\n",
                  (std::string("reaching/") + name).c_str(), program.contacts()[0].frictionModel().name().c_str(),
                  f.us.size(), percentile(f.us, 0.5), percentile(f.us, 0.99), percentile(f.us, 1.0), mean_iterations,
                  max_iterations, percentile(f.us, 0.5) / percentile(cone_us, 0.5), objective_text, cop_text,
                  statusText(f).c_str());
    }
  }
}

/// A bundled stack with the built-in plugins.
Stack builtinStack(const std::string& path) {
  static Registries registries = [] {
    Registries r;
    cli::registerAllBuiltins(r);
    return r;
  }();
  return loadStack(path, registries);
}

/// Foot CoPs (non-convex, ipopt) on every instance, against interior_point on Contact Vertices.
void runFootCops(const std::string& root, const std::vector<Wrench>& wrenches) {
  Stack foot_cops = builtinStack(root + "/examples/stacks/table1/foot_cops.yaml");
  Stack vertices = builtinStack(root + "/examples/stacks/double_support.yaml");
  Figures nlp, cv;
  Solution s = makeSolution(*foot_cops.program), v = makeSolution(*vertices.program);
  double total = 0;
  for (const Wrench& w : wrenches) {
    foot_cops.program->setWrench(w);
    ++nlp.statuses[toString(solveInstance(*foot_cops.program, *foot_cops.solver, s))];
    nlp.us.push_back(s.solve_us);
    nlp.iterations.push_back(s.iterations);
    total += s.solve_us;
    vertices.program->setWrench(w);
    ++cv.statuses[toString(solveInstance(*vertices.program, *vertices.solver, v))];
    cv.us.push_back(v.solve_us);
    cv.iterations.push_back(v.iterations);
  }
  printRow("reaching/foot_cops", "ipopt", nlp);
  printRow("reaching/double_support", "interior_point", cv);
  std::printf("%-26s Foot CoPs mean %.0f us; ratio of medians ipopt (Foot CoPs) / interior_point (CV) = %.0fx\n", "",
              total / static_cast<double>(std::max<size_t>(1, wrenches.size())), percentile(nlp.us, 0.5) / percentile(cv.us, 0.5));
}

/// The closed form's throughput: solver.solve() on the instances it answers,
/// in batches timed as a whole (a clock read per solve would cost more than it).
void runAnalytic(const std::string& root, const std::vector<Wrench>& wrenches) {
  Stack analytic = builtinStack(root + "/examples/stacks/table1/analytic.yaml");
  Stack vertices = builtinStack(root + "/examples/stacks/double_support.yaml");
  Program& program = *analytic.program;
  Solution s = makeSolution(program);
  std::vector<Wrench> answered;
  for (const Wrench& w : wrenches) {
    program.setWrench(w);
    analytic.solver->solve(s);
    if (isFeasible(s.status)) answered.push_back(w);
  }
  if (answered.empty()) return;
  std::vector<double> ns;
  double checksum = 0;
  for (int batch = 0; batch < 200; ++batch) {
    const auto start = std::chrono::steady_clock::now();
    for (const Wrench& w : answered) {
      program.setWrench(w);
      analytic.solver->solve(s);
      checksum += s.x[2];
    }
    const auto stop = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / static_cast<double>(answered.size()));
  }
  // interior_point on the same instances, for the ratio.
  Solution v = makeSolution(*vertices.program);
  std::vector<double> cv_us;
  for (const Wrench& w : answered) {
    vertices.program->setWrench(w);
    solveInstance(*vertices.program, *vertices.solver, v);
    cv_us.push_back(v.solve_us);
  }
  const double median = percentile(ns, 0.5);
  std::printf("%-26s %-15s %6zu  median %.1f ns per solve (batch p99 %.1f, max %.1f) = %.1f million solves/s on one "
              "core; %zu of %zu instances answered; interior_point (CV) median / analytic = %.0fx  [checksum %.0f]\n",
              "reaching/analytic", "analytic", answered.size(), median, percentile(ns, 0.99), percentile(ns, 1.0),
              1e3 / median, answered.size(), wrenches.size(), 1e3 * percentile(cv_us, 0.5) / median, checksum);
}

}  // namespace

int main(int argc, char** argv) {
  int stride = 10, rows = 0, passes = 1;
  std::string only;  // run only the cases whose name contains this
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--ipopt-stride") && i + 1 < argc) {
      stride = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--rows") && i + 1 < argc) {
      rows = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) {
      only = argv[++i];
    } else if (!std::strcmp(argv[i], "--passes") && i + 1 < argc && std::atoi(argv[i + 1]) >= 1) {
      passes = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: forcedist_bench [--ipopt-stride K] [--rows N] [--only TEXT] [--passes P]\n"
                   "  --ipopt-stride K  solve every K-th instance with ipopt too (0: never; default 10)\n"
                   "  --rows N          limit every series to N instances\n"
                   "  --only TEXT       run only the cases whose name contains TEXT\n"
                   "  --passes P        solve each interior_point series P times (fresh solver each time) and\n"
                   "                    also print each row's fastest pass (default 1)\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  try {
    const std::string root = FORCEDIST_SOURCE_DIR;
    std::vector<Wrench> reaching;
    for (const WrenchRow& row : readWrenchSeries(root + "/examples/motions/reaching.csv", Vector3d::Zero()))
      if (row.error.empty()) reaching.push_back(row.wrench);
    if (rows > 0 && static_cast<int>(reaching.size()) > rows) reaching.resize(rows);

    std::printf("%-26s %-15s %6s %10s %10s %10s %7s %5s   %s\n", "case", "solver", "rows", "median us", "p99 us",
                "max us", "iter", "max", "statuses");
    auto wanted = [&](const std::string& name) { return only.empty() || name.find(only) != std::string::npos; };
    for (const char* stack : {"double_support", "double_support_margin", "hands_and_feet"}) {
      if (!wanted(std::string("reaching/") + stack)) continue;
      Registries a, b;
      cli::registerAllBuiltins(a);
      cli::registerAllBuiltins(b);
      const std::string path = root + "/examples/stacks/" + stack + ".yaml";
      Stack reference = stackWithSolver(path, "ipopt", b);
      runCase(std::string("reaching/") + stack, [&] { return stackWithSolver(path, "interior_point", a); },
              [&] { return stackWithSolver(path, "interior_point, warm_start: false", a); }, reference, reaching,
              stride, passes);
    }
    for (int n : {2, 4, 8, 16}) {
      if (!wanted("sweep/" + std::to_string(n) + " contacts")) continue;
      Registries a, b;
      cli::registerAllBuiltins(a);
      cli::registerAllBuiltins(b);
      auto make_fast = [&] { return loadStackFromString(sweepStack(n, "interior_point"), "sweep.yaml", root, a); };
      auto make_cold = [&] {
        return loadStackFromString(sweepStack(n, "interior_point, warm_start: false"), "sweep.yaml", root, a);
      };
      Stack reference = loadStackFromString(sweepStack(n, "ipopt"), "sweep.yaml", root, b);
      const std::vector<Wrench> series = smoothSeries(*make_fast().program, rows > 0 ? rows : 2000);
      runCase("sweep/" + std::to_string(n) + " contacts", make_fast, make_cold, reference, series, stride, passes);
    }
    for (int vertices : {4, 6, 8}) {
      const std::string name = "margins/" + std::to_string(vertices) + "-gon feet";
      if (!wanted(name)) continue;
      Registries a, b;
      cli::registerAllBuiltins(a);
      cli::registerAllBuiltins(b);
      auto make = [&](const std::string& solver) {
        return [&, solver] {
          return loadStackFromString(polygonFeetMarginStack(vertices, solver), "margins.yaml", root, a);
        };
      };
      Stack reference = loadStackFromString(polygonFeetMarginStack(vertices, "ipopt"), "margins.yaml", root, b);
      runCase(name, make("interior_point"), make("interior_point, warm_start: false"), reference, reaching, stride,
              passes);
    }
    if (wanted("reaching/foot_cops")) runFootCops(root, reaching);
    if (wanted("reaching/analytic")) runAnalytic(root, reaching);
    if (wanted("friction")) runFrictionModels(root, reaching);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forcedist_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
