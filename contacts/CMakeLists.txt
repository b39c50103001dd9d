# Contact-model plugins. They know only the framework.
forcedist_layer_library(forcedist_contacts contacts
  SOURCES builtins.cpp polygon_contact.cpp point_contact.cpp surface_contact.cpp
  PUBLIC_LINK forcedist_framework)
