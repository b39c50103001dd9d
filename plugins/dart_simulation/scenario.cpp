#include "forcedist/simulation/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "forcedist/error.hpp"

namespace forcedist::simulation {
namespace fs = std::filesystem;

// The ramps are quintic (smootherstep): position, velocity and acceleration
// all start and end continuous, so a window never steps the contact forces.
Vector3d Window::at(double t) const {
  auto smooth = [](double u) { return u * u * u * (u * (6 * u - 15) + 10); };
  double s = 0;
  if (t > start && t < end) {
    s = 1;
    if (ramp > 0 && t < start + ramp) s = smooth((t - start) / ramp);
    if (ramp > 0 && t > end - ramp) s = smooth((end - t) / ramp);
  }
  return s * offset;
}

namespace {

/// A contact whose normal is within ~30° of vertical stands on the ground.
constexpr double kGroundNormalCosine = 0.866;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& what) const {
    std::string where = source_;
    if (node.IsDefined() && node.Mark().line >= 0)
      where += ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
    throw ConfigError(where + ": " + path + ": " + what);
  }

  void keys(const YAML::Node& map, const std::string& path, const std::set<std::string>& known) const {
    if (!map.IsMap()) fail(map, path, "expected a map of key: value");
    for (const auto& entry : map) {
      const std::string name = key(entry.first, path);
      if (!known.count(name)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(entry.first, path + "." + name, "unknown key; expected one of: " + list);
      }
    }
  }

  double number(const YAML::Node& node, const std::string& path, double min = -HUGE_VAL) const {
    double v = 0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
      fail(node, path, "expected a finite number");
    if (v < min) fail(node, path, "must be ≥ " + std::to_string(min));
    return v;
  }
  double number(const YAML::Node& map, const char* key, const std::string& path, double fallback,
                double min = -HUGE_VAL) const {
    const YAML::Node n = map[key];
    return n ? number(n, path + "." + key, min) : fallback;
  }

  Vector3d vec3(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, path, "expected [x, y, z]");
    return Vector3d(number(node[0], path + "[0]"), number(node[1], path + "[1]"), number(node[2], path + "[2]"));
  }
  Vector3d vec3(const YAML::Node& map, const char* key, const std::string& path, const Vector3d& fallback) const {
    const YAML::Node n = map[key];
    return n ? vec3(n, path + "." + key) : fallback;
  }

  std::string string(const YAML::Node& node, const std::string& path) const {
    if (!node || !node.IsScalar() || node.Scalar().empty()) fail(node, path, "expected a name");
    return node.Scalar();
  }

  Pose pose(const YAML::Node& node, const std::string& path) const {
    keys(node, path, {"position", "rpy"});
    if (!node["position"]) fail(node, path + ".position", "missing");
    return Pose::fromRpy(vec3(node["position"], path + ".position"), vec3(node, "rpy", path, Vector3d::Zero()));
  }

  std::vector<Window> windows(const YAML::Node& list, const std::string& path, const char* offset_key) const {
    std::vector<Window> out;
    if (!list) return out;
    if (!list.IsSequence()) fail(list, path, "expected a list");
    for (size_t i = 0; i < list.size(); ++i) out.push_back(window(list[i], path + "[" + std::to_string(i) + "]", offset_key));
    return out;
  }

  Window window(const YAML::Node& node, const std::string& path, const char* offset_key) const {
    Window w;
    if (!node[offset_key]) fail(node, path + "." + offset_key, "missing");
    w.offset = vec3(node[offset_key], path + "." + offset_key);
    w.start = number(node, "start", path, 0, 0);
    w.end = number(node, "end", path, HUGE_VAL);
    w.ramp = number(node, "ramp", path, 1.0, 0);
    if (!node["end"]) fail(node, path + ".end", "missing");
    if (w.end <= w.start || 2 * w.ramp > w.end - w.start)
      fail(node, path, "needs start < end and 2 ramp ≤ end − start");
    return w;
  }

  Gains gains(const YAML::Node& map, const char* key, const std::string& path, const Gains& fallback) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    keys(n, path + "." + key, {"kp", "kd", "weight"});
    const std::string p = path + "." + key;
    return {number(n, "kp", p, fallback.kp, 0), number(n, "kd", p, fallback.kd, 0),
            number(n, "weight", p, fallback.weight, 0)};
  }

 /// A map's key as text: a list or a map as a key is refused where it is.
  std::string key(const YAML::Node& key_node, const std::string& path) const {
    if (!key_node.IsScalar()) fail(key_node, path, "expected a name as the key, not a list or a map");
    return key_node.Scalar();
  }

 private:
  std::string source_;
};

