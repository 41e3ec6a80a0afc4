// libFuzzer target: io::readGuidance on a guidance_osm.txt route. Any input must give a value or a
// Status error: never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/io/kitti_sequence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)io::readGuidance(fuzz::writeInput("guidance_osm.txt", fuzz::asBytes(data, size)));
  return 0;
}
