// The simulation's SVG: one panel per contact, planned against measured
// normal force over time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "forcedist/simulation/simulation.hpp"

namespace forcedist::simulation {
namespace {

constexpr int kWidth = 900, kPanelHeight = 180, kMargin = 60;
constexpr size_t kMaxPoints = 2000;  ///< per polyline: beyond, samples are skipped evenly

std::string polyline(const std::vector<double>& t, const std::vector<double>& y, double t_max, double y_max,
                     int top, const char* colour) {
  const size_t stride = std::max<size_t>(1, y.size() / kMaxPoints);
  std::string points;
  char buf[64];
  for (size_t i = 0; i < y.size(); i += stride) {
    if (!std::isfinite(y[i])) continue;
    const double x = kMargin + (kWidth - 2 * kMargin) * t[i] / t_max;
    const double v = top + kPanelHeight - 20 - (kPanelHeight - 40) * std::clamp(y[i] / y_max, 0.0, 1.0);
    std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x, v);
    points += buf;
  }
  return "<polyline fill='none' stroke='" + std::string(colour) + "' stroke-width='1.2' points='" + points + "'/>\n";
}

}  // namespace

std::string normalForcePlotSvg(const Scenario& scenario, const SimulationResult& result) {
  const auto& contacts = scenario.stack.program->contacts();
  const int height = kMargin + static_cast<int>(contacts.size()) * kPanelHeight;
  const double t_max = std::max(scenario.step, result.t.empty() ? scenario.duration : result.t.back());
  std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='" + std::to_string(kWidth) + "' height='" +
                    std::to_string(height) + "' font-family='sans-serif' font-size='12'>\n";
  svg += "<rect width='100%' height='100%' fill='white'/>\n";
  svg += "<text x='" + std::to_string(kMargin) + "' y='24' font-size='14'>" + scenario.source +
         ": normal force per contact, planned (blue) and measured by DART (orange)</text>\n";
  for (size_t c = 0; c < contacts.size(); ++c) {
    const int top = kMargin / 2 + static_cast<int>(c) * kPanelHeight + 10;
    double y_max = 1.0;
    for (double v : result.contacts[c].planned_normal) if (std::isfinite(v)) y_max = std::max(y_max, v);
    for (double v : result.contacts[c].measured_normal) if (std::isfinite(v)) y_max = std::max(y_max, v);
    y_max *= 1.1;
    char label[160];
    std::snprintf(label, sizeof label, "%s (0 to %.0f N, 0 to %.2f s)", contacts[c].name().c_str(), y_max, t_max);
    svg += "<rect x='" + std::to_string(kMargin) + "' y='" + std::to_string(top + 20) + "' width='" +
           std::to_string(kWidth - 2 * kMargin) + "' height='" + std::to_string(kPanelHeight - 40) +
           "' fill='none' stroke='#999'/>\n";
    svg += "<text x='" + std::to_string(kMargin) + "' y='" + std::to_string(top + 14) + "'>" + label + "</text>\n";
    svg += polyline(result.t, result.contacts[c].planned_normal, t_max, y_max, top, "#1f5fbf");
    svg += polyline(result.t, result.contacts[c].measured_normal, t_max, y_max, top, "#e07b00");
  }
  return svg + "</svg>\n";
}

}  // namespace forcedist::simulation
