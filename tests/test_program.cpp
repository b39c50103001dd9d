// Assembly of what terms declare: auxiliary variables and linear constraints
// get global indices, and the solver honours them.
#include <gtest/gtest.h>

#include "forcedist/certificates.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

// Minimises t² + ε||f||² with fz_j ≤ t for every force of every contact: the
// largest vertex load, through one auxiliary variable and one row per force.
class PeakLoad final : public ObjectiveTerm {
 protected:
  void doBind(TermBinder& binder) override {
    std::vector<int> offsets;
    for (size_t c = 0; c < binder.contacts().size(); ++c) {
      offsets.push_back(binder.useContactForces(static_cast<int>(c)));
      forces_ += binder.contacts()[c].numForces();
    }
    peak_ = binder.addAuxiliary("peak");
    for (size_t c = 0; c < offsets.size(); ++c)
      for (int j = 0; j < binder.contacts()[c].numForces(); ++j)
        binder.addLinearConstraint({offsets[c] + 3 * j + 2, peak_}, {1.0, -1.0},
                                   ConstraintSense::less_equal, 0.0);
  }
  bool doEval(const VectorXd& x, double& value, VectorXd* g, MatrixXd* H) const override {
    const double eps = 1e-6;
    value = x[peak_] * x[peak_] + eps * x.head(3 * forces_).squaredNorm();
    if (g) {
      g->setZero();
      g->head(3 * forces_) = 2 * eps * x.head(3 * forces_);
      (*g)[peak_] = 2 * x[peak_];
    }
    if (H) {
      H->setZero();
      H->diagonal().head(3 * forces_).setConstant(2 * eps);
      (*H)(peak_, peak_) = 2;
    }
    return true;
  }

 private:
  int forces_ = 0, peak_ = -1;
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
