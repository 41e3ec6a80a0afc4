// libFuzzer target: sim::loadSimConfig on a simulator config YAML. Any input must give a value or a
// Status error: never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/sim/sim_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)sim::loadSimConfig(fuzz::writeInput("sim.yaml", fuzz::asBytes(data, size)));
  return 0;
}
