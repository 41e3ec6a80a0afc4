// libFuzzer target: io::parseVelodyneBin and io::readVelodyneBin on the bytes of a KITTI velodyne
// .bin. Any input must give a value or a Status error: never a crash, a sanitizer report, a leak or
// a hang.
#include "fuzz_input.hpp"
#include "orfield/io/kitti_scan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  const std::string_view bytes = fuzz::asBytes(data, size);
  io::ScanReadStats stats;
  (void)io::parseVelodyneBin(bytes, "fuzz input", &stats);
  (void)io::readVelodyneBin(fuzz::writeInput("scan.bin", bytes), &stats);
  return 0;
}
