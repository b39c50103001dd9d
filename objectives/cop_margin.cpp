// Paper §6: keep each polygon contact's CoP away from its edges with
//
//   ρ0 exp(−r0 f_min) + ρ1 ℓ exp(r1 (F_max / ℓ − 1)),   ℓ = L + ε,  L = Σ_j fz_j,
//
// where f_min ≤ fz_j (every vertex) and F_max ≥ fz_k + fz_k' (adjacent vertices)
// are this term's auxiliary variables; at an optimum they are the minimum
// vertex force and the maximum edge force (eq. 20–23).
//
// A surface contact (the Foot CoPs form) has no vertex forces but its CoP c as
// a variable; its edge penalty is written over the CoP's distance to each edge,
//
//   ρ1 ℓ Σ_e exp(−r1 m_e(c) / w_e),   ℓ = fz + ε,
//
// m_e(c) = n_e · (v_e − c) (n_e the edge's outward normal) and w_e the
// polygon's width across edge e: a CoP on edge e gives ρ1 ℓ as F_max = L
// does, one at a rectangle's centre e^{−r1/2} per edge as F_max = L/2 does.
// It has no f_min part, and ℓ times a function of c is not convex (nor is the
// Foot CoPs form: only ipopt takes it).
//
// Two guards keep the term finite and smooth everywhere a solver may look,
// without moving any optimum:
// - ℓ = L + ε (ε = `load_epsilon`, 1 mN by default). The perspective ℓ e(F/ℓ)
//   is undefined at L = 0; with ε it is smooth there, and since F_max ≤ L at
//   an optimum its value at an unloaded contact is ε ρ1 e^{−r1}.
//   The term is defined for ℓ > 0 (eval fails below: forces are pulling).
// - e(t) = exp(t) up to t = 20 and its quadratic Taylor continuation above, so
//   early iterates (f_min ≪ 0, F_max ≫ L) do not overflow; an optimum has
//   t ≤ 0 (f_min ≥ 0, F_max ≤ L) and never sees the continuation.
#include <algorithm>
#include <cmath>
#include <limits>

