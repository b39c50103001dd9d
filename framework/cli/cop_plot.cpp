#include "cop_plot.hpp"

#include "forcedist/series_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace forcedist::cli {
namespace {

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// Maps data coordinates to a panel's pixels.
struct Frame {
  double x0, y0, w, h;               // pixels: top-left and size
  double xmin, xmax, ymin, ymax;     // data
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  double py(double y) const { return y0 + h - (y - ymin) / (ymax - ymin) * h; }
};

void axes(std::ostringstream& svg, const Frame& f, const std::string& xlabel,
          const std::string& ylabel, const char* number_format) {
  svg << "<rect x='" << fmt(f.x0) << "' y='" << fmt(f.y0) << "' width='" << fmt(f.w)
      << "' height='" << fmt(f.h) << "' fill='none' stroke='#888'/>\n";
  char buf[64];
  for (int k = 0; k <= 4; ++k) {
    const double xv = f.xmin + (f.xmax - f.xmin) * k / 4, yv = f.ymin + (f.ymax - f.ymin) * k / 4;
    std::snprintf(buf, sizeof buf, number_format, xv);
    svg << "<text x='" << fmt(f.px(xv)) << "' y='" << fmt(f.y0 + f.h + 14)
        << "' font-size='10' text-anchor='middle'>" << buf << "</text>\n";
    std::snprintf(buf, sizeof buf, number_format, yv);
    svg << "<text x='" << fmt(f.x0 - 4) << "' y='" << fmt(f.py(yv) + 3)
        << "' font-size='10' text-anchor='end'>" << buf << "</text>\n";
  }
  svg << "<text x='" << fmt(f.x0 + f.w / 2) << "' y='" << fmt(f.y0 + f.h + 28)
      << "' font-size='11' text-anchor='middle'>" << escape(xlabel) << "</text>\n";
  svg << "<text x='" << fmt(f.x0 - 40) << "' y='" << fmt(f.y0 + f.h / 2)
      << "' font-size='11' text-anchor='middle' transform='rotate(-90 " << fmt(f.x0 - 40) << ' '
      << fmt(f.y0 + f.h / 2) << ")'>" << escape(ylabel) << "</text>\n";
}

// The plots put the plane's x up and its y to the left, as seen from above:
// a point (x, y) goes to (px(y), py(x)).

void drawOutline(std::ostringstream& svg, const Frame& f, const std::vector<Vector2d>& points) {
  svg << "<polygon fill='#eee' stroke='black' stroke-width='1.5' points='";
  for (const Vector2d& p : points) svg << fmt(f.px(p.y())) << ',' << fmt(f.py(p.x())) << ' ';
  svg << "'/>\n";
}

void drawCross(std::ostringstream& svg, const Frame& f, const Vector2d& p) {
  svg << "<path d='M" << fmt(f.px(p.y()) - 5) << ' ' << fmt(f.py(p.x())) << "h10M" << fmt(f.px(p.y())) << ' '
      << fmt(f.py(p.x()) - 5) << "v10' stroke='black'/>\n";
}

/// Paper §3.5, fig. 8: the lines through the two ankles perpendicular to the
/// line between them, dashed and clipped to the panel (`clip` names a clipPath).
void drawPerpendiculars(std::ostringstream& svg, const Frame& f, const Program& program, double half_length,
                        const std::string& clip) {
  Vector2d a0, a1;
  if (!groundAnkles(program, a0, a1)) return;
  const Vector2d axis = a0 - a1;
  if (!(axis.norm() > 0)) return;
  const Vector2d along = Vector2d(-axis.y(), axis.x()).normalized() * half_length;
  svg << "<path clip-path='url(#" << clip << ")' stroke='#999' stroke-dasharray='4 3' d='";
  for (const Vector2d& a : {a0, a1}) {
    const Vector2d p = a - along, q = a + along;
    svg << 'M' << fmt(f.px(p.y())) << ' ' << fmt(f.py(p.x())) << 'L' << fmt(f.px(q.y())) << ' ' << fmt(f.py(q.x()));
  }
  svg << "'/>\n";
}

/// A CoP trace; the pen lifts at points that are not finite (no CoP that row).
template <class Points>
void drawTrace(std::ostringstream& svg, const Frame& f, const Points& points, const char* colour) {
  svg << "<path fill='none' stroke='" << colour << "' stroke-width='1' stroke-opacity='0.7' d='";
  bool pen_down = false;
  for (const auto& p : points) {
    if (!p.allFinite()) {
      pen_down = false;
      continue;
    }
    svg << (pen_down ? 'L' : 'M') << fmt(f.px(p.y())) << ' ' << fmt(f.py(p.x()));
    pen_down = true;
  }
  svg << "'/>\n";
}

}  // namespace

