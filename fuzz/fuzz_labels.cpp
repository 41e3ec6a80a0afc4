// libFuzzer target: io::readLabels (a SemanticKITTI .label) against a cloud of size/4 points and
// one of 3. Any input must give a value or a Status error: never a crash, a sanitizer report, a
// leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/io/kitti_scan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  const auto file = fuzz::writeInput("scan.label", fuzz::asBytes(data, size));
  for (const std::size_t points : {size / 4, std::size_t{3}}) {
    core::PointCloud cloud;
    for (std::size_t i = 0; i < points; ++i) cloud.points.push_back({float(i), 0.f, 0.f, 0.f});
    (void)io::readLabels(file, &cloud);
  }
  return 0;
}
