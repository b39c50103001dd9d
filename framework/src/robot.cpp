#include "forcedist/robot.hpp"

#include <algorithm>

namespace forcedist {
namespace {

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

int Robot::findLink(const std::string& name) const { return indexOf(linkNames(), name); }
int Robot::findJoint(const std::string& name) const { return indexOf(jointNames(), name); }

}  // namespace forcedist