std::string copPlotSvg(const Program& program, const SeriesTrace& trace, const std::string& title) {
  std::vector<int> polygons;
  for (size_t c = 0; c < program.contacts().size(); ++c)
    if (program.contacts()[c].polygon()) polygons.push_back(static_cast<int>(c));

  const double panel = 260, margin = 60;
  const int columns = std::max<int>(1, static_cast<int>(polygons.size()));
  const double width = margin + columns * (panel + margin);
  const double force_top = polygons.empty() ? 40 : 40 + panel + 60;
  const double height = force_top + 200 + 60;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << fmt(width) << "' height='"
      << fmt(height) << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << fmt(width / 2) << "' y='22' font-size='14' text-anchor='middle'>"
      << escape(title) << "</text>\n";

  for (size_t k = 0; k < polygons.size(); ++k) {
    const int c = polygons[k];
    const ContactModel& contact = program.contacts()[c];
    const auto& vertices = contact.polygon()->vertices();
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (const Vector2d& v : vertices) {
      xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x());
      ymin = std::min(ymin, v.y()), ymax = std::max(ymax, v.y());
    }
    // Equal axis scales, so the foot keeps its shape.
    const double span = 1.15 * std::max(xmax - xmin, ymax - ymin);
    const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
    // Plot with local x up and local y to the left, as a foot seen from above.
    Frame f{margin + static_cast<double>(k) * (panel + margin), 40, panel, panel, cy + span / 2, cy - span / 2,
            cx - span / 2, cx + span / 2};
    axes(svg, f, "local y (m)", "local x (m)", "%.2f");
    svg << "<text x='" << fmt(f.x0 + panel / 2) << "' y='" << fmt(f.y0 - 6)
        << "' font-size='12' text-anchor='middle'>" << escape(contact.name()) << "</text>\n";
    drawOutline(svg, f, vertices);
    if (contact.effortPoint()) drawCross(svg, f, contact.effortPoint()->head<2>());
    drawTrace(svg, f, trace.cop[c], kColors[k % 8]);
  }

  // Normal force of every contact over time.
  double fmax = 1;
  for (const auto& series : trace.normal_force)
    for (double v : series)
      if (std::isfinite(v)) fmax = std::max(fmax, v);
  const double t0 = trace.t.empty() ? 0 : trace.t.front();
  const double t1 = trace.t.empty() || trace.t.back() <= t0 ? t0 + 1 : trace.t.back();
  Frame f{margin, force_top, width - 2 * margin - 120, 200, t0, t1, 0, 1.05 * fmax};
  axes(svg, f, "t (s)", "normal force (N)", "%.4g");
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    svg << "<path fill='none' stroke='" << kColors[c % 8] << "' stroke-width='1' d='";
    bool pen_down = false;
    for (size_t i = 0; i < trace.t.size(); ++i) {
      const double v = trace.normal_force[c][i];
      if (!std::isfinite(v) || !std::isfinite(trace.t[i])) {
        pen_down = false;
        continue;
      }
      svg << (pen_down ? 'L' : 'M') << fmt(f.px(trace.t[i])) << ' ' << fmt(f.py(v));
      pen_down = true;
    }
    svg << "'/>\n<text x='" << fmt(f.x0 + f.w + 10) << "' y='" << fmt(f.y0 + 14 + 16 * static_cast<double>(c))
        << "' font-size='11' fill='" << kColors[c % 8] << "'>" << escape(program.contacts()[c].name())
        << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string comparisonSvg(const std::vector<ComparisonPanel>& panels, const std::string& table,
                          const std::string& title) {
  // One extent for every panel, so that the traces compare at a glance.
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const ComparisonPanel& p : panels)
    for (size_t c = 0; c < p.program->contacts().size(); ++c) {
      const ContactModel& contact = p.program->contacts()[c];
      if (!contact.polygon()) continue;
      for (const Vector2d& v : contact.polygon()->vertices()) {
        const Vector3d w = p.program->pose(static_cast<int>(c)).toWorld(Vector3d(v.x(), v.y(), 0));
        xmin = std::min(xmin, w.x()), xmax = std::max(xmax, w.x());
        ymin = std::min(ymin, w.y()), ymax = std::max(ymax, w.y());
      }
    }
  const double span = 1.1 * std::max(xmax - xmin, ymax - ymin);
  const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;

  std::vector<std::string> lines;
  for (size_t at = 0; at < table.size();) {
    const size_t end = table.find('\n', at);
    const std::string row = table.substr(at, end - at);
    if (row.rfind("|---", 0) != 0) lines.push_back(row);
    at = end == std::string::npos ? table.size() : end + 1;
  }

  const double panel = 260, margin = 60;
  // Wide enough for the panels and for the longest table line (11 px monospace: ~6.7 px per character).
  size_t longest = 0;
  for (const std::string& line : lines) {
    size_t characters = 0;
    for (unsigned char ch : line) characters += (ch & 0xC0) != 0x80;  // UTF-8 lead bytes
    longest = std::max(longest, characters);
  }
  const double width = std::max(margin + static_cast<double>(panels.size()) * (panel + margin), 2 * margin + 6.7 * static_cast<double>(longest));
  const double table_top = 40 + panel + 60;
  const double height = table_top + 16.0 * static_cast<double>(lines.size()) + 30;
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << fmt(std::max(width, 900.0)) << "' height='"
      << fmt(height) << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg << "<text x='" << fmt(width / 2) << "' y='22' font-size='14' text-anchor='middle'>" << escape(title)
      << "</text>\n";
  for (size_t k = 0; k < panels.size(); ++k) {
    const ComparisonPanel& p = panels[k];
    // Top view, world x (forward) up and world y (left) to the left.
    Frame f{margin + static_cast<double>(k) * (panel + margin), 40, panel, panel, cy + span / 2, cy - span / 2,
            cx - span / 2, cx + span / 2};
    axes(svg, f, "world y (m)", "world x (m)", "%.2f");
    const std::string clip = "panel" + std::to_string(k);
    svg << "<clipPath id='" << clip << "'><rect x='" << fmt(f.x0) << "' y='" << fmt(f.y0) << "' width='" << fmt(f.w)
        << "' height='" << fmt(f.h) << "'/></clipPath>\n";
    drawPerpendiculars(svg, f, *p.program, span, clip);
    svg << "<text x='" << fmt(f.x0 + panel / 2) << "' y='" << fmt(f.y0 - 6)
        << "' font-size='12' text-anchor='middle'>" << escape(p.title) << "</text>\n";
    for (size_t c = 0; c < p.program->contacts().size(); ++c) {
      const ContactModel& contact = p.program->contacts()[c];
      if (!contact.polygon()) continue;
      const Pose& pose = p.program->pose(static_cast<int>(c));
      std::vector<Vector2d> outline;
      for (const Vector2d& v : contact.polygon()->vertices())
        outline.push_back(pose.toWorld(Vector3d(v.x(), v.y(), 0)).head<2>());
      drawOutline(svg, f, outline);
      if (contact.effortPoint()) drawCross(svg, f, pose.toWorld(*contact.effortPoint()).head<2>());
      drawTrace(svg, f, p.cop_world[c], kColors[c % 8]);
    }
  }
  for (size_t i = 0; i < lines.size(); ++i)
    svg << "<text x='" << fmt(margin) << "' y='" << fmt(table_top + 16.0 * static_cast<double>(i))
        << "' font-size='11' font-family='monospace' xml:space='preserve'>" << escape(lines[i]) << "</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace forcedist::cli
