#include "orfield/learn/shipped_model.hpp"

#include <boost/dll/runtime_symbol_info.hpp>

namespace orfield::learn {

std::filesystem::path shippedModelDir() {
  const std::filesystem::path lib = boost::dll::this_line_location().string();
  return lib.parent_path().parent_path() / "share" / "orfield" / "models";
}

core::Expected<std::filesystem::path> shippedModelPath() {
  const std::filesystem::path p = shippedModelDir() / kShippedModelName;
  if (!std::filesystem::exists(p)) {
    return core::notFound("the shipped model " + p.string() +
                          " does not exist (build the project, or set model: to a .pt file)");
  }
  return p;
}

}  // namespace orfield::learn
