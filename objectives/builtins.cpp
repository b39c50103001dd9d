// The built-in objective terms, registered together (the CLI, the Python
// module and the tests register them through this one call).
#include "forcedist/objectives/builtins.hpp"

namespace forcedist::objectives {

void registerBuiltins(Registries& registries) {
  registries.objectives.add(ankleEffortPlugin());
  registries.objectives.add(copMarginPlugin());
  registries.objectives.add(forceNormPlugin());
  registries.objectives.add(jointTorquePlugin());
  registries.objectives.add(wrenchTrackingPlugin());
  registries.objectives.add(copTrackingPlugin());
  registries.objectives.add(forceRatePlugin());
}

}  // namespace forcedist::objectives
