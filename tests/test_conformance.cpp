// The conformance kit (forcedist/testing/conformance.hpp): every built-in
// plugin passes it, and a deliberately broken term or solver fails it with
// the check that caught it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>

#include "forcedist/contact_selection.hpp"
#include "forcedist/testing/conformance.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

CommandResult runCli(const std::string& args) {
  CommandResult r;
  FILE* pipe = popen((std::string(FORCEDIST_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

bool anyFailureMentions(const conformance::PluginReport& report, const std::string& text) {
  for (const std::string& f : report.failures)
    if (f.find(text) != std::string::npos) return true;
  return false;
}

/// Σ fx² over every contact's forces, with one defect switched on.
enum class Defect { none, wrong_gradient, false_convexity, false_quadratic, short_pattern };

class BrokenBinding final : public TermBinding {
 public:
  BrokenBinding(Defect defect, std::vector<ContactSlice> slices) : defect_(defect), slices_(std::move(slices)) {}
  bool isQuadratic() const override { return defect_ != Defect::false_convexity; }
  bool isConvex() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override {
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < (defect_ == Defect::short_pattern ? 1 : s.num_forces); ++j) {  // short: misses the other forces
        const int k = s.force(j);
        entries.emplace_back(k, k);
        if (defect_ == Defect::short_pattern) continue;
        entries.emplace_back(k + 1, k + 1);
        entries.emplace_back(k, k + 1);
      }
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < s.num_forces; ++j) {
        const int k = s.force(j);
        switch (defect_) {
          case Defect::false_convexity:  // fx · fy: indefinite
            value += x[k] * x[k + 1];
            if (gradient) (*gradient)[k] = x[k + 1], (*gradient)[k + 1] = x[k];
            if (hessian) (*hessian)(k, k + 1) = (*hessian)(k + 1, k) = 1;
            break;
          case Defect::false_quadratic:  // fx⁴ / 4, said to be quadratic
            value += 0.25 * std::pow(x[k], 4);
            if (gradient) (*gradient)[k] = std::pow(x[k], 3);
            if (hessian) (*hessian)(k, k) = 3 * x[k] * x[k];
            break;
          default:
            value += x[k] * x[k];
            if (gradient) (*gradient)[k] = (defect_ == Defect::wrong_gradient ? 2.2 : 2.0) * x[k];
            if (hessian) (*hessian)(k, k) = 2;
        }
      }
    return true;
  }

 private:
  Defect defect_;
  std::vector<ContactSlice> slices_;
};

class BrokenTerm final : public ObjectiveTerm {
 public:
  explicit BrokenTerm(Defect defect) : defect_(defect) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    return std::make_shared<BrokenBinding>(defect_, bindEveryContact(binder));
  }

 private:
  Defect defect_;
};

/// Σ (fx − τ̃₀)² over every force, τ̃₀ the robot instance's first generalized
/// force (kept in its workspace); `forgets` leaves τ̃₀ out of the gradient,
/// which only an instance with τ̃₀ ≠ 0 shows.
struct FirstTorque final : TermWorkspace {
  double tau0 = 0;
};

class TorqueReadingBinding final : public TermBinding {
 public:
  TorqueReadingBinding(bool forgets, std::vector<ContactSlice> slices) : forgets_(forgets), slices_(std::move(slices)) {}
  void hessianPattern(HessianPattern& entries) const override {
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < s.num_forces; ++j) entries.emplace_back(s.force(j), s.force(j));
  }
  std::unique_ptr<TermWorkspace> makeWorkspace() const override { return std::make_unique<FirstTorque>(); }
  void updateWorkspace(const TermInstance& instance, TermWorkspace& workspace) const noexcept override {
    static_cast<FirstTorque&>(workspace).tau0 = instance.program.robotInstance().tau[0];
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian,
              TermWorkspace* workspace) const override {
    if (!workspace) return false;
    const double tau0 = static_cast<const FirstTorque*>(workspace)->tau0;
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < s.num_forces; ++j) {
        const int k = s.force(j);
        value += (x[k] - tau0) * (x[k] - tau0);
        if (gradient) (*gradient)[k] = 2 * (x[k] - (forgets_ ? 0.0 : tau0));
        if (hessian) (*hessian)(k, k) = 2;
      }
    return true;
  }

 private:
  bool forgets_;
  std::vector<ContactSlice> slices_;
};

