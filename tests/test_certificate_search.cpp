// The certificate search solveInstance shares among solvers: a row a solver
// leaves without an answer is proven infeasible when it is, whatever solver
// it was, and is left as the solver said when it is not.
#include <gtest/gtest.h>

#include <cmath>

#include "forcedist/certificate_search.hpp"
#include "forcedist/certificates.hpp"
#include "test_support.hpp"

#include "allocation_counter.hpp"  // (last: it replaces malloc and operator new)

using namespace forcedist;

namespace {

/// A solver that never answers: what a solver's failure looks like to solveInstance.
class FailingSolver final : public Solver {
 public:
  explicit FailingSolver(Status status, bool real_time = false) : status_(status), real_time_(real_time) {}
  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.real_time = real_time_;
    return c;
  }

 protected:
  void doSetup(const Program&) override {}
  void doSolve(const Program&, Solution& solution) noexcept override {
    solution.status = status_;
    solution.reason = "the test solver never answers";
    solution.x.setConstant(std::nan(""));
  }

 private:
  Status status_;
  bool real_time_;
};

Stack twoFeet(Registries& registries, const std::string& extra_objective = "") {
  return test::stackFromYaml("contacts:\n" + test::twoFeetContacts() + "objectives:\n  - {type: ankle_effort}\n" +
                                 extra_objective + "solver: {type: interior_point}\n",
                             registries);
}

Wrench standing(const Vector3d& force, const Vector3d& moment = Vector3d::Zero()) {
  Wrench w;
  w.force = force;
  w.moment = moment;
  return w;
}

}  // namespace

TEST(CertificateSearch, ARowNoSolverAnsweredIsProvenInfeasibleWhenItIs) {
  Registries registries = test::builtinRegistries();
  Stack stack = twoFeet(registries);
  Program& program = *stack.program;
  struct Row {
    Wrench wrench;
    const char* cause;
  };
  const Row rows[] = {
      {standing(Vector3d(0, 0, -100)), "pulls away"},                        // pulling
      {standing(Vector3d(600, 0, 700)), "shear beyond friction"},            // |f_xy| > μ f_z
      {standing(Vector3d(0, 0, 700), Vector3d(0, -700 * 0.3, 0)), "ZMP"},  // ZMP 30 cm ahead of the feet
  };
  for (Status failure : {Status::numerical_error, Status::max_iterations, Status::infeasible}) {
    FailingSolver solver(failure);
    solver.setup(program);
    for (const Row& row : rows) {
      SCOPED_TRACE(std::string(toString(failure)) + ", " + row.cause);
      program.setWrench(row.wrench);
      Solution s = makeSolution(program);
      EXPECT_EQ(solveInstance(program, solver, s), Status::infeasible);
      ASSERT_TRUE(s.has_certificate);
      EXPECT_NEAR(s.certificate.norm(), 1.0, 1e-12);
      EXPECT_GT(infeasibilityMargin(program, s.certificate), 0.0);
      EXPECT_NE(std::string(s.reason).find(row.cause), std::string::npos) << s.reason;
      EXPECT_TRUE(s.x.allFinite());
    }
  }
}

// A real-time solver's max_iterations is its budget running out (a
// controller's time slice): the search does not extend it. Its failures are
// still searched.
TEST(CertificateSearch, ARealTimeSolversSpentBudgetIsNotExtended) {
  Registries registries = test::builtinRegistries();
  Stack stack = twoFeet(registries);
  Program& program = *stack.program;
  program.setWrench(standing(Vector3d(0, 0, -100)));
  FailingSolver budgeted(Status::max_iterations, true), failing(Status::numerical_error, true);
  budgeted.setup(program);
  failing.setup(program);
  Solution s = makeSolution(program);
  EXPECT_EQ(solveInstance(program, budgeted, s), Status::max_iterations);
  EXPECT_FALSE(s.has_certificate);
  EXPECT_EQ(solveInstance(program, failing, s), Status::infeasible);
  EXPECT_TRUE(s.has_certificate);
}

TEST(CertificateSearch, AFeasibleRowKeepsTheSolversStatus) {
  Registries registries = test::builtinRegistries();
  Stack stack = twoFeet(registries);
  Program& program = *stack.program;
  program.setWrench(standing(Vector3d(30, -20, 700), Vector3d(5, 10, 1)));
  EXPECT_FALSE(searchCertificate(program).found);
  for (Status failure : {Status::numerical_error, Status::max_iterations}) {
    FailingSolver solver(failure);
    solver.setup(program);
    Solution s = makeSolution(program);
    EXPECT_EQ(solveInstance(program, solver, s), failure);
    EXPECT_FALSE(s.has_certificate);
    EXPECT_EQ(std::string(s.reason), "the test solver never answers");
  }
}

// A wrench slack makes every wrench reachable, and a surface contact's
// moments come from CoP variables the closed-form margin does not model:
// neither is searched.
TEST(CertificateSearch, ProgramsWithoutAClosedFormMarginAreNotSearched) {
  Registries registries = test::builtinRegistries();
  Stack tracking = twoFeet(registries, "  - {type: wrench_tracking, weight: 100}\n");
  ASSERT_TRUE(tracking.program->hasWrenchSlack());
  Stack surface = test::stackFromYaml(
      "contacts:\n"
      "  - {name: left_foot, type: surface, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7,"
      " effort_point: [0, 0, 0.08]}\n"
      "  - {name: right_foot, type: surface, position: [0, -0.1, 0], rectangle: [0.22, 0.12], friction: 0.7,"
      " effort_point: [0, 0, 0.08]}\n"
      "objectives:\n  - {type: ankle_effort}\nsolver: {type: ipopt}\n",
      registries);
  for (Program* program : {tracking.program.get(), surface.program.get()}) {
    program->setWrench(standing(Vector3d(0, 0, -100)));
    FailingSolver solver(Status::numerical_error);
    solver.setup(*program);
    Solution s = makeSolution(*program);
    EXPECT_EQ(solveInstance(*program, solver, s), Status::numerical_error);
    EXPECT_FALSE(s.has_certificate);
  }
}

TEST(CertificateSearch, SearchesWithoutAllocatingAndWithinItsSteps) {
  Registries registries = test::builtinRegistries();
  Stack stack = twoFeet(registries);
  Program& program = *stack.program;
  program.setWrench(standing(Vector3d(0, 0, 700), Vector3d(0, 0.2 * 700, 0)));  // ZMP 20 cm behind the feet
  allocations = 0;
  counting = true;
  const CertificateSearchResult infeasible = searchCertificate(program);
  program.setWrench(standing(Vector3d(0, 0, 700)));
  const CertificateSearchResult feasible = searchCertificate(program);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(infeasible.found);
  EXPECT_GT(infeasible.margin, 0.0);
  EXPECT_LE(infeasible.steps, kCertificateSearchSteps);
  EXPECT_FALSE(feasible.found);
  EXPECT_LE(feasible.steps, kCertificateSearchSteps);
}
