// Assembly of what terms declare: auxiliary variables and linear constraints
// get global indices, and the solver honours them.
#include <gtest/gtest.h>

#include "forcedist/certificates.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

// Minimises t² + ε||f||² with fz_j ≤ t for every force of every contact: the
// largest vertex load, through one auxiliary variable and one row per force.
class PeakLoadBinding final : public TermBinding {
 public:
  PeakLoadBinding(int forces, int peak) : forces_(forces), peak_(peak) {}
  void hessianPattern(HessianPattern& entries) const override {
    for (int i = 0; i < 3 * forces_; ++i) entries.emplace_back(i, i);
    entries.emplace_back(peak_, peak_);
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* g, TermHessian* H, TermWorkspace*) const override {
    const double eps = 1e-6;
    value = x[peak_] * x[peak_] + eps * x.head(3 * forces_).squaredNorm();
    if (g) {
      g->setZero();
      g->head(3 * forces_) = 2 * eps * x.head(3 * forces_);
      (*g)[peak_] = 2 * x[peak_];
    }
    if (H) {
      H->setZero();
      for (int i = 0; i < 3 * forces_; ++i) (*H)(i, i) = 2 * eps;
      (*H)(peak_, peak_) = 2;
    }
    return true;
  }

 private:
  int forces_, peak_;
};

class PeakLoad final : public ObjectiveTerm {
 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    std::vector<int> offsets;
    int forces = 0;
    for (size_t c = 0; c < binder.contacts().size(); ++c) {
      offsets.push_back(binder.useContactForces(static_cast<int>(c)));
      forces += binder.contacts()[c].numForces();
    }
    const int peak = binder.addAuxiliary("peak");
    for (size_t c = 0; c < offsets.size(); ++c)
      for (int j = 0; j < binder.contacts()[c].numForces(); ++j)
        binder.addLinearConstraint({offsets[c] + 3 * j + 2, peak}, {1.0, -1.0}, ConstraintSense::less_equal, 0.0);
    return std::make_shared<PeakLoadBinding>(forces, peak);
  }
};

}  // namespace

TEST(Program, TermAuxiliariesAndConstraintsAreAssembledAndSolved) {
  Registries registries = test::builtinRegistries();
  Stack base = test::stackFromYaml(R"(
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives: [{type: force_norm, weight: 0}]
)", registries);
  std::vector<TermItem> terms = {{"peak", "peak_load", 1.0, std::make_shared<PeakLoad>()}};
  Program program(base.program->contacts(), terms);
  ASSERT_EQ(program.numVariables(), 13);  // 4 vertex forces and the peak
  EXPECT_EQ(program.variableNames().back(), "peak.peak");
  ASSERT_EQ(program.inequalities().size(), 4u);
  EXPECT_EQ(program.inequalities()[2].indices, (std::vector<int>{8, 12}));
  EXPECT_TRUE(program.inequalities()[2].from_term);

  auto solver = registries.solvers.get("ipopt").build([&] {
    Params p;
    for (const ParamSpec& spec : registries.solvers.get("ipopt").params) p.set(spec.name, spec.default_value);
    return p;
  }());
  solver->setup(program);
  Solution s = makeSolution(program);
  Wrench w;
  w.force = Vector3d(0, 0, 400);  // through the centre: every vertex carries 100 N
  program.setWrench(w);
  ASSERT_EQ(solveInstance(program, *solver, s), Status::optimal) << s.reason;
  EXPECT_NEAR(s.x[12], 100.0, 1e-6);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(s.x[3 * j + 2], 100.0, 1e-6);
  // Every row is tight; stationarity in the peak says 2 t = Σ z_k (the
  // individual z_k are not unique: the wrench rows absorb part of them).
  for (int k = 0; k < 4; ++k) EXPECT_GE(s.inequality_dual[k], -1e-9);
  EXPECT_NEAR(s.inequality_dual.sum(), 2 * s.x[12], 1e-6);
  Program::Workspace ws = program.makeWorkspace();
  VectorXd scratch;
  EXPECT_LE(kktResiduals(program, s, ws, scratch).max(), 1e-6);
}

