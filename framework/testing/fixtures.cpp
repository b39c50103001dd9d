#include "fixtures.hpp"

#include <cmath>
#include <limits>

#include "forcedist/contact_selection.hpp"
#include "forcedist/error.hpp"

namespace forcedist::conformance {

std::optional<std::vector<ContactModel>> contactPair(const ContactPlugin& plugin, std::string& why_not) {
  const Params params = defaultParams(plugin.params);
  std::vector<ContactModel> pair;
  for (int i = 0; i < 2; ++i) {
    ContactCommon common;
    common.name = plugin.name + (i == 0 ? "_left" : "_right");
    common.pose = i == 0 ? Pose::fromRpy(Vector3d(0.02, 0.11, 0.0), Vector3d(0.0, 0.0, 0.1))
                         : Pose::fromRpy(Vector3d(-0.05, -0.1, 0.03), Vector3d(0.05, -0.12, -0.2));
    common.friction = 0.7;
    common.effort_point = Vector3d(0.01, -0.005, 0.08);
    try {
      try {
        pair.push_back(plugin.build(common, params));
      } catch (const ParamError&) {
        bool has_rectangle = false;
        for (const ParamSpec& spec : plugin.params) has_rectangle |= spec.name == "rectangle";
        if (!has_rectangle) throw;
        Params with = params;
        with.set("rectangle", Vector2d(0.22, 0.12));
        pair.push_back(plugin.build(common, with));
      }
    } catch (const std::exception& e) {
      why_not = std::string("cannot be built from its defaults: ") + e.what();
      return std::nullopt;
    }
  }
  return pair;
}

std::vector<ContactFixture> contactFixtures(const Registries& registries) {
  std::vector<ContactFixture> fixtures;
  for (const std::string& name : registries.contacts.names()) {
    std::string why_not;
    if (auto pair = contactPair(registries.contacts.get(name), why_not))
      fixtures.push_back({"two " + name + " contacts", std::move(*pair)});
  }
  return fixtures;
}

namespace {

class ForceNormBinding final : public TermBinding {
 public:
  explicit ForceNormBinding(std::vector<ContactSlice> slices) : slices_(std::move(slices)) {}
  bool isQuadratic() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override {
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < s.num_forces; ++j)
        for (int a = 0; a < 3; ++a) entries.emplace_back(s.force(j) + a, s.force(j) + a);
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (const ContactSlice& s : slices_)
      for (int j = 0; j < s.num_forces; ++j)
        for (int a = 0; a < 3; ++a) {
          const int k = s.force(j) + a;
          value += x[k] * x[k];
          if (gradient) (*gradient)[k] = 2 * x[k];
          if (hessian) (*hessian)(k, k) = 2;
        }
    return true;
  }

 private:
  std::vector<ContactSlice> slices_;
};

class ForceNorm final : public ObjectiveTerm {
 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    return std::make_shared<ForceNormBinding>(bindEveryContact(binder));
  }
};

}  // namespace

namespace {

class FixtureRobot final : public Robot {
 public:
  FixtureRobot() : limits_(kFixtureJoints) {
    for (int j = 0; j < kFixtureJoints; ++j) {
      joints_.push_back("joint" + std::to_string(j));
      limits_[j] = 20.0 + 40.0 * j;
    }
    limits_[kFixtureJoints - 1] = std::numeric_limits<double>::infinity();  // a joint the model leaves unlimited
    links_ = {"base"};
    for (const std::string& joint : joints_) links_.push_back(joint + "_link");
  }
  const std::vector<std::string>& jointNames() const override { return joints_; }
  const std::vector<std::string>& linkNames() const override { return links_; }
  const VectorXd& effortLimits() const override { return limits_; }
  double totalMass() const override { return 30.0; }
  int jointChildLink(int joint) const override { return joint + 1; }
  Pose jointFrameInChild(int) const override { return Pose(); }
  bool setState(const RobotState&) noexcept override { return false; }
  void generalizedVelocity(VectorXd& velocity) const noexcept override { velocity.setZero(); }
  Pose linkPose(int) const noexcept override { return Pose(); }
  void pointJacobian(int, const Vector3d&, Matrix6Xd& jacobian) const noexcept override { jacobian.setZero(); }
  bool inverseDynamics(const RobotAcceleration&, VectorXd&) noexcept override { return false; }
  Wrench contactWrenchOf(const VectorXd&, const Vector3d&) const noexcept override { return Wrench(); }
  Vector3d centerOfMass() const noexcept override { return Vector3d::Zero(); }
  void massMatrix(MatrixXd& mass) const noexcept override { mass.setIdentity(); }
  void biasForces(VectorXd& bias) const noexcept override { bias.setZero(); }
  void gravityForces(VectorXd& gravity) const noexcept override { gravity.setZero(); }

 private:
  std::vector<std::string> joints_, links_;
  VectorXd limits_;
};

}  // namespace

std::shared_ptr<Robot> fixtureRobot() { return std::make_shared<FixtureRobot>(); }

void setFixtureInstance(Program& program, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotInstance& instance = program.robotInstance();
  for (int i = 0; i < instance.tau.size(); ++i) instance.tau[i] = 50.0 * u(rng);
  for (Matrix6Xd& jacobian : instance.contact_jacobians)
    for (Eigen::Index r = 0; r < jacobian.rows(); ++r)
      for (Eigen::Index c = 0; c < jacobian.cols(); ++c) jacobian(r, c) = u(rng);
  program.instanceChanged();
}

TermItem forceNormItem() { return TermItem{"kit_force_norm", "kit_force_norm", 1.0, std::make_shared<ForceNorm>()}; }

VectorXd admissiblePoint(const Program& program, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  VectorXd x(program.numVariables());
  for (int i = 0; i < x.size(); ++i) x[i] = program.startValue(i);
  for (const ForceBlock& f : program.forces()) {
    const double fz = 10 + 290 * unit(rng);
    const double shear = 0.8 * f.friction * fz * unit(rng), angle = 2 * M_PI * unit(rng);
    x.segment<3>(f.offset) = Vector3d(shear * std::cos(angle), shear * std::sin(angle), fz);
  }
  return x;
}

VectorXd evaluationPoint(const Program& program, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-50.0, 200.0), near(-0.05, 0.05);
  std::vector<bool> is_normal(program.numVariables(), false);
  for (const ForceBlock& f : program.forces()) is_normal[f.offset + 2] = true;
  VectorXd x(program.numVariables());
  for (int i = 0; i < x.size(); ++i)
    x[i] = program.isLengthVariable(i) ? program.startValue(i) + near(rng) : is_normal[i] ? std::abs(u(rng)) : u(rng);
  return x;
}

}  // namespace forcedist::conformance