#include "forcedist/contact_selection.hpp"
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {
namespace {

constexpr double kContinuation = 20.0;

/// e(t), e'(t) = e''(t) up to the continuation point, then its quadratic continuation.
struct SafeExp {
  double value, slope, curvature;
  explicit SafeExp(double t) {
    if (t <= kContinuation) {
      value = slope = curvature = std::exp(t);
    } else {
      const double e = std::exp(kContinuation), d = t - kContinuation;
      value = e * (1 + d + 0.5 * d * d);
      slope = e * (1 + d);
      curvature = e;
    }
  }
};

// The margins are written over vertex forces (polygon contacts) or over a CoP
// variable (surface contacts).
bool hasCopVariable(const ContactModel& c) { return c.copVariables() != nullptr; }

/// A surface contact's edge penalty: where its variables are, and its edges.
struct Surface {
  struct Edge {
    Vector2d normal;  ///< outward, unit
    double offset;    ///< n · v on the edge's line
    double rate;      ///< r1 / (the polygon's width across the edge)
  };
  int fz = 0, cop_x = 0, cop_y = 0;  ///< local indices
  std::vector<Edge> edges;
};

struct MarginRates {
  double rho0, rho1, r0, r1, load_epsilon;
};

/// A polygon contact's vertex forces and the term's f_min, F_max for it (local indices).
struct Block {
  int forces = 0, vertices = 0, f_min = 0, F_max = 0;
};

class CopMarginBinding final : public TermBinding {
 public:
  CopMarginBinding(MarginRates rates, std::vector<Block> blocks, std::vector<Surface> surfaces)
      : k_(rates), blocks_(std::move(blocks)), surfaces_(std::move(surfaces)) {}

  // f_min just below the smallest vertex force, F_max just above the largest
  // edge force: where both penalties are moderate and their constraints slack.
  void startAuxiliaries(VectorXd& x) const override {
    for (const Block& b : blocks_) {
      double low = std::numeric_limits<double>::infinity(), high = -low, load = 0;
      for (int j = 0; j < b.vertices; ++j) {
        const double fz = x[b.forces + 3 * j + 2], next = x[b.forces + 3 * ((j + 1) % b.vertices) + 2];
        low = std::min(low, fz);
        high = std::max(high, fz + next);
        load += fz;
      }
      const double gap = 0.01 * std::abs(load) + k_.load_epsilon;
      x[b.f_min] = low - gap;
      x[b.F_max] = high + gap;
    }
  }

  bool isConvex() const override { return surfaces_.empty(); }

  // Per polygon: f_min alone; F_max with every vertex's fz, and the fz's with
  // each other (the perspective's rank-one block). Per surface: its fz and CoP.
  void hessianPattern(HessianPattern& entries) const override {
    for (const Block& b : blocks_) {
      entries.emplace_back(b.f_min, b.f_min);
      entries.emplace_back(b.F_max, b.F_max);
      for (int j = 0; j < b.vertices; ++j) {
        entries.emplace_back(b.F_max, b.forces + 3 * j + 2);
        for (int k = 0; k < b.vertices; ++k) entries.emplace_back(b.forces + 3 * j + 2, b.forces + 3 * k + 2);
      }
    }
    for (const Surface& b : surfaces_) {
      const int v[3] = {b.fz, b.cop_x, b.cop_y};
      for (int r : v)
        for (int c : v) entries.emplace_back(r, c);
    }
  }

 protected:
  // ρ1 ℓ Σ_e e(t_e), t_e = (r1 / w_e)(n_e · c − n_e · v_e), ℓ = fz + ε.
  bool evalSurface(const Surface& b, const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian) const {
    const double load = x[b.fz] + k_.load_epsilon;
    if (!(load > 0)) return false;
    const Vector2d c(x[b.cop_x], x[b.cop_y]);
    const int cop[2] = {b.cop_x, b.cop_y};
    for (const Surface::Edge& e : b.edges) {
      const SafeExp p(e.rate * (e.normal.dot(c) - e.offset));
      value += k_.rho1 * load * p.value;
      if (gradient) {
        (*gradient)[b.fz] += k_.rho1 * p.value;
        for (int a = 0; a < 2; ++a) (*gradient)[cop[a]] += k_.rho1 * load * p.slope * e.rate * e.normal[a];
      }
      if (hessian) {
        for (int a = 0; a < 2; ++a) {
          const double cross = k_.rho1 * p.slope * e.rate * e.normal[a];
          (*hessian)(cop[a], b.fz) += cross;
          (*hessian)(b.fz, cop[a]) += cross;
          for (int d = 0; d < 2; ++d)
            (*hessian)(cop[a], cop[d]) += k_.rho1 * load * p.curvature * e.rate * e.rate * e.normal[a] * e.normal[d];
        }
      }
    }
    return true;
  }

  bool doEval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian, TermWorkspace*) const override {
    value = 0;
    if (gradient) gradient->setZero();
    if (hessian) hessian->setZero();
    for (const Surface& b : surfaces_)
      if (!evalSurface(b, x, value, gradient, hessian)) return false;
    for (const Block& b : blocks_) {
      double load = k_.load_epsilon;
      for (int j = 0; j < b.vertices; ++j) load += x[b.forces + 3 * j + 2];
      if (!(load > 0)) return false;  // outside the perspective's domain (or NaN)

      // ρ0 e(−r0 f_min)
      const SafeExp low(-k_.r0 * x[b.f_min]);
      value += k_.rho0 * low.value;
      if (gradient) (*gradient)[b.f_min] = -k_.rho0 * k_.r0 * low.slope;
      if (hessian) (*hessian)(b.f_min, b.f_min) = k_.rho0 * k_.r0 * k_.r0 * low.curvature;

      // ρ1 ℓ e(r1 (u − 1)), u = F_max / ℓ. Its Hessian in (F_max, ℓ) is
      // ρ1 r1² e'' / ℓ · [1 −u; −u u²]: rank one, PSD, finite as ℓ → ε.
      const double u = x[b.F_max] / load;
      const SafeExp high(k_.r1 * (u - 1.0));
      value += k_.rho1 * load * high.value;
      if (gradient) {
        (*gradient)[b.F_max] = k_.rho1 * k_.r1 * high.slope;
        const double d_load = k_.rho1 * (high.value - k_.r1 * u * high.slope);
        for (int j = 0; j < b.vertices; ++j) (*gradient)[b.forces + 3 * j + 2] = d_load;
      }
      if (hessian) {
        const double h = k_.rho1 * k_.r1 * k_.r1 * high.curvature / load;
        (*hessian)(b.F_max, b.F_max) = h;
        for (int j = 0; j < b.vertices; ++j) {
          const int zj = b.forces + 3 * j + 2;
          (*hessian)(b.F_max, zj) = (*hessian)(zj, b.F_max) = -h * u;
          for (int k = 0; k < b.vertices; ++k) (*hessian)(zj, b.forces + 3 * k + 2) = h * u * u;
        }
      }
    }
    return std::isfinite(value);
  }

 private:
  MarginRates k_;
  std::vector<Block> blocks_;
  std::vector<Surface> surfaces_;
};

class CopMargin final : public ObjectiveTerm {
 public:
  CopMargin(MarginRates rates, std::vector<std::string> names) : k_(rates), names_(std::move(names)) {}

 protected:
  std::shared_ptr<TermBinding> doBind(TermBinder& binder) const override {
    std::vector<Block> blocks;
    std::vector<Surface> surfaces;
    const std::vector<int> chosen = selectContacts(
        binder, names_, [](const ContactModel& c) { return c.hasVertexForces() || hasCopVariable(c); });
    if (chosen.empty())
      throw ParamError("contacts", "no polygon or surface contact, so cop_margin has no CoP to keep inside");
    for (int index : chosen) {
      const ContactModel& contact = binder.contacts()[index];
      if (hasCopVariable(contact)) {
        surfaces.push_back(bindSurface(binder, index));
        continue;
      }
      if (!contact.hasVertexForces())
        throw ParamError("contacts", "contact '" + contact.name() + "' is a " + contact.type() +
                                         " contact; cop_margin needs a polygon contact (forces at its vertices) "
                                         "or a surface contact (a CoP variable)");
      Block b;
      b.forces = binder.useContactForces(index);
      b.vertices = contact.numForces();
      b.f_min = binder.addAuxiliary(contact.name() + ".f_min");
      b.F_max = binder.addAuxiliary(contact.name() + ".F_max");
      for (int j = 0; j < b.vertices; ++j) {
        // f_min − fz_j ≤ 0
        binder.addLinearConstraint({b.f_min, b.forces + 3 * j + 2}, {1.0, -1.0},
                                   ConstraintSense::less_equal, 0.0);
        // fz_j + fz_{j+1} − F_max ≤ 0 (the polygon's vertex order is its adjacency)
        const int next = (j + 1) % b.vertices;
        binder.addLinearConstraint({b.forces + 3 * j + 2, b.forces + 3 * next + 2, b.F_max},
                                   {1.0, 1.0, -1.0}, ConstraintSense::less_equal, 0.0);
      }
      blocks.push_back(b);
    }
    return std::make_shared<CopMarginBinding>(k_, std::move(blocks), std::move(surfaces));
  }

 private:
  Surface bindSurface(TermBinder& binder, int index) const {
    const ContactModel& contact = binder.contacts()[index];
    const int first = binder.useContactForces(index);
    Surface b;
    const ContactExtras::CopVariables& cop = *contact.copVariables();
    b.fz = first + 2;  // the CoP's one force
    b.cop_x = first + cop.x;
    b.cop_y = first + cop.y;
    const std::vector<Vector2d>& v = contact.polygon()->vertices();
    const int m = static_cast<int>(v.size());
    for (int k = 0; k < m; ++k) {
      const Vector2d along = v[(k + 1) % m] - v[k];
      Surface::Edge e;
      e.normal = Vector2d(along.y(), -along.x()).normalized();  // outward: vertices are CCW
      e.offset = e.normal.dot(v[k]);
      double width = 0;
      for (const Vector2d& p : v) width = std::max(width, e.offset - e.normal.dot(p));
      e.rate = k_.r1 / width;
      b.edges.push_back(e);
    }
    return b;
  }

  MarginRates k_;
  std::vector<std::string> names_;
};

}  // namespace

