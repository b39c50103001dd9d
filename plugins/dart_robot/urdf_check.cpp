#include "urdf_check.hpp"

#include <tinyxml2.h>

#include <filesystem>
#include <set>

#include "forcedist/error.hpp"

namespace forcedist::dart_robot {
namespace fs = std::filesystem;

std::string resolveResource(const std::string& uri, const std::string& urdf_dir,
                            const std::map<std::string, std::string>& packages) {
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const auto it = packages.find(name);
    if (it == packages.end()) return {};
    return (fs::path(it->second) / (slash == std::string::npos ? "" : rest.substr(slash + 1)))
        .lexically_normal()
        .string();
  }
  const std::string path = uri.rfind(file_scheme, 0) == 0 ? uri.substr(file_scheme.size()) : uri;
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(urdf_dir) / p).lexically_normal().string();
}

namespace {

class Checker {
 public:
  Checker(std::string path, const std::map<std::string, std::string>& packages)
      : path_(std::move(path)), dir_(fs::path(path_).parent_path().string()), packages_(packages) {}

  void run() {
    if (!fs::is_regular_file(path_)) throw ConfigError(path_ + ": URDF file not found");
    if (doc_.LoadFile(path_.c_str()) != tinyxml2::XML_SUCCESS)
      throw ConfigError(path_ + ":" + std::to_string(doc_.ErrorLineNum()) + ": malformed XML: " +
                        doc_.ErrorStr());
    const tinyxml2::XMLElement* robot = doc_.FirstChildElement("robot");
    if (!robot) throw ConfigError(path_ + ": no <robot> element");

    std::set<std::string> links, children;
    for (auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
      const std::string name = nameOf(link);
      if (!links.insert(name).second) fail(link, "a second link named '" + name + "'");
      for (const char* tag : {"visual", "collision"})
        for (auto* shape = link->FirstChildElement(tag); shape; shape = shape->NextSiblingElement(tag))
          checkMesh(shape);
    }
    if (links.empty()) fail(robot, "the robot has no <link>");

    std::set<std::string> joints;
    for (auto* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
      const std::string name = nameOf(joint);
      if (!joints.insert(name).second) fail(joint, "a second joint named '" + name + "'");
      const char* type = joint->Attribute("type");
      const std::string t = type ? type : "";
      if (t != "revolute" && t != "continuous" && t != "prismatic" && t != "fixed")
        fail(joint, "joint type '" + t +
                        "' is not supported (revolute, continuous, prismatic and fixed are; the root "
                        "link gets the floating joint)");
      for (const char* end : {"parent", "child"}) {
        const tinyxml2::XMLElement* e = joint->FirstChildElement(end);
        const char* link = e ? e->Attribute("link") : nullptr;
        if (!link) fail(joint, std::string("no <") + end + " link=\"…\"/>");
        if (!links.count(link)) fail(e, std::string(end) + " link '" + link + "' is not defined");
        if (std::string(end) == "child" && !children.insert(link).second)
          fail(e, std::string("link '") + link + "' is the child of two joints");
      }
      if (t == "revolute" || t == "prismatic") {
        const tinyxml2::XMLElement* limit = joint->FirstChildElement("limit");
        if (!limit) fail(joint, "a " + t + " joint needs a <limit lower upper effort velocity/>");
      }
    }
    int roots = 0;
    for (const std::string& link : links) roots += children.count(link) ? 0 : 1;
    if (roots != 1)
      fail(robot, "expected exactly one root link (a link that is no joint's child), found " +
                      std::to_string(roots));
  }

 private:
  [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& what) const {
    std::string where = path_ + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name();
    if (const char* name = e->Attribute("name")) where += std::string(" name='") + name + "'";
    throw ConfigError(where + ">: " + what);
  }

  std::string nameOf(const tinyxml2::XMLElement* e) const {
    const char* name = e->Attribute("name");
    if (!name || !*name) fail(e, "has no name");
    return name;
  }

  void checkMesh(const tinyxml2::XMLElement* shape) const {
    const tinyxml2::XMLElement* geometry = shape->FirstChildElement("geometry");
    const tinyxml2::XMLElement* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
    if (!mesh) return;
    const char* file = mesh->Attribute("filename");
    if (!file) fail(mesh, "no filename");
    const std::string resolved = resolveResource(file, dir_, packages_);
    if (resolved.empty())
      fail(mesh, std::string("'") + file + "': package not given under robot.packages");
    if (!fs::is_regular_file(resolved))
      fail(mesh, std::string("mesh '") + file + "' not found (looked for " + resolved + ")");
  }

  std::string path_, dir_;
  const std::map<std::string, std::string>& packages_;
  tinyxml2::XMLDocument doc_;
};

}  // namespace

void checkUrdf(const std::string& urdf_path, const std::map<std::string, std::string>& packages) {
  Checker(urdf_path, packages).run();
}

}  // namespace forcedist::dart_robot
