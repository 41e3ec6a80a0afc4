#include "orfield/learn/shipped_model.hpp"

#include <dlfcn.h>

namespace orfield::learn {

namespace {
void anchor() {}  // an address inside liborfield_learn.so itself (hidden, never interposed)
}  // namespace

std::filesystem::path shippedModelDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&anchor), &info) == 0 || info.dli_fname == nullptr) {
    return std::filesystem::path("share") / "orfield" / "models";
  }
  const std::filesystem::path lib = std::filesystem::canonical(info.dli_fname);
  return lib.parent_path().parent_path() / "share" / "orfield" / "models";
}

core::Expected<std::filesystem::path> shippedModelPath(const std::string& name) {
  const std::filesystem::path p = shippedModelDir() / name;
  if (!std::filesystem::exists(p)) {
    return core::notFound("the shipped model " + p.string() +
                          " does not exist (build the project, or set model: to a .pt file)");
  }
  return p;
}

}  // namespace orfield::learn
