#pragma once
#include <string>

#include "forcedist/registry.hpp"

namespace forcedist {

/// dlopen()s a plugin library and lets it register into `registries`. Throws
/// std::runtime_error naming the library when it cannot be opened, lacks the
/// entry points, was built against another plugin ABI, or its registration
/// fails. Libraries are never closed: objects they built may outlive the registry.
void loadPlugin(const std::string& library_path, Registries& registries);

}  // namespace forcedist
