# The conformance kit (forcedist::testing): what every plugin must do, for
# plugin authors and the test suite alike. Knows the framework only.
forcedist_layer_library(forcedist_testing testing
  SOURCES fixtures.cpp check_contacts.cpp check_terms.cpp check_solvers.cpp
  PUBLIC_LINK forcedist_framework)
