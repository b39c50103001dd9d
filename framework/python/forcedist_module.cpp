// Python bindings: a stack loaded from YAML, its instance set from Python
// (wrench, poses, contact states), solved one instance at a time or a whole
// series in one call, the answers as numpy arrays. A series is solved in C++
// with the GIL released, so it costs what `forcedist solve` does per row.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "builtins.hpp"
#include "forcedist/certificates.hpp"
#include "forcedist/error.hpp"
#include "forcedist/stack.hpp"

namespace py = pybind11;
using namespace forcedist;

namespace {

using Matrix3dRowMajor = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

/// A loaded stack with its solution buffer (one per stack: solving reuses it).
class PyStack {
 public:
  PyStack(const std::string& path) : registries_(builtins()), stack_(loadStack(path, registries_)) { init(); }
  PyStack(const std::string& text, const std::string& source, const std::string& base_dir)
      : registries_(builtins()), stack_(loadStackFromString(text, source, base_dir, registries_)) {
    init();
  }

  std::vector<std::string> contacts() const {
    std::vector<std::string> names;
    for (const ContactModel& c : program().contacts()) names.push_back(c.name());
    return names;
  }
  const std::string& description() const { return stack_.description; }
  const std::string& solverType() const { return stack_.solver_type; }
  Vector3d referencePoint() const { return stack_.reference_point; }

  void setWrench(const Vector3d& force, const Vector3d& moment, const std::optional<Vector3d>& reference) {
    refuseRobot("set_wrench");
    Wrench w;
    w.force = force;
    w.moment = moment;
    w.reference_point = reference ? *reference : stack_.reference_point;
    stack_.program->setWrench(w);  // NaN is allowed here: solve() answers invalid_input
  }

  void setPose(const std::string& contact, const Vector3d& position, const Matrix3dRowMajor& rotation) {
    refuseRobot("set_pose");
    Pose pose;
    pose.position = position;
    pose.rotation = rotation;
    stack_.program->setPose(index(contact), pose);
  }

  void setActive(const std::string& contact, bool active) {
    const int c = index(contact);
    if (!stack_.switching || !stack_.switching->isSwitchable(c))
      throw py::value_error("contact '" + contact + "' is not switchable (switchable: true or a ramp_time in the stack)");
    stack_.switching->setActive(c, active);
  }

  void setImposedForce(const std::string& contact, const Vector3d& force) {
    const int c = index(contact);
    if (!stack_.switching || !stack_.switching->isManaged(c))
      throw py::value_error("contact '" + contact + "' is not managed (managed: true in the stack)");
    if (!force.allFinite()) throw py::value_error("the imposed force of '" + contact + "' holds NaN or Inf");
    stack_.switching->setImposedForce(c, force);
  }

  void restart() {
    stack_.solver->resetWarmStart();
    stack_.program->clearPreviousAnswer();
    if (stack_.switching) stack_.switching->restart();
  }

  py::dict solve(double t) {
    {
      py::gil_scoped_release release;
      solveStackInstance(stack_, t, solution_);
    }
    return toDict(solution_);
  }

