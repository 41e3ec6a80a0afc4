// libFuzzer target: learn::ModelCard::read on a model card JSON. Any input must give a value or a
// Status error: never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/learn/model_card.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)learn::ModelCard::read(fuzz::writeInput("model.card.json", fuzz::asBytes(data, size)));
  return 0;
}
