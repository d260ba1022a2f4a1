// libFuzzer target for the scenario loader: any input must either load or throw InputError; anything else
// (a crash, another exception, a sanitizer report) is a bug. See README, "Fuzzing".
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.hpp"
#include "scenario/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pfdrive::scenario::Scenario s = pfdrive::scenario::parseScenario(text, "fuzz.yaml", "/tmp");
    // What the runner checks once the net is known: the circuit of the default net.
    pfdrive::scenario::validateAgainstRoad(s, 2, 766.0);
  } catch (const pfdrive::InputError&) {
    // Bad input, reported: fine.
  }
  return 0;
}