  /// Rows of [fx, fy, fz, nx, ny, nz] (moment about the stack's reference
  /// point) or [… , px, py, pz]; optional times and per-contact activity.
  py::dict solveSeries(const py::array_t<double, py::array::c_style | py::array::forcecast>& wrenches,
                       const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& times,
                       const std::map<std::string, py::array_t<bool, py::array::c_style | py::array::forcecast>>& active) {
    refuseRobot("solve_series");
    if (wrenches.ndim() != 2 || (wrenches.shape(1) != 6 && wrenches.shape(1) != 9))
      throw py::value_error("wrenches: expected an array of shape (N, 6) or (N, 9), got " + shapeOf(wrenches));
    const py::ssize_t rows = wrenches.shape(0);
    const bool with_reference = wrenches.shape(1) == 9;
    if (times && (times->ndim() != 1 || times->shape(0) != rows))
      throw py::value_error("t: expected shape (" + std::to_string(rows) + ",), got " + shapeOf(*times));
    std::vector<std::pair<int, const bool*>> switches;
    for (const auto& [name, flags] : active) {
      const int c = index(name);
      if (!stack_.switching || !stack_.switching->isSwitchable(c))
        throw py::value_error("active: contact '" + name + "' is not switchable");
      if (flags.ndim() != 1 || flags.shape(0) != rows)
        throw py::value_error("active['" + name + "']: expected shape (" + std::to_string(rows) + ",), got " + shapeOf(flags));
      switches.emplace_back(c, flags.data());
    }

    const Program& p = program();
    const size_t n = static_cast<size_t>(rows);
    Series series(p, n);
    const double* w = wrenches.data();
    const double* t = times ? times->data() : nullptr;
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i) {
        const double* row = w + i * static_cast<size_t>(wrenches.shape(1));
        Wrench wrench;
        wrench.force = Vector3d(row[0], row[1], row[2]);
        wrench.moment = Vector3d(row[3], row[4], row[5]);
        wrench.reference_point = with_reference ? Vector3d(row[6], row[7], row[8]) : stack_.reference_point;
        stack_.program->setWrench(wrench);
        for (const auto& [c, flags] : switches) stack_.switching->setActive(c, flags[i]);
        solveStackInstance(stack_, t ? t[i] : static_cast<double>(i), solution_);
        series.record(i, solution_);
      }
    }
    return series.toDict(p);
  }

 private:
  static Registries builtins() {
    Registries registries;
    cli::registerAllBuiltins(registries);
    return registries;
  }
  void init() { solution_ = makeSolution(*stack_.program); }
  const Program& program() const { return *stack_.program; }

  int index(const std::string& contact) const {
    for (size_t c = 0; c < program().contacts().size(); ++c)
      if (program().contacts()[c].name() == contact) return static_cast<int>(c);
    std::string known;
    for (const ContactModel& c : program().contacts()) known += (known.empty() ? "" : ", ") + c.name();
    throw py::key_error("the stack has no contact '" + contact + "'; contacts are: " + known);
  }

  void refuseRobot(const char* what) const {
    if (stack_.binding)
      throw py::value_error(std::string(what) +
                            ": this stack has a robot (its wrench and poses come from the robot's state); "
                            "from Python, solve stacks without `robot:`");
  }

  template <class Array>
  static std::string shapeOf(const Array& a) {
    std::string s = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  py::dict toDict(const Solution& s) const {
    py::dict out;
    out["status"] = toString(s.status);
    out["reason"] = std::string(s.reason ? s.reason : "");
    out["objective"] = s.objective;
    out["iterations"] = s.iterations;
    out["solve_us"] = s.solve_us;
    out["wrench_residual"] = s.wrench_residual;
    out["x"] = s.x;
    // About the wrench's reference point (certificates.hpp).
    out["certificate"] = s.has_certificate ? py::cast(certificateAbout(program(), s.certificate,
                                                                       program().wrench().reference_point))
                                           : py::none();
    out["unmet_wrench"] = Vector6d(s.unmet_wrench);
    out["contacts"] = contactsDict(s.contacts);
    if (program().robot()) out["joint_torques"] = s.joint_torques;
    if (*s.fallback.policy) {
      py::dict fallback;
      fallback["policy"] = std::string(s.fallback.policy);
      fallback["unmet_wrench"] = Vector6d(s.fallback.unmet_wrench);
      fallback["contacts"] = contactsDict(s.fallback.contacts);
      if (program().robot()) fallback["joint_torques"] = s.fallback.joint_torques;
      out["fallback"] = fallback;
    } else {
      out["fallback"] = py::none();
    }
    return out;
  }

  py::dict contactsDict(const std::vector<ContactResult>& results) const {
    py::dict contacts;
    for (size_t c = 0; c < program().contacts().size(); ++c) {
      const ContactResult& r = results[c];
      py::dict d;
      d["force"] = r.force;
      d["moment"] = r.moment;
      d["cop"] = r.cop;
      d["cop_margin"] = r.cop_margin;
      d["normal_force"] = r.normal_force;
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> vertices(static_cast<Eigen::Index>(r.point_forces.size()), 3);
      for (size_t j = 0; j < r.point_forces.size(); ++j) vertices.row(static_cast<Eigen::Index>(j)) = r.point_forces[j].transpose();
      d["vertex_forces"] = vertices;
      d["phase"] = toString(r.phase);
      d["normal_force_limit"] = r.normal_force_limit;
      contacts[py::str(program().contacts()[c].name())] = d;
    }
    return contacts;
  }

  /// A series' answers in flat buffers, filled without the GIL.
  struct Series {
    Series(const Program& p, size_t rows) : n(rows) {
      status.resize(n);
      for (std::vector<double>* v : {&objective, &solve_us, &wrench_residual}) v->resize(n);
      unmet.resize(6 * n);
      fallback_unmet.resize(6 * n);
      fallback_policy.resize(n);
      iterations.resize(n);
      for (const ContactModel& c : p.contacts()) {
        Contact k;
        k.forces = static_cast<size_t>(c.numForces());
        k.force.resize(3 * n);
        k.fallback_force.resize(3 * n);
        k.moment.resize(3 * n);
        k.cop.resize(2 * n);
        k.cop_margin.resize(n);
        k.normal_force.resize(n);
        k.vertex_forces.resize(3 * k.forces * n);
        k.phase.resize(n);
        contacts.push_back(std::move(k));
      }
    }
    void record(size_t i, const Solution& s) {
      status[i] = s.status;
      objective[i] = s.objective;
      iterations[i] = s.iterations;
      solve_us[i] = s.solve_us;
      wrench_residual[i] = s.wrench_residual;
      fallback_policy[i] = s.fallback.policy;  // static text
      for (size_t a = 0; a < 6; ++a) {
        unmet[6 * i + a] = s.unmet_wrench[static_cast<Eigen::Index>(a)];
        fallback_unmet[6 * i + a] = *s.fallback.policy ? s.fallback.unmet_wrench[static_cast<Eigen::Index>(a)] : 0.0;
      }
      for (size_t c = 0; c < contacts.size(); ++c) {
        Contact& k = contacts[c];
        const ContactResult& r = s.contacts[c];
        for (int a = 0; a < 3; ++a) {
          k.force[3 * i + static_cast<size_t>(a)] = r.force[a];
          k.moment[3 * i + static_cast<size_t>(a)] = r.moment[a];
          k.fallback_force[3 * i + static_cast<size_t>(a)] =
              *s.fallback.policy ? s.fallback.contacts[c].force[a] : std::numeric_limits<double>::quiet_NaN();
        }
        k.cop[2 * i] = r.cop.x();
        k.cop[2 * i + 1] = r.cop.y();
        k.cop_margin[i] = r.cop_margin;
        k.normal_force[i] = r.normal_force;
        for (size_t j = 0; j < k.forces; ++j)
          for (int a = 0; a < 3; ++a) k.vertex_forces[(i * k.forces + j) * 3 + static_cast<size_t>(a)] = r.point_forces[j][a];
        k.phase[i] = r.phase;
      }
    }
    template <class T>
    static py::array_t<T> array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
      py::array_t<T> a(shape);
      std::copy(v.begin(), v.end(), a.mutable_data());
      return a;
    }
    py::dict toDict(const Program& p) const {
      py::dict out;
      py::list statuses;
      for (Status s : status) statuses.append(toString(s));
      const auto N = static_cast<py::ssize_t>(n);
      out["status"] = statuses;
      out["objective"] = array(objective, {N});
      out["iterations"] = array(iterations, {N});
      out["solve_us"] = array(solve_us, {N});
      out["wrench_residual"] = array(wrench_residual, {N});
      out["unmet_wrench"] = array(unmet, {N, 6});
      py::list policies;
      for (const char* name : fallback_policy) policies.append(std::string(name));
      out["fallback_policy"] = policies;
      out["fallback_unmet_wrench"] = array(fallback_unmet, {N, 6});
      py::dict per_contact;
      for (size_t c = 0; c < contacts.size(); ++c) {
        const Contact& k = contacts[c];
        py::dict d;
        d["force"] = array(k.force, {N, 3});
        d["moment"] = array(k.moment, {N, 3});
        d["fallback_force"] = array(k.fallback_force, {N, 3});
        d["cop"] = array(k.cop, {N, 2});
        d["cop_margin"] = array(k.cop_margin, {N});
        d["normal_force"] = array(k.normal_force, {N});
        d["vertex_forces"] = array(k.vertex_forces, {N, static_cast<py::ssize_t>(k.forces), 3});
        py::list phases;
        for (ContactPhase ph : k.phase) phases.append(toString(ph));
        d["phase"] = phases;
        per_contact[py::str(p.contacts()[c].name())] = d;
      }
      out["contacts"] = per_contact;
      return out;
    }

    struct Contact {
      size_t forces = 0;
      std::vector<double> force, fallback_force, moment, cop, cop_margin, normal_force, vertex_forces;
      std::vector<ContactPhase> phase;
    };
    size_t n;
    std::vector<Status> status;
    std::vector<double> objective, solve_us, wrench_residual, unmet, fallback_unmet;
    std::vector<const char*> fallback_policy;
    std::vector<int> iterations;
    std::vector<Contact> contacts;
  };

  Registries registries_;  // outlives the stack: its plugins' builders live here
  Stack stack_;
  Solution solution_;
};

}  // namespace