// The sections of a scenario, each into `s`.
void readWorld(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node world = root["world"]) {
    r.keys(world, "world", {"ground_friction", "boxes"});
    s.ground_friction = r.number(world, "ground_friction", "world", s.ground_friction, 0);
    if (const YAML::Node boxes = world["boxes"]) {
      if (!boxes.IsSequence()) r.fail(boxes, "world.boxes", "expected a list of boxes");
      for (size_t i = 0; i < boxes.size(); ++i) {
        const std::string p = "world.boxes[" + std::to_string(i) + "]";
        const YAML::Node b = boxes[i];
        r.keys(b, p, {"name", "position", "rpy", "size", "friction"});
        WorldBox box;
        box.name = b["name"] ? r.string(b["name"], p + ".name") : "box" + std::to_string(i);
        if (!b["position"] || !b["size"]) r.fail(b, p, "needs position and size");
        box.pose = Pose::fromRpy(r.vec3(b["position"], p + ".position"), r.vec3(b, "rpy", p, Vector3d::Zero()));
        box.size = r.vec3(b["size"], p + ".size");
        if ((box.size.array() <= 0).any()) r.fail(b["size"], p + ".size", "every side must be > 0");
        box.friction = r.number(b, "friction", p, box.friction, 0);
        s.boxes.push_back(box);
      }
    }
  }
}

void readInitial(const Reader& r, const YAML::Node& root, const Robot& robot, Scenario& s) {
  const YAML::Node initial = root["initial"];
  if (!initial) r.fail(root, "initial", "missing: where the contacts start (initial.contacts)");
  r.keys(initial, "initial", {"posture", "contacts", "com"});
  if (const YAML::Node posture = initial["posture"]) {
    if (!posture.IsMap()) r.fail(posture, "initial.posture", "expected a map of joint: angle");
    for (const auto& entry : posture) {
      const std::string joint = r.key(entry.first, "initial.posture");
      if (robot.findJoint(joint) < 0)
        r.fail(entry.first, "initial.posture." + joint, "the robot has no joint '" + joint + "'");
      s.posture[joint] = r.number(entry.second, "initial.posture." + joint);
    }
  }
  const YAML::Node contacts = initial["contacts"];
  if (!contacts || !contacts.IsMap()) r.fail(initial, "initial.contacts", "expected a map of contact: {position, rpy}");
  const auto& models = s.stack.program->contacts();
  for (const auto& entry : contacts) {
    const std::string name = r.key(entry.first, "initial.contacts");
    bool known = false;
    for (const ContactModel& c : models) known = known || c.name() == name;
    if (!known) r.fail(entry.first, "initial.contacts." + name, "the stack has no contact '" + name + "'");
  }
  for (const ContactModel& c : models) {
    const YAML::Node n = contacts[c.name()];
    if (!n) r.fail(contacts, "initial.contacts." + c.name(), "missing: every contact of the stack starts somewhere");
    s.contact_start.push_back(r.pose(n, "initial.contacts." + c.name()));
  }
  if (const YAML::Node com = initial["com"]) {
    if (!com.IsSequence() || com.size() != 2) r.fail(com, "initial.com", "expected [x, y] (world, m)");
    s.com_start = Vector2d(r.number(com[0], "initial.com[0]"), r.number(com[1], "initial.com[1]"));
  } else {
    int ground = 0;
    for (const Pose& p : s.contact_start)
      if (p.rotation.col(2).z() > kGroundNormalCosine) s.com_start += p.position.head<2>(), ++ground;
    if (ground == 0) r.fail(initial, "initial.com", "missing: no contact faces up, so give where the CoM starts");
    s.com_start /= ground;
  }
}

