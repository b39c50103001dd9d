// Deliberately broken plugins, one per loader failure path. Which one is built
// is chosen by a compile definition.
#include "forcedist/plugin_api.hpp"

#if defined(BROKEN_NO_ENTRY)
extern "C" int not_a_forcedist_plugin() { return 0; }
#elif defined(BROKEN_WRONG_ABI)
extern "C" __attribute__((visibility("default"))) int forcedist_plugin_abi_version() {
  return FORCEDIST_PLUGIN_ABI_VERSION + 100;
}
extern "C" __attribute__((visibility("default"))) void forcedist_register_plugin(forcedist::Registries&) {}
#elif defined(BROKEN_THROWS)
#include <stdexcept>
FORCEDIST_PLUGIN(registries) {
  (void)registries;
  throw std::runtime_error("this plugin refuses to register");
}
#elif defined(BROKEN_DUPLICATE)
FORCEDIST_PLUGIN(registries) {
  forcedist::TermPlugin plugin;
  plugin.name = "ankle_effort";  // already a built-in
  plugin.doc = "clashes";
  registries.objectives.add(plugin);
}
#endif
