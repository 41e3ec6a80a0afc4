// libFuzzer target: io::readGpsCsv on a GPS CSV. Any input must give a value or a Status error:
// never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/io/gps_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)io::readGpsCsv(fuzz::writeInput("gps.csv", fuzz::asBytes(data, size)));
  return 0;
}
