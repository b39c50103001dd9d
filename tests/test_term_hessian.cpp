// TermHessian: a term's Hessian kept as the dense blocks its pattern implies
// (one per contact for the per-contact terms), written in local indices.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "forcedist/program.hpp"
#include "forcedist/term_hessian.hpp"
#include "test_support.hpp"

using namespace forcedist;

TEST(TermHessian, BlocksAreThePatternsCoupledRuns) {
  // (0, 1) couple; 3–5 through (3, 5) and (4, 4); 8 alone; 2, 6, 7 and 9 have no entry.
  const TermHessian H(10, {{0, 0}, {1, 0}, {1, 1}, {3, 5}, {4, 4}, {8, 8}});
  ASSERT_EQ(H.ranges().size(), 3u);
  EXPECT_EQ(H.ranges()[0].offset, 0);
  EXPECT_EQ(H.ranges()[0].size, 2);
  EXPECT_EQ(H.ranges()[1].offset, 3);
  EXPECT_EQ(H.ranges()[1].size, 3);
  EXPECT_EQ(H.ranges()[2].offset, 8);
  EXPECT_EQ(H.ranges()[2].size, 1);
  EXPECT_EQ(H.storageSize(), 4 + 9 + 1);
  for (int i : {2, 6, 7, 9}) EXPECT_EQ(H.blockOf(i), -1) << i;
  EXPECT_EQ(H.storageIndex(0, 3), -1);
  EXPECT_EQ(H.storageIndex(5, 3), H.ranges()[1].storage + 2);  // column-major within its block
  EXPECT_THROW(TermHessian(4, {{0, 4}}), std::out_of_range);
  EXPECT_THROW(TermHessian(4, {{-1, 0}}), std::out_of_range);
}

TEST(TermHessian, WritesInLocalIndicesLandWhereTheDenseMatrixHasThem) {
  TermHessian H(12, {{0, 5}, {6, 11}});  // two 6 × 6 blocks
  MatrixXd expected = MatrixXd::Zero(12, 12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  H.setZero();
  const Eigen::Matrix3d a = Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
  H.block<3, 3>(7, 8) = a;
  expected.block<3, 3>(7, 8) = a;
  const MatrixXd b = MatrixXd::NullaryExpr(4, 2, [&](Eigen::Index, Eigen::Index) { return u(rng); });
  H.block(1, 3, 4, 2) += b;
  expected.block(1, 3, 4, 2) += b;
  H(5, 0) = 2.5;
  expected(5, 0) = 2.5;
  EXPECT_FALSE(H.wroteOutside());
  EXPECT_EQ(H.toDense(), expected);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) EXPECT_EQ(H.coeff(i, j), expected(i, j)) << i << ", " << j;
}

TEST(TermHessian, AWriteOutsideTheBlocksIsCaughtAndChangesNothing) {
  TermHessian H(8, {{0, 2}, {4, 7}});
  H.setZero();
  H(1, 5) = 7;  // across two blocks
  EXPECT_TRUE(H.wroteOutside());
  EXPECT_EQ(H.toDense(), MatrixXd::Zero(8, 8));
  H.setZero();
  EXPECT_FALSE(H.wroteOutside());
  H.block(2, 2, 3, 3).setOnes();  // 2–4 straddles the end of the first block
  EXPECT_TRUE(H.wroteOutside());
  EXPECT_EQ(H.toDense(), MatrixXd::Zero(8, 8));
  H.setZero();
  H(3, 3) = 1;  // 3 is in no block
  EXPECT_TRUE(H.wroteOutside());
}

namespace {

/// Σ x_i² over its variables, declaring only the first half of its diagonal when `short_pattern`.
class DiagonalBinding final : public TermBinding {
 public:
  DiagonalBinding(int size, bool short_pattern) : size_(size), short_(short_pattern) {}
  void hessianPattern(HessianPattern& entries) const override {
    for (int i = 0; i < (short_ ? size_ / 2 : size_); ++i) entries.emplace_back(i, i);
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = x.squaredNorm();
    if (gradient) *gradient = 2 * x;
    if (hessian) {
      hessian->setZero();
      for (int i = 0; i < size_; ++i) (*hessian)(i, i) = 2;
    }
    return true;
  }

 private:
  int size_;
  bool short_;
};

class DiagonalTerm final : public ObjectiveTerm {
 public:
  explicit DiagonalTerm(bool short_pattern) : short_(short_pattern) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    int size = 0;
    for (size_t c = 0; c < binder.contacts().size(); ++c) size += binder.bindContact(static_cast<int>(c)).size();
    return std::make_shared<DiagonalBinding>(size, short_);
  }

 private:
  bool short_;
};

}  // namespace

// The program's dense Hessian is the weighted sum of the terms' blocks placed
// by termIndices; a term that writes outside its declared pattern fails its
// evaluation instead of being read wrong.
TEST(TermHessian, TheProgramsHessianIsTheSumOfItsTermsBlocks) {
  Registries registries = test::builtinRegistries();
  Stack stack = test::stackFromYaml("contacts:\n" + test::twoFeetContacts() +
                                        "objectives:\n  - {type: ankle_effort, weight: 2}\n"
                                        "  - {type: force_norm, weight: 0.5}\nsolver: {type: interior_point}\n",
                                    registries);
  const Program& program = *stack.program;
  Program::Workspace ws = program.makeWorkspace();
  EXPECT_EQ(ws.local_hessian[0].ranges().size(), 2u);  // ankle effort: one block per foot
  std::mt19937 rng(5);
  VectorXd x = VectorXd::NullaryExpr(program.numVariables(), [&](Eigen::Index) {
    return std::uniform_real_distribution<double>(1, 50)(rng);
  });
  double value = 0;
  MatrixXd dense = MatrixXd::Zero(program.numVariables(), program.numVariables());
  ASSERT_TRUE(program.evalObjective(x, ws, value, nullptr, &dense));
  MatrixXd expected = MatrixXd::Zero(program.numVariables(), program.numVariables());
  for (size_t k = 0; k < program.terms().size(); ++k) {
    const std::vector<int>& idx = program.termIndices(static_cast<int>(k));
    const MatrixXd local = ws.local_hessian[k].toDense();
    for (size_t i = 0; i < idx.size(); ++i)
      for (size_t j = 0; j < idx.size(); ++j)
        expected(idx[i], idx[j]) += program.terms()[k].weight * local(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  }
  EXPECT_LT((dense - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());

  for (bool short_pattern : {false, true}) {
    std::vector<ContactModel> contacts = program.contacts();
    Program p(contacts, {TermItem("diagonal", "diagonal", 1.0, std::make_shared<DiagonalTerm>(short_pattern))});
    Program::Workspace w = p.makeWorkspace();
    const VectorXd ones = VectorXd::Ones(p.numVariables());
    EXPECT_EQ(p.evalObjective(ones, w, value, nullptr, nullptr, true), !short_pattern);
  }
}