// An infeasible row is blamed on what makes it infeasible: a stack with a
// normal-force bound still says "pulls", "shear" or "ZMP" when those are the
// cause, and "bounds" only when the wrench fits the contacts but not the bounds.
TEST(Program, InfeasibleRowsNameTheirCauseWhateverTheBounds) {
  Registries registries = test::builtinRegistries();
  for (const char* solver : {"interior_point", "ipopt"}) {
    SCOPED_TRACE(solver);
    Stack stack = test::stackFromYaml(std::string(R"(
contacts:
  - {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.5, max_normal_force: 400}
  - {name: right, type: polygon, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.5, max_normal_force: 400}
objectives:
  - {type: force_norm}
solver: {type: )") + solver + "}\n", registries);
    Program& program = *stack.program;
    Solution solution = makeSolution(program);
    struct Case {
      Vector3d force, moment;
      const char* cause;
    };
    const Case cases[] = {
        {{0, 0, -100}, {0, 0, 0}, "pulls away"},
        {{300, 0, 400}, {0, 0, 0}, "shear beyond friction"},
        {{0, 0, 400}, {0, 200, 0}, "ZMP lies outside"},           // 0.5 m ahead of 0.1 m half-length feet
        {{0, 0, 1000}, {0, 0, 0}, "normal-force bounds"},          // two feet, 400 N each at most
    };
    for (const Case& c : cases) {
      SCOPED_TRACE(c.cause);
      Wrench w;
      w.force = c.force;
      w.moment = c.moment;
      program.setWrench(w);
      ASSERT_EQ(solveInstance(program, *stack.solver, solution), Status::infeasible);
      ASSERT_NE(solution.reason, nullptr);
      EXPECT_NE(std::string(solution.reason).find(c.cause), std::string::npos) << solution.reason;
    }
  }
}

// A certificate moved to another moment point pairs with the wrench written
// about that point as the original pairs with the program's own: for every
// x, y'ᵀ(W_p(x) − w_p) = yᵀ(W(x) − w) / ||·||, so it proves the same thing.
TEST(Certificates, MovedToTheWrenchsReferencePointTheyPairWithTheWrenchAsWritten) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml(
      "contacts:\n"
      "  - {name: a, type: polygon, position: [0.1, 0.2, 0], rectangle: [0.2, 0.1], friction: 0.7}\n"
      "  - {name: b, type: point, position: [0.4, -0.3, 0.9], rpy: [0.3, 0, 0.2], friction: 0.5}\n"
      "objectives: [{type: force_norm}]\n",
      registries);
  Program& program = *stack.program;
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  int finite = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Wrench w;
    w.force = Vector3d(g(rng), g(rng), g(rng)) * 100;
    w.moment = Vector3d(g(rng), g(rng), g(rng)) * 30;
    w.reference_point = Vector3d(g(rng), g(rng), g(rng)) * 3;
    program.setWrench(w);
    // Half the directions near 'push up' (finite margins), half anywhere (mostly −inf).
    Vector6d y;
    for (int i = 0; i < 6; ++i) y[i] = (trial % 2 ? 1.0 : 0.05) * g(rng);
    if (trial % 2 == 0) y[2] += 1;
    const Vector6d moved = certificateAbout(program, y, w.reference_point);
    EXPECT_NEAR(moved.norm(), 1.0, 1e-15);
    const double scale = moved.tail<3>().norm() / y.tail<3>().norm();  // y' = scale · (moved y)
    VectorXd x(program.numVariables());
    for (int i = 0; i < x.size(); ++i) x[i] = 50 * g(rng);
    const Vector6d about_moment_point = program.wrenchOf(x);
    Vector6d about_reference = about_moment_point;  // the contacts' wrench about the user's point
    about_reference.tail<3>() +=
        (program.momentPoint() - w.reference_point).cross(Vector3d(about_moment_point.head<3>()));
    Vector6d written;
    written << w.force, w.moment;
    const double original = y.dot(about_moment_point - program.wrenchTarget());
    const double at_reference = moved.dot(about_reference - written);
    EXPECT_NEAR(at_reference, scale * original, 1e-9 * std::max(1.0, std::abs(scale * original)));
    // The margin's sign is the certificate's, whichever point it is given about.
    const double margin = infeasibilityMargin(program, y);
    const double margin_about = infeasibilityMarginAbout(program, moved, w.reference_point);
    if (std::isinf(margin)) {
      EXPECT_EQ(margin_about, margin);
    } else {
      EXPECT_NEAR(margin_about, scale * margin, 1e-9 * std::max(1.0, std::abs(scale * margin)));
      ++finite;
    }
  }
  EXPECT_GE(finite, 20);
}