PYBIND11_MODULE(forcedist, m) {
  m.doc() = "forcedist: distribute a desired net contact wrench over robot contacts (docs/python.md)";
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);

  py::class_<PyStack>(m, "Stack", "A stack config (YAML) loaded, assembled and ready to solve")
      .def(py::init<const std::string&>(), py::arg("path"), "Loads the stack config at `path`")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& base_dir) {
            return std::make_unique<PyStack>(text, "<yaml>", base_dir);
          },
          py::arg("text"), py::arg("base_dir") = ".", "A stack from YAML text; relative paths resolve against base_dir")
      .def_property_readonly("contacts", &PyStack::contacts, "contact names, in the stack's order")
      .def_property_readonly("description", &PyStack::description, "the composed stack, as `forcedist check` prints it")
      .def_property_readonly("solver", &PyStack::solverType)
      .def_property_readonly("reference_point", &PyStack::referencePoint, "world point the desired moments are about, m")
      .def("set_wrench", &PyStack::setWrench, py::arg("force"), py::arg("moment"), py::arg("reference_point") = py::none(),
           "The desired net wrench: world frame, N and N·m, moment about reference_point (default: the stack's)")
      .def("set_pose", &PyStack::setPose, py::arg("contact"), py::arg("position"),
           py::arg("rotation") = Matrix3dRowMajor(Matrix3dRowMajor::Identity()),
           "Moves a contact's frame: origin (world, m) and rotation (3 × 3, local z = normal)")
      .def("set_active", &PyStack::setActive, py::arg("contact"), py::arg("active"),
           "Makes or breaks a switchable contact from the next solve on (docs/switching.md)")
      .def("set_imposed_force", &PyStack::setImposedForce, py::arg("contact"), py::arg("force"),
           "The force a managed contact imposes from the next solve on (its frame, N; docs/switching.md)")
      .def("restart", &PyStack::restart, "Forget warm starts, ramps and the previous answer (force_rate): the next solve starts cold and settled")
      .def("solve", &PyStack::solve, py::arg("t") = 0.0,
           "Solves the current instance at time t (s; ramps use it). Returns a dict: status, reason, objective, "
           "iterations, solve_us, wrench_residual, unmet_wrench, x, certificate, contacts {name: {force, moment, cop, "
           "cop_margin, normal_force, vertex_forces, phase, normal_force_limit}}, fallback (None, or the "
           "infeasibility policy's answer: {policy, unmet_wrench, contacts})")
      .def("solve_series", &PyStack::solveSeries, py::arg("wrenches"), py::arg("t") = py::none(),
           py::arg("active") = std::map<std::string, py::array_t<bool>>{},
           "Solves rows of [fx, fy, fz, nx, ny, nz(, px, py, pz)] in one call (the GIL released). t: times (N,); "
           "active: {contact: bool array (N,)}. Returns arrays: status (list), objective, iterations, solve_us, "
           "wrench_residual (N,), unmet_wrench (N, 6), fallback_policy (list; '' where none), fallback_unmet_wrench "
           "(N, 6), contacts {name: {force (N, 3), fallback_force (N, 3; NaN where no fallback), moment (N, 3), "
           "cop (N, 2), cop_margin, normal_force (N,), vertex_forces (N, k, 3), phase (list)}}");
}
