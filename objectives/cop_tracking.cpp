// Each chosen polygon contact's CoP towards a desired point c (local frame):
//
//   Σ_i ‖Σ_j fz_ij (p_ij − c)‖² = Σ_i (L_i ‖CoP_i − c‖)²,   L_i = Σ_j fz_ij,
//
// quadratic in the vertex forces (the CoP itself is a ratio; its distance
// weighted by the load is not), so convex, and zero for an unloaded contact.
// Units N²m². c defaults to the centroid of each contact's polygon.
#include <optional>

#include "forcedist/contact_selection.hpp"
#include "forcedist/squared_maps.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

/// The area centroid of a convex polygon.
Vector2d centroidOf(const ConvexPolygon& polygon) {
  const auto& v = polygon.vertices();
  Vector2d sum = Vector2d::Zero();
  double twice_area = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const Vector2d& a = v[k];
    const Vector2d& b = v[(k + 1) % v.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    twice_area += cross;
    sum += cross * (a + b);
  }
  return sum / (3 * twice_area);
}

class CopTrackingBinding final : public TermBinding {
 public:
  explicit CopTrackingBinding(SquaredMaps blocks) : blocks_(std::move(blocks)) {}
  bool isQuadratic() const override { return true; }
  void hessianPattern(HessianPattern& entries) const override { blocks_.addPattern(entries); }

 protected:
  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    blocks_.eval(x, value, gradient, hessian);
    return true;
  }

 private:
  SquaredMaps blocks_;
};

class CopTracking final : public ObjectiveTerm {
 public:
  CopTracking(std::vector<std::string> names, std::optional<Vector2d> point) : names_(std::move(names)), point_(point) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    const std::vector<int> chosen = selectContacts(binder, names_, [](const ContactModel& c) { return c.hasVertexForces(); });
    if (chosen.empty()) throw ParamError("contacts", "no polygon contact, so cop_tracking has no CoP to move");
    SquaredMaps blocks;
    for (int index : chosen) {
      const ContactModel& contact = binder.contacts()[static_cast<size_t>(index)];
      if (!contact.hasVertexForces())
        throw ParamError("contacts", "contact '" + contact.name() + "' is a " + contact.type() +
                                         " contact; cop_tracking needs a polygon contact (forces at its vertices)");
      const Vector2d target = point_ ? *point_ : centroidOf(*contact.polygon());
      const ContactSlice slice = binder.bindContact(index);
      // The load-weighted offset Σ_j fz_j (p_j − c) = G v over the contact's variables v.
      SquaredMaps::Map G = SquaredMaps::Map::Zero(2, slice.size());
      for (int j = 0; j < slice.num_forces; ++j)
        G.col(slice.force(j) - slice.offset + 2) = contact.forcePoints()[static_cast<size_t>(j)].head<2>() - target;
      blocks.add(slice.offset, std::move(G));
    }
    return std::make_shared<CopTrackingBinding>(std::move(blocks));
  }

 private:
  std::vector<std::string> names_;
  std::optional<Vector2d> point_;
};

}  // namespace

TermPlugin copTrackingPlugin() {
  TermPlugin plugin;
  plugin.name = "cop_tracking";
  plugin.doc = "Σ (L ‖CoP − point‖)² per polygon contact, L its normal force: each CoP towards a desired point, N²m²";
  plugin.params = {contactsParam("every polygon contact"),
                   optionalParam("point", ParamType::vec2,
                                 "desired CoP in each contact's local x, y, m (default: the centroid of its polygon)")};
  plugin.build = [](const Params& params) {
    std::optional<Vector2d> point;
    if (params.has("point")) point = params.vec2("point");
    return std::make_shared<CopTracking>(params.stringList("contacts"), point);
  };
  return plugin;
}

}  // namespace forcedist::objectives
