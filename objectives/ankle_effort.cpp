#include "forcedist/contact_selection.hpp"
#include "forcedist/squared_maps.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

// Contact Vertices (polygon, point): Q_i maps contact i's stacked local forces
// to the moment about its effort point a, so the term is Σ τᵀWτ = Σ ||W^½ Q_i
// f_i||² with constant Hessian 2 Q_iᵀ W Q_i (paper eq. 17 with W = I). W =
// diag(axis_weights) weighs the moment about each local axis (roll, pitch,
// yaw of an ankle), as controllers that penalise them unequally do.
// Foot CoPs (surface): τ = (c − a) × f + n_z ẑ with the CoP c a variable
// (paper eq. 11): bilinear, so τᵀWτ is not convex.
struct SurfaceBlock {
  int offset = 0;
  Vector3d effort_point;
};

class AnkleEffortBinding final : public TermBinding {
 public:
  AnkleEffortBinding(const Vector3d& weights, SquaredMaps blocks, std::vector<SurfaceBlock> surfaces)
      : weights_(weights), blocks_(std::move(blocks)), surfaces_(std::move(surfaces)) {}
  bool isQuadratic() const override { return surfaces_.empty(); }
  void hessianPattern(HessianPattern& entries) const override {
    blocks_.addPattern(entries);
    for (const SurfaceBlock& b : surfaces_)  // [f | cop_x cop_y n_z], all coupled
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c <= r; ++c) entries.emplace_back(b.offset + r, b.offset + c);
  }
  bool isConvex() const override { return surfaces_.empty(); }
  std::optional<EffortForm> effortForm() const override {
    if (weights_.x() != weights_.y() || weights_.y() != weights_.z()) return std::nullopt;  // anisotropic
    return EffortForm{weights_.x()};
  }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    blocks_.eval(x, value, gradient, hessian);
    for (const SurfaceBlock& b : surfaces_) {
      const auto v = x.segment<6>(b.offset);
      const Vector3d f = v.head<3>();
      const Vector3d d(v[3] - b.effort_point.x(), v[4] - b.effort_point.y(), -b.effort_point.z());
      const Vector3d tau = d.cross(f) + Vector3d(0, 0, v[5]);
      const Vector3d weighted = weights_.cwiseProduct(tau);  // W τ
      value += tau.dot(weighted);
      if (!gradient && !hessian) continue;
      // J = ∂τ/∂[f, cop_x, cop_y, n_z] = [skew(d) | x̂ × f | ŷ × f | ẑ]
      Eigen::Matrix<double, 3, 6> J;
      J.leftCols<3>() = skew(d);
      J.col(3) = Vector3d::UnitX().cross(f);
      J.col(4) = Vector3d::UnitY().cross(f);
      J.col(5) = Vector3d::UnitZ();
      if (gradient) gradient->segment<6>(b.offset).noalias() = 2.0 * J.transpose() * weighted;
      if (hessian) {
        // 2 JᵀWJ + 2 Σ_k (Wτ)_k ∇²τ_k; ∂²τ/∂c_x∂f = skew(x̂), so the f–c_x block is −2 x̂ × Wτ.
        const Eigen::Matrix<double, 3, 6> Jw = weights_.cwiseSqrt().asDiagonal() * J;  // W^½ J: JᵀWJ exactly symmetric
        Eigen::Matrix<double, 6, 6> H = 2.0 * Jw.transpose() * Jw;
        const Vector3d hx = -2.0 * Vector3d::UnitX().cross(weighted), hy = -2.0 * Vector3d::UnitY().cross(weighted);
        H.block<3, 1>(0, 3) += hx;
        H.block<1, 3>(3, 0) += hx.transpose();
        H.block<3, 1>(0, 4) += hy;
        H.block<1, 3>(4, 0) += hy.transpose();
        hessian->block<6, 6>(b.offset, b.offset) = H;
      }
    }
    return true;
  }

 private:
  Vector3d weights_;
  SquaredMaps blocks_;  // polygon and point contacts: ‖W^½ Q f‖²
  std::vector<SurfaceBlock> surfaces_;
};

class AnkleEffort final : public ObjectiveTerm {
 public:
  AnkleEffort(std::vector<std::string> names, const Vector3d& axis_weights)
      : names_(std::move(names)), weights_(axis_weights) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    SquaredMaps blocks;
    std::vector<SurfaceBlock> surfaces;
    const std::vector<int> chosen =
        selectContacts(binder, names_, [](const ContactModel& c) { return c.effortPoint().has_value(); });
    if (chosen.empty())
      throw ParamError("contacts", "no contact has an effort_point, so ankle_effort has nothing to penalise");
    for (int index : chosen) {
      const ContactModel& contact = binder.contacts()[index];
      if (!contact.effortPoint())
        throw ParamError("contacts", "contact '" + contact.name() + "' has no effort_point");
      if (const ContactExtras::CopVariables* cop = contact.copVariables()) {
        // Read as [f | cop_x cop_y n_z] (the surface contact's layout).
        if (cop->x != 3 || cop->y != 4 || cop->normal_moment != 5 || contact.numVariables() != 6)
          throw ParamError("contacts", "contact '" + contact.name() + "' keeps its CoP variables in another layout "
                                       "than [force | cop_x cop_y normal_moment]; ankle_effort reads that one");
        surfaces.push_back(SurfaceBlock{binder.useContactForces(index), *contact.effortPoint()});
        continue;
      }
      if (!contact.extras().variables.empty())
        throw ParamError("contacts", "contact '" + contact.name() + "' is a " + contact.type() +
                                         " contact with extra variables; ankle_effort knows polygon, point and surface");
      const int offset = binder.useContactForces(index);
      SquaredMaps::Map Q(3, 3 * contact.numForces());
      for (int j = 0; j < contact.numForces(); ++j)
        Q.block<3, 3>(0, 3 * j) = skew(contact.forcePoints()[j] - *contact.effortPoint());
      blocks.add(offset, weights_.cwiseSqrt().asDiagonal() * Q);  // W^½ Q
    }
    return std::make_shared<AnkleEffortBinding>(weights_, std::move(blocks), std::move(surfaces));
  }

 private:
  std::vector<std::string> names_;
  Vector3d weights_;
};

}  // namespace

TermPlugin ankleEffortPlugin() {
  TermPlugin plugin;
  plugin.name = "ankle_effort";
  plugin.doc = "squared moment of each contact's wrench about its effort_point (paper eq. 17; eq. 11 for surface contacts), N²m²";
  ParamSpec weights = optionalParam("axis_weights", ParamType::vec3,
                                    "weights of the moment about the contact's local x, y, z axes (each ≥ 0, one > 0)");
  weights.default_value = Vector3d(1, 1, 1);
  plugin.params = {contactsParam("every contact with an effort_point"), weights};
  plugin.build = [](const Params& params) {
    const Vector3d w = params.vec3("axis_weights");
    if ((w.array() < 0).any() || w.maxCoeff() <= 0)
      throw ParamError("axis_weights", "expected weights ≥ 0, at least one of them > 0");
    return std::make_shared<AnkleEffort>(params.stringList("contacts"), w);
  };
  return plugin;
}

}  // namespace forcedist::objectives
