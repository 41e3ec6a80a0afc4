// The training run's loss curve picture (loss.png): training loss per log window and the
// validation loss, in half-turns and degrees, over iterations. Private to orfield_learn.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "orfield/core/status.hpp"

namespace orfield::learn {

// `records`: train.jsonl lines ({"iteration", "loss", "val_loss"?}). Written atomically.
core::Status writeLossCurve(const std::vector<nlohmann::json>& records,
                            const std::filesystem::path& png, const std::string& title);

}  // namespace orfield::learn