class TorqueReadingTerm final : public ObjectiveTerm {
 public:
  explicit TorqueReadingTerm(bool forgets) : forgets_(forgets) {}
  bool needsRobot() const override { return true; }

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    return std::make_shared<TorqueReadingBinding>(forgets_, bindEveryContact(binder));
  }

 private:
  bool forgets_;
};

/// interior_point's answer, spoiled in one way.
enum class WrongAnswer { zero_forces, calls_feasible_infeasible, calls_pulling_optimal, not_the_optimum, gives_up };

class BrokenSolver final : public Solver {
 public:
  BrokenSolver(std::unique_ptr<Solver> inner, WrongAnswer wrong) : inner_(std::move(inner)), wrong_(wrong) {}
  SolverCapabilities capabilities() const override { return inner_->capabilities(); }
  std::string whyNotApplicable(const Program& program) const override { return inner_->whyNotApplicable(program); }
  void doSetup(const Program& program) override { inner_->setup(program); }
  void doSolve(const Program& program, Solution& s) noexcept override {
    inner_->solve(s);
    switch (wrong_) {
      case WrongAnswer::zero_forces:
        s.x.setZero();
        break;
      case WrongAnswer::calls_feasible_infeasible:
        if (s.status == Status::optimal) s.status = Status::infeasible;
        break;
      case WrongAnswer::calls_pulling_optimal:
        if (s.status == Status::infeasible) s.status = Status::optimal, s.has_certificate = false;
        break;
      case WrongAnswer::gives_up:
        s.status = Status::numerical_error;
        break;
      case WrongAnswer::not_the_optimum:
        // Every force's shear grown by 5 %: the wrench is missed a little and the KKT conditions a lot.
        for (const ForceBlock& f : program.forces()) s.x.segment<2>(f.offset) *= 1.05;
        break;
    }
  }

 private:
  std::unique_ptr<Solver> inner_;
  WrongAnswer wrong_;
};

}  // namespace

TEST(Conformance, EveryBuiltInPluginPasses) {
  Registries registries = test::builtinRegistries();
  const std::vector<conformance::PluginReport> reports = conformance::checkRegistries(registries);
  ASSERT_EQ(reports.size(),
            registries.contacts.names().size() + registries.objectives.names().size() + registries.solvers.names().size());
  for (const conformance::PluginReport& report : reports) {
    EXPECT_TRUE(report.passed()) << conformance::describe(report);
    // Nothing is left unchecked without a reason.
    if (report.checks == 0) {
      EXPECT_FALSE(report.skipped.empty()) << report.name;
    }
  }
}

TEST(Conformance, ATermWithAWrongGradientOrAFalseClaimFails) {
  const struct {
    Defect defect;
    const char* caught_by;
  } cases[] = {
      {Defect::wrong_gradient, "gradient differs from finite differences"},
      {Defect::false_convexity, "says it is convex, but its Hessian has a negative eigenvalue"},
      {Defect::false_quadratic, "says it is quadratic, but its Hessian changes"},
      {Defect::short_pattern, "has a Hessian entry outside its declared pattern"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.caught_by);
    Registries registries = test::builtinRegistries();
    TermPlugin plugin;
    plugin.name = "broken";
    plugin.doc = "a deliberately broken term";
    const Defect defect = c.defect;
    plugin.build = [defect](const Params&) { return std::make_shared<BrokenTerm>(defect); };
    registries.objectives.add(plugin);
    const conformance::PluginReport report = conformance::checkTermPlugin(registries, "broken");
    EXPECT_FALSE(report.passed());
    EXPECT_TRUE(anyFailureMentions(report, c.caught_by)) << conformance::describe(report);
  }
  // The same term without its defect passes.
  Registries registries = test::builtinRegistries();
  TermPlugin plugin;
  plugin.name = "sound";
  plugin.build = [](const Params&) { return std::make_shared<BrokenTerm>(Defect::none); };
  registries.objectives.add(plugin);
  const conformance::PluginReport report = conformance::checkTermPlugin(registries, "sound");
  EXPECT_TRUE(report.passed()) << conformance::describe(report);
  EXPECT_GT(report.checks, 0);
}

