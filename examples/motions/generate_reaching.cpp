// Generates motions/reaching.csv: the net contact wrench of a ~60 kg humanoid
// performing a 45.8 s reaching motion in double support, sampled every 10 ms
// (4580 rows, as in the paper's CMU reaching motion).
//
// The motion is a centroidal trajectory, not motion capture: a CoM that sways
// side to side, shifts forward to reach, squats and rises, with fast
// reach-and-return bursts, plus a rate of change of centroidal angular momentum
// (arm swing, torso twist). Newton–Euler on the centroid gives the wrench:
//   f = m (c̈ + g ẑ),   n_O = c × f + L̇   (moment about the world origin).
// The program refuses to write a series whose ZMP leaves the feet's support
// rectangle (with a margin) or whose shear exceeds half the friction limit, so
// the series is feasible for the double-support stack by construction.
//
//   forcedist_generate_reaching > examples/motions/reaching.csv
#include <cmath>
#include <cstdio>

namespace {

constexpr double kMass = 60.0, kGravity = 9.81, kPi = 3.14159265358979323846;
constexpr double kDuration = 45.8, kStep = 0.01;

// Smoothly 0 → 1 over [a, a + ramp] and back to 0 over [b − ramp, b].
double window(double t, double a, double b, double ramp) {
  if (t <= a || t >= b) return 0;
  if (t < a + ramp) return 0.5 - 0.5 * std::cos(kPi * (t - a) / ramp);
  if (t > b - ramp) return 0.5 - 0.5 * std::cos(kPi * (b - t) / ramp);
  return 1;
}

struct Vec3 {
  double x, y, z;
};

// CoM position, m. Each component is a sum of windowed sinusoids.
Vec3 com(double t) {
  const double w = window(t, 0.0, kDuration, 2.0);
  const double reach = window(t, 8.0, 20.0, 2.5);        // lean forward to reach
  const double squat = window(t, 22.0, 36.0, 3.0);       // crouch, then rise
  const double burst = window(t, 12.0, 18.0, 1.0) + window(t, 38.0, 43.0, 1.0);
  Vec3 c;
  c.x = 0.03 + w * (0.025 * std::sin(2 * kPi * t / 9.16)) + 0.035 * reach +
        burst * 0.018 * std::sin(2 * kPi * t / 1.3);
  c.y = w * (0.085 * std::sin(2 * kPi * t / 6.1) + 0.01 * std::sin(2 * kPi * t / 2.3));
  c.z = 0.80 - 0.09 * squat + w * 0.012 * std::sin(2 * kPi * t / 1.7);
  return c;
}

// Rate of change of centroidal angular momentum about the CoM, N·m.
Vec3 angularMomentumRate(double t) {
  const double w = window(t, 0.0, kDuration, 2.0);
  const double burst = window(t, 12.0, 18.0, 1.0) + window(t, 38.0, 43.0, 1.0);
  return {w * 6.0 * std::sin(2 * kPi * t / 3.7) + burst * 4.0 * std::sin(2 * kPi * t / 1.1),
          w * 5.0 * std::sin(2 * kPi * t / 2.9) + burst * 5.0 * std::sin(2 * kPi * t / 1.3),
          w * 9.0 * std::sin(2 * kPi * t / 4.3)};
}

}  // namespace

int main() {
  // Support rectangle of the two feet of examples/stacks/double_support.yaml.
  const double x_min = -0.08, x_max = 0.14, y_min = -0.16, y_max = 0.16, margin = 0.015;
  const double mu = 0.7;
  std::printf("t,fx,fy,fz,nx,ny,nz\n");
  const int rows = static_cast<int>(std::lround(kDuration / kStep));
  for (int i = 0; i < rows; ++i) {
    const double t = i * kStep, h = 1e-4;
    const Vec3 c = com(t), cp = com(t + h), cm = com(t - h);
    // c̈ by a central difference of the analytic trajectory (error ~1e-8 m/s²).
    const Vec3 a{(cp.x - 2 * c.x + cm.x) / (h * h), (cp.y - 2 * c.y + cm.y) / (h * h),
                 (cp.z - 2 * c.z + cm.z) / (h * h)};
    const Vec3 f{kMass * a.x, kMass * a.y, kMass * (a.z + kGravity)};
    const Vec3 L = angularMomentumRate(t);
    const Vec3 n{c.y * f.z - c.z * f.y + L.x, c.z * f.x - c.x * f.z + L.y,
                 c.x * f.y - c.y * f.x + L.z};
    const double zmp_x = -n.y / f.z, zmp_y = n.x / f.z;
    if (zmp_x < x_min + margin || zmp_x > x_max - margin || zmp_y < y_min + margin ||
        zmp_y > y_max - margin || std::hypot(f.x, f.y) > 0.5 * mu * f.z) {
      std::fprintf(stderr, "t=%.2f: ZMP (%.3f, %.3f) or shear %.1f N out of bounds\n", t, zmp_x,
                   zmp_y, std::hypot(f.x, f.y));
      return 1;
    }
    std::printf("%.2f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", t, f.x, f.y, f.z, n.x, n.y, n.z);
  }
  return 0;
}
