#pragma once
// How a term picks its contacts: an explicit `contacts:` list, or a default
// rule. The built-in terms use it; a term plugin may too.
#include <functional>
#include <string>
#include <vector>

#include "forcedist/error.hpp"
#include "forcedist/objective_term.hpp"
#include "forcedist/params.hpp"

namespace forcedist {

/// Indices of the named contacts (ParamError on an unknown or repeated name;
/// a contact switched off in this program is left out), or of every contact
/// that `by_default` accepts when `names` is empty.
inline std::vector<int> selectContacts(const TermBinder& binder,
                                       const std::vector<std::string>& names,
                                       const std::function<bool(const ContactModel&)>& by_default) {
  std::vector<int> selected;
  if (names.empty()) {
    for (size_t i = 0; i < binder.contacts().size(); ++i)
      if (by_default(binder.contacts()[i])) selected.push_back(static_cast<int>(i));
    return selected;
  }
  for (const std::string& name : names) {
    if (binder.isSwitchedOff(name)) continue;
    const int index = binder.findContact(name);
    if (index < 0) {
      std::string known;
      for (const auto& c : binder.contacts()) known += (known.empty() ? "" : ", ") + c.name();
      throw ParamError("contacts", "unknown contact '" + name + "'; contacts are: " + known);
    }
    for (int s : selected)
      if (s == index) throw ParamError("contacts", "contact '" + name + "' is listed twice");
    selected.push_back(index);
  }
  return selected;
}

/// Binds every contact of the program, in order (a term over all its forces).
inline std::vector<ContactSlice> bindEveryContact(TermBinder& binder) {
  std::vector<ContactSlice> slices;
  for (size_t c = 0; c < binder.contacts().size(); ++c) slices.push_back(binder.bindContact(static_cast<int>(c)));
  return slices;
}

/// Binds the named contacts (every contact when `names` is empty) and
/// returns the local indices of their force components, fx, fy, fz of each
/// force in order; a contact's extras (a CoP, a normal moment) are not forces.
inline std::vector<int> bindForceComponents(TermBinder& binder, const std::vector<std::string>& names) {
  std::vector<int> components;
  for (int index : selectContacts(binder, names, [](const ContactModel&) { return true; })) {
    const ContactSlice slice = binder.bindContact(index);
    for (int j = 0; j < slice.num_forces; ++j)
      for (int a = 0; a < 3; ++a) components.push_back(slice.force(j) + a);
  }
  return components;
}

inline ParamSpec contactsParam(const std::string& default_rule) {
  ParamSpec spec = optionalParam("contacts", ParamType::string_list,
                                 "contacts the term applies to (default: " + default_rule + ")");
  spec.default_value = std::vector<std::string>{};
  return spec;
}

}  // namespace forcedist
