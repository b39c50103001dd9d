#include "forcedist/contacts/builtins.hpp"

namespace forcedist::contacts {

ContactPlugin pointPlugin() {
  ContactPlugin plugin;
  plugin.name = "point";
  plugin.doc = "one 3D force at the contact origin, in its friction cone (or pyramid: friction_model)";
  plugin.build = [](const ContactCommon& common, const Params&) {
    return ContactModel("point", common, {Vector3d::Zero()});
  };
  return plugin;
}

}  // namespace forcedist::contacts
