// libFuzzer target: any bytes as a wrench series, a motion series' switching
// columns and a stack's switching columns must end in rows or a ConfigError,
// never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string>

#include "forcedist/activity_series.hpp"
#include "forcedist/error.hpp"
#include "forcedist/wrench_series.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    forcedist::parseWrenchSeries(text, "fuzz.csv", forcedist::Vector3d::Zero());
  } catch (const forcedist::ConfigError&) {
  }
  try {
    forcedist::parseActivitySeries(text, "fuzz.csv", forcedist::fuzz::switchingProgram());
  } catch (const forcedist::ConfigError&) {
  }
  return 0;
}