// One term, many programs: binding leaves the term as it was, so the same
// term object binds to programs over different contacts (contact switching
// does) and each binding keeps its own layout.
TEST(TermBinding, OneTermBindsToProgramsOverDifferentContacts) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: ankle_effort}]\n",
                                    registries);
  const std::shared_ptr<const ObjectiveTerm> term = stack.program->terms()[0].term;
  const std::vector<ContactModel> both = stack.program->contacts();
  const std::vector<ContactModel> one(both.begin(), both.begin() + 1);
  Program two_feet(both, {TermItem("effort", "ankle_effort", 1.0, term)});
  Program one_foot(one, {TermItem("effort", "ankle_effort", 1.0, term)});
  ASSERT_EQ(two_feet.terms()[0].binding->localSize(), 2 * one_foot.terms()[0].binding->localSize());
  // The two-foot binding evaluates the same after the one-foot one was made:
  // the sum of one foot's value at each foot's forces.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(1.0, 100.0);
  VectorXd x(two_feet.numVariables());
  for (int i = 0; i < x.size(); ++i) x[i] = u(rng);
  const int half = one_foot.numVariables();
  Program::Workspace ws2 = two_feet.makeWorkspace(), ws1 = one_foot.makeWorkspace();
  double both_value = 0, left = 0, right = 0;
  ASSERT_TRUE(two_feet.evalObjective(x, ws2, both_value, nullptr, nullptr));
  ASSERT_TRUE(one_foot.evalObjective(x.head(half), ws1, left, nullptr, nullptr));
  Program right_foot(std::vector<ContactModel>(both.begin() + 1, both.end()), {TermItem("effort", "ankle_effort", 1.0, term)});
  Program::Workspace ws3 = right_foot.makeWorkspace();
  ASSERT_TRUE(right_foot.evalObjective(x.tail(half), ws3, right, nullptr, nullptr));
  EXPECT_NEAR(both_value, left + right, 1e-12 * both_value);
}

// Per-instance numbers live in the evaluator's workspace and follow the
// instance: force_rate penalises the change from the previous answer as soon
// as it is set, in a workspace made before, and in one made after.
TEST(TermBinding, WorkspacesFollowThePreviousAnswer) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: force_rate}]\n",
                                    registries);
  Program& program = *stack.program;
  VectorXd x = VectorXd::LinSpaced(program.numVariables(), 1.0, 24.0), previous = 0.5 * x;
  Program::Workspace before = program.makeWorkspace();
  double value = 0;
  ASSERT_TRUE(program.evalObjective(x, before, value, nullptr, nullptr));
  EXPECT_NEAR(value, x.squaredNorm(), 1e-9);  // no previous answer yet: zero
  program.setPreviousAnswer(previous);
  ASSERT_TRUE(program.evalObjective(x, before, value, nullptr, nullptr));
  EXPECT_NEAR(value, (x - previous).squaredNorm(), 1e-9);
  Program::Workspace after = program.makeWorkspace();
  ASSERT_TRUE(program.evalObjective(x, after, value, nullptr, nullptr));
  EXPECT_NEAR(value, (x - previous).squaredNorm(), 1e-9);
  // The binding needs its workspace: without one it reports a failure, not a guess.
  const TermBinding& binding = *program.terms()[0].binding;
  EXPECT_FALSE(binding.eval(x, value, nullptr, nullptr, nullptr));
}

// The program is given to a solver once, at setup: a solver asked about
// another program, or never set up, answers invalid_input and says so
// instead of reading a program it was not built for.
TEST(SolverContract, ASolverAnswersOnlyTheProgramItWasSetUpFor) {
  Registries registries = test::builtinRegistries();
  Stack a = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: ankle_effort}]\n", registries);
  Stack b = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives: [{type: ankle_effort}]\n", registries);
  Wrench w;
  w.force = Vector3d(0, 0, 600);
  a.program->setWrench(w);
  b.program->setWrench(w);
  Solution solution = makeSolution(*a.program);
  EXPECT_EQ(solveInstance(*b.program, *a.solver, solution), Status::invalid_input);
  EXPECT_NE(std::string(solution.reason).find("set up for another program"), std::string::npos) << solution.reason;
  EXPECT_EQ(solveInstance(*a.program, *a.solver, solution), Status::optimal);
  auto fresh = registries.solvers.get("interior_point").build(test::defaultParams(registries.solvers.get("interior_point").params));
  EXPECT_EQ(fresh->program(), nullptr);
  fresh->solve(solution);
  EXPECT_EQ(solution.status, Status::invalid_input);
  fresh->setup(*b.program);
  EXPECT_EQ(fresh->program(), b.program.get());
  EXPECT_EQ(solveInstance(*b.program, *fresh, solution), Status::optimal);
}
