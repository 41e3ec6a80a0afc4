// The shipped models: models/deeporfield.pt (DeepOrField) and models/end_to_end.pt (the end-to-end
// baseline), each with its .json card, of the source tree, copied
// to <build>/share/orfield/models/ and installed to <prefix>/share/orfield/models/. Found from
// the location of liborfield_learn.so itself, so the build tree and an install both work.
#pragma once

#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"

namespace orfield::learn {

inline constexpr const char* kShippedModelName = "deeporfield.pt";
inline constexpr const char* kShippedTrajectoryModelName = "end_to_end.pt";

// <dir of liborfield_learn.so>/../share/orfield/models; not checked for existence.
ORFIELD_API std::filesystem::path shippedModelDir();
// shippedModelDir() / name, or notFound naming where it looked.
ORFIELD_API core::Expected<std::filesystem::path> shippedModelPath(
    const std::string& name = kShippedModelName);

}  // namespace orfield::learn
