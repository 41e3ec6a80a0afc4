// libFuzzer target: observe::readSample: the bytes up to the first NUL are the .json header, the
// rest its .bin. Any input must give a value or a Status error: never a crash, a sanitizer report,
// a leak or a hang.
#include <algorithm>
#include "fuzz_input.hpp"

#include "orfield/observe/dataset_format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  const std::string_view bytes = fuzz::asBytes(data, size);
  const std::size_t nul = std::min(bytes.find(char(0)), bytes.size());
  fuzz::writeInput("sample.bin", bytes.substr(std::min(nul + 1, bytes.size())));
  (void)observe::readSample(fuzz::writeInput("sample.json", bytes.substr(0, nul)));
  return 0;
}