TermPlugin copMarginPlugin() {
  TermPlugin plugin;
  plugin.name = "cop_margin";
  plugin.doc =
      "paper eq. 22 + 23: ρ0 exp(−r0 f_min) + ρ1 L exp(r1 (F_max/L − 1)) per polygon contact "
      "(a surface contact: ρ1 L Σ_edges exp(−r1 distance/width)), keeps CoPs off the edges";
  ParamSpec rho0 = optionalParam("rho0", ParamType::number, "weight of the minimum-vertex-force penalty "
                                                            "(default: rho1 × foot_load)");
  rho0.min = 0;
  ParamSpec r0 = optionalParam("r0", ParamType::number, "decay rate of the minimum-vertex-force penalty, 1/N (default: r1 / 150)");
  r0.min = 0;
  r0.min_exclusive = true;
  plugin.params = {
      rho0,
      nonNegativeNumber("rho1", 10.0, "weight of the maximum-edge-force penalty"),
      r0,
      positiveNumber("r1", 30.0, "decay rate of the edge penalty (dimensionless: F_max / L); smaller "
                                 "pushes CoPs further inside"),
      positiveNumber("foot_load", 500.0, "typical load of one contact, N (half the robot's weight); sets "
                                         "the default rho0"),
      positiveNumber("load_epsilon", 1e-3, "N added to each contact's load L so the term stays smooth "
                                           "when a contact carries nothing"),
      contactsParam("every polygon and surface contact"),
  };
  plugin.build = [](const Params& params) {
    MarginRates k;
    k.rho1 = params.number("rho1");
    k.r1 = params.number("r1");
    k.rho0 = params.has("rho0") ? params.number("rho0") : k.rho1 * params.number("foot_load");
    k.r0 = params.has("r0") ? params.number("r0") : k.r1 / 150.0;
    k.load_epsilon = params.number("load_epsilon");
    return std::make_shared<CopMargin>(k, params.stringList("contacts"));
  };
  return plugin;
}

}  // namespace forcedist::objectives
