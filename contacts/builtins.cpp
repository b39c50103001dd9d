// The built-in contact models, registered together (the CLI, the Python
// module and the tests register them through this one call).
#include "forcedist/contacts/builtins.hpp"

namespace forcedist::contacts {

void registerBuiltins(Registries& registries) {
  registries.contacts.add(polygonPlugin());
  registries.contacts.add(pointPlugin());
  registries.contacts.add(surfacePlugin());
}

}  // namespace forcedist::contacts