void readMotion(const Reader& r, const YAML::Node& root, const Robot& robot, Scenario& s) {
  if (const YAML::Node motion = root["motion"]) {
    r.keys(motion, "motion", {"com", "points"});
    s.com = r.windows(motion["com"], "motion.com", "offset");
    if (const YAML::Node points = motion["points"]) {
      if (!points.IsSequence()) r.fail(points, "motion.points", "expected a list");
      for (size_t i = 0; i < points.size(); ++i) {
        const std::string p = "motion.points[" + std::to_string(i) + "]";
        r.keys(points[i], p, {"link", "point", "windows"});
        PointTarget target;
        target.link_name = r.string(points[i]["link"], p + ".link");
        target.link = robot.findLink(target.link_name);
        if (target.link < 0) r.fail(points[i]["link"], p + ".link", "the robot has no link '" + target.link_name + "'");
        target.point = r.vec3(points[i], "point", p, Vector3d::Zero());
        target.windows = r.windows(points[i]["windows"], p + ".windows", "offset");
        s.points.push_back(target);
      }
    }
  }
}

void readTracker(const Reader& r, const YAML::Node& root, const Robot& robot, Scenario& s) {
  if (const YAML::Node tracker = root["tracker"]) {
    r.keys(tracker, "tracker", {"com", "posture", "points", "orientation", "upright_link", "contact_kd"});
    TrackerSettings& t = s.tracker;
    t.com = r.gains(tracker, "com", "tracker", t.com);
    t.posture = r.gains(tracker, "posture", "tracker", t.posture);
    t.points = r.gains(tracker, "points", "tracker", t.points);
    t.orientation = r.gains(tracker, "orientation", "tracker", t.orientation);
    t.contact_kd = r.number(tracker, "contact_kd", "tracker", t.contact_kd, 0);
    if (tracker["upright_link"]) {
      t.upright_link = r.string(tracker["upright_link"], "tracker.upright_link");
      t.upright = robot.findLink(t.upright_link);
      if (t.upright < 0) r.fail(tracker["upright_link"], "tracker.upright_link", "the robot has no link '" + t.upright_link + "'");
    }
  }
}

void readCriteria(const Reader& r, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node criteria = root["criteria"]) {
    r.keys(criteria, "criteria", {"normal_force_rms", "cop_rms", "slip", "tilt_deg", "min_height", "effort", "com_tracking", "warmup"});
    Criteria& c = s.criteria;
    c.normal_force_rms = r.number(criteria, "normal_force_rms", "criteria", c.normal_force_rms, 0);
    c.cop_rms = r.number(criteria, "cop_rms", "criteria", c.cop_rms, 0);
    c.slip = r.number(criteria, "slip", "criteria", c.slip, 0);
    c.tilt_deg = r.number(criteria, "tilt_deg", "criteria", c.tilt_deg, 0);
    c.min_height = r.number(criteria, "min_height", "criteria", c.min_height, 0);
    c.effort = r.number(criteria, "effort", "criteria", c.effort, 0);
    c.com_tracking = r.number(criteria, "com_tracking", "criteria", c.com_tracking, 0);
    c.warmup = r.number(criteria, "warmup", "criteria", c.warmup, 0);
  }
}

}  // namespace

Scenario loadScenario(const std::string& path, Registries& registries) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the scenario");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax: " + e.msg);
  }
  const Reader r(path);
  r.keys(root, "scenario", {"stack", "duration", "step", "world", "initial", "motion", "tracker", "criteria", "log_interval"});
  const fs::path dir = fs::path(path).parent_path();
  Scenario s;
  s.source = path;
  const std::string stack_path = (dir / r.string(root["stack"], "stack")).lexically_normal().string();
  try {
    s.stack = loadStack(stack_path, registries);
  } catch (const ConfigError& e) {
    r.fail(root["stack"], "stack", e.what());
  }
  if (!s.stack.robot) r.fail(root["stack"], "stack", "the stack has no `robot:`: a simulation needs one");
  const Robot& robot = *s.stack.robot;
  s.duration = r.number(root, "duration", "duration", s.duration, 0);
  s.step = r.number(root, "step", "step", s.step, 1e-5);
  s.log_interval = r.number(root, "log_interval", "log_interval", s.log_interval, 0);
  readWorld(r, root, s);
  readInitial(r, root, robot, s);
  readMotion(r, root, robot, s);
  readTracker(r, root, robot, s);
  readCriteria(r, root, s);
  return s;
}

}  // namespace forcedist::simulation
