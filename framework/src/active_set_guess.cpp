// The active-set polish's guesses (forcedist/active_set_polish.hpp): read
// off a primal point, flipped where a polished result contradicts them, and
// given up one at a time where a guess leaves the system no solution.
#include <algorithm>
#include <cmath>
#include <limits>

#include "forcedist/active_set_polish.hpp"

namespace forcedist {

void ActiveSetGuess::reset(const Program& program) {
  force.assign(static_cast<size_t>(program.numForces()), ConeGuess::free);
  row_active.assign(program.inequalities().size(), 0);
  flips.assign(static_cast<size_t>(program.numForces()), 0);
}

void guessActiveSet(const Program& program, const VectorXd& x, double eps, ActiveSetGuess& guess) {
  guess.reset(program);
  for (int j = 0; j < program.numForces(); ++j) {
    const ForceBlock& force = program.forces()[j];
    const Vector3d f = x.segment<3>(force.offset);
    if (!force.cone) continue;
    if (f.norm() <= eps) guess.force[j] = ConeGuess::unloaded;
    else if (force.friction * f.z() - f.head<2>().norm() <= eps) guess.force[j] = ConeGuess::on_surface;
  }
  for (size_t k = 0; k < program.inequalities().size(); ++k) {
    const LinearRow& row = program.inequalities()[k];
    guess.row_active[k] = row.rhs - row.valueAt(x) <= eps;
  }
}

// Each guess the result contradicts, with how much (relative) and whether
// the result breaks a constraint (primal) or a multiplier has the wrong sign
// (dual), and a function that flips it. flipContradicted applies every one, or, with
// worst_only, the largest primal one, else the largest dual one: one change
// at a time, as an active-set method steps, cannot cycle between sets the way
// simultaneous flips near a degenerate optimum can.
template <class Visit>
void ActiveSetPolish::forEachContradiction(const ActiveSetGuess& guess, const PolishPoint& result,
                                           Visit&& visit) const noexcept {
  const double tiny = settings_.contradiction;
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    const ForceBlock& force = program_->forces()[j];
    if (!force.cone) continue;
    const double mu = force.friction;
    const Vector3d f = result.x.segment<3>(force.offset);
    const ConeGuess g = guess.force[j];
    if (g == ConeGuess::free) {
      const double outside = f.head<2>().norm() - mu * f.z();
      const double size = std::hypot(mu * f.z(), f.head<2>().norm());
      if (outside > tiny * size) {
        // (A force that left its cone free and pulls inward on its surface
        // wants no load: the second flip makes it unloaded; so does one that
        // left it below the apex, where no point of the surface is near.)
        const bool below_apex = f.z() <= tiny * size;
        visit(true, outside / size, [j, below_apex](ActiveSetGuess& to) {
          to.force[j] = below_apex || to.flips[j]++ ? ConeGuess::unloaded : ConeGuess::on_surface;
        });
      }
    } else if (g == ConeGuess::on_surface && unknowns_vector_[force_unknown_[j]] < 0) {  // π < 0
      visit(false, -unknowns_vector_[force_unknown_[j]], [j](ActiveSetGuess& to) {
        to.force[j] = to.flips[j]++ ? ConeGuess::unloaded : ConeGuess::free;
      });
    } else if (g == ConeGuess::on_surface && f.norm() <= settings_.apex * b_norm_ * scale_.force) {
      visit(false, std::numeric_limits<double>::infinity(),
            [j](ActiveSetGuess& to) { to.force[j] = ConeGuess::unloaded; });
    } else if (g == ConeGuess::unloaded) {
      // In the Lorentz cone's coordinates z = (s_z / μ, s_x, s_y): outside means the force wants load.
      const Vector3d sd = result.cone_dual.segment<3>(3 * j);
      const Vector3d z(sd.z() / mu, sd.x(), sd.y());
      const double outside = z.tail<2>().norm() - z[0];
      if (outside > tiny * z.norm())
        visit(false, outside / z.norm(), [j](ActiveSetGuess& to) { to.force[j] = ConeGuess::on_surface; });
    }
  }
  const double row_scale = b_norm_ * scale_.force;
  for (size_t l = 0; l < row_unknown_.size(); ++l) {
    const LinearRow& row = program_->inequalities()[l];
    const double beyond = row.valueAt(result.x) - row.rhs;
    if (!guess.row_active[l] && beyond > tiny * row_scale)
      visit(true, beyond / row_scale, [l](ActiveSetGuess& to) { to.row_active[l] = 1; });
    else if (guess.row_active[l] && result.inequality_dual[l] < 0)
      visit(false, -result.inequality_dual[l], [l](ActiveSetGuess& to) { to.row_active[l] = 0; });
  }
}

bool ActiveSetPolish::flipContradicted(ActiveSetGuess& guess, const PolishPoint& result,
                                       bool worst_only) const noexcept {
  if (!worst_only) {
    bool flipped = false;
    forEachContradiction(guess, result, [&](bool, double, auto flip) {
      flip(guess);  // (each force and row is visited once, before its flip)
      flipped = true;
    });
    return flipped;
  }
  // The worst one: primal before dual, then by size (recorded as which visit it was).
  int visits = 0, chosen = -1;
  bool chosen_primal = false;
  double chosen_size = 0;
  forEachContradiction(guess, result, [&](bool primal, double size, auto) {
    if (chosen < 0 || (primal && !chosen_primal) || (primal == chosen_primal && size > chosen_size)) {
      chosen = visits;
      chosen_primal = primal;
      chosen_size = size;
    }
    ++visits;
  });
  if (chosen < 0) return false;
  visits = 0;
  forEachContradiction(guess, result, [&](bool, double, auto flip) {
    if (visits++ == chosen) flip(guess);
  });
  return true;
}

bool ActiveSetPolish::relaxWorst(ActiveSetGuess& guess) const noexcept {
  const VectorXd& F = residual_vector_;
  const VectorXd& u = unknowns_vector_;
  // The guessed constraint with the largest residual; when the wrench's or
  // an equality's residual is larger still (the guess leaves them no
  // solution), the one whose multiplier pushes hardest against them.
  const bool balance_worst = F.segment(n_, m_).cwiseAbs().maxCoeff() >=
                             (unknowns_ > n_ + m_ ? F.segment(n_ + m_, unknowns_ - n_ - m_).cwiseAbs().maxCoeff() : 0.0);
  auto size = [&](int k, int count) {
    return balance_worst ? u.segment(k, count).norm() : F.segment(k, count).cwiseAbs().maxCoeff();
  };
  double worst = -1;
  int worst_row = -1, worst_force = -1;
  for (size_t l = 0; l < row_unknown_.size(); ++l)
    if (row_unknown_[l] >= 0 && size(row_unknown_[l], 1) > worst) worst = size(row_unknown_[l], 1), worst_row = static_cast<int>(l);
  for (size_t j = 0; j < force_unknown_.size(); ++j) {
    const int k = force_unknown_[j];
    if (k < 0) continue;
    const double v = size(k, guess.force[j] == ConeGuess::unloaded ? 3 : 1);
    if (v > worst) worst = v, worst_force = static_cast<int>(j), worst_row = -1;
  }
  if (worst_force >= 0) {
    ConeGuess& g = guess.force[static_cast<size_t>(worst_force)];
    g = g == ConeGuess::on_surface ? ConeGuess::unloaded : ConeGuess::free;
    return true;
  }
  if (worst_row >= 0) return guess.row_active[static_cast<size_t>(worst_row)] = 0, true;
  return false;  // nothing guessed to give up
}

}  // namespace forcedist
