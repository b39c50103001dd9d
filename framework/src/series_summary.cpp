#include "forcedist/series_summary.hpp"

#include <cmath>
#include <limits>

namespace forcedist {

double ankleEffort(const ContactModel& contact, const ContactResult& r) {
  if (!contact.effortPoint()) return std::numeric_limits<double>::quiet_NaN();
  // Σ (p_j − a) × f_j = Σ p_j × f_j − a × Σ f_j.
  return (r.moment - contact.effortPoint()->cross(r.force)).squaredNorm();
}

bool groundAnkles(const Program& program, Vector2d& first, Vector2d& second) {
  const auto& contacts = program.contacts();
  if (contacts.size() != 2 || !contacts[0].effortPoint() || !contacts[1].effortPoint()) return false;
  first = program.pose(0).toWorld(*contacts[0].effortPoint()).head<2>();
  second = program.pose(1).toWorld(*contacts[1].effortPoint()).head<2>();
  return true;
}

SeriesSummary::SeriesSummary(const Program& program) : program_(program), sums_(program.contacts().size()) {
  for (Sums& s : sums_) s.min_margin = std::numeric_limits<double>::infinity();
}

void SeriesSummary::add(const Solution& solution) {
  ++rows_;
  if (!isFeasible(solution.status)) return;
  ++feasible_;
  for (size_t c = 0; c < sums_.size(); ++c) {
    const ContactModel& contact = program_.contacts()[c];
    const ContactResult& r = solution.contacts[c];
    Sums& s = sums_[c];
    if (std::isfinite(r.cop_margin)) {
      ++s.loaded;
      s.margin += r.cop_margin;
      s.min_margin = std::min(s.min_margin, r.cop_margin);
    }
    if (contact.effortPoint()) {
      ++s.effort_rows;
      s.effort += ankleEffort(contact, r);
    }
  }
}

std::vector<ContactSummary> SeriesSummary::contacts() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ContactSummary> out;
  for (const Sums& s : sums_) {
    ContactSummary c;
    c.rows = s.loaded;
    c.mean_margin = s.loaded ? s.margin / s.loaded : nan;
    c.min_margin = s.loaded ? s.min_margin : nan;
    c.mean_effort = s.effort_rows ? s.effort / s.effort_rows : nan;
    out.push_back(c);
  }
  return out;
}

double SeriesSummary::meanTotalEffort() const {
  double total = 0;
  for (const ContactSummary& c : contacts())
    if (std::isfinite(c.mean_effort)) total += c.mean_effort;
  return total;
}

}  // namespace forcedist
