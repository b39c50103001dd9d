#include "forcedist/plugin_loader.hpp"

#include <dlfcn.h>

#include <stdexcept>

#include "forcedist/plugin_api.hpp"

namespace forcedist {

void loadPlugin(const std::string& path, Registries& registries) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw std::runtime_error("cannot load plugin library '" + path + "': " + (why ? why : "?"));
  }
  using VersionFn = int (*)();
  using RegisterFn = void (*)(Registries&);
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "forcedist_plugin_abi_version"));
  auto entry = reinterpret_cast<RegisterFn>(dlsym(handle, "forcedist_register_plugin"));
  if (!version || !entry) {
    dlclose(handle);
    throw std::runtime_error("'" + path +
                             "' is not a forcedist plugin: it does not export "
                             "forcedist_plugin_abi_version and forcedist_register_plugin "
                             "(use FORCEDIST_PLUGIN from forcedist/plugin_api.hpp)");
  }
  const int abi = version();
  if (abi != FORCEDIST_PLUGIN_ABI_VERSION) {
    dlclose(handle);
    throw std::runtime_error("plugin '" + path + "' was built for plugin ABI " +
                             std::to_string(abi) + ", this forcedist has ABI " +
                             std::to_string(FORCEDIST_PLUGIN_ABI_VERSION) + ": rebuild it");
  }
  auto attribute = [&](const std::string& origin) {
    registries.contacts.setOrigin(origin);
    registries.objectives.setOrigin(origin);
    registries.solvers.setOrigin(origin);
  };
  attribute(path);
  try {
    entry(registries);
  } catch (const std::exception& e) {
    attribute("built-in");
    // The library stays open: it may have registered part of itself.
    throw std::runtime_error("plugin '" + path + "' failed to register: " + e.what());
  }
  attribute("built-in");
}

}  // namespace forcedist
