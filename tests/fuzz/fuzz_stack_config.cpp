// libFuzzer target: any bytes as a stack config must load or end in a
// ConfigError naming its place, never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string>

#include "forcedist/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    forcedist::fuzz::loadConfig(text);
  } catch (const forcedist::ConfigError&) {
  }
  return 0;
}