// A term that reads the robot's state is checked on the kit's robot, in an
// instance of its own: one whose gradient forgets that state fails.
TEST(Conformance, ATermThatNeedsARobotIsCheckedOnTheKitsRobot) {
  for (const bool forgets : {false, true}) {
    SCOPED_TRACE(forgets ? "forgets the state" : "sound");
    Registries registries = test::builtinRegistries();
    TermPlugin plugin;
    plugin.name = "robot_term";
    plugin.build = [forgets](const Params&) { return std::make_shared<TorqueReadingTerm>(forgets); };
    registries.objectives.add(plugin);
    const conformance::PluginReport report = conformance::checkTermPlugin(registries, "robot_term");
    EXPECT_GT(report.checks, 0);
    EXPECT_EQ(report.passed(), !forgets) << conformance::describe(report);
    if (forgets) {
      EXPECT_TRUE(anyFailureMentions(report, "on the kit's robot")) << conformance::describe(report);
    }
  }
  // And joint_torque is checked, not skipped, on the contacts it takes.
  Registries registries = test::builtinRegistries();
  const conformance::PluginReport report = conformance::checkTermPlugin(registries, "joint_torque");
  EXPECT_TRUE(report.passed()) << conformance::describe(report);
  EXPECT_GT(report.checks, 0);
}

TEST(Conformance, ASolverWithAWrongAnswerFails) {
  const struct {
    WrongAnswer wrong;
    const char* caught_by;
  } cases[] = {
      {WrongAnswer::zero_forces, "misses the wrench"},
      {WrongAnswer::calls_feasible_infeasible, "called infeasible"},
      {WrongAnswer::calls_pulling_optimal, "pulling wrench 0: answered optimal"},
      {WrongAnswer::not_the_optimum, "KKT residual"},
      {WrongAnswer::gives_up, "feasible wrench 0: numerical_error"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.caught_by);
    Registries registries = test::builtinRegistries();
    SolverPlugin plugin;
    plugin.name = "broken";
    plugin.doc = "interior_point with a wrong answer";
    const WrongAnswer wrong = c.wrong;
    const SolverPlugin inner = registries.solvers.get("interior_point");
    plugin.build = [wrong, inner](const Params&) -> std::unique_ptr<Solver> {
      return std::make_unique<BrokenSolver>(inner.build(test::defaultParams(inner.params)), wrong);
    };
    registries.solvers.add(plugin);
    conformance::ConformanceOptions options;
    options.feasible_wrenches = 10;
    options.infeasible_wrenches = 5;
    const conformance::PluginReport report = conformance::checkSolverPlugin(registries, "broken", options);
    EXPECT_FALSE(report.passed());
    EXPECT_TRUE(anyFailureMentions(report, c.caught_by)) << conformance::describe(report);
  }
}

TEST(Conformance, TheCommandLineRunsTheKitOnALoadedPlugin) {
  const std::string library = std::string(FORCEDIST_TEST_PLUGIN_DIR) + "/libforcedist_shear_penalty.so";
  const CommandResult r = runCli("conformance --load " + library + " --only shear_penalty --only point");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PASS term shear_penalty"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("PASS contact point"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 plugins passed, 0 failed"), std::string::npos) << r.output;
  const CommandResult unknown = runCli("conformance --only no_such_plugin");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no contact, term or solver plugin is named 'no_such_plugin'"), std::string::npos)
      << unknown.output;
}
