// The input tensor of a network from an observation: the channels of the 6-channel sample layout
// (observe/dataset_format.hpp: 3 BEV, initial field x, y, distance map) that `channels` names,
// stacked [C, H, W] row-major. Private to orfield_learn (the field model, the trajectory model
// and the end-to-end recipe share it).
#pragma once

#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/learn/model_card.hpp"

namespace orfield::learn {

// Errors name a missing channel (no BEV, initial field or distance map) or a non-finite value
// with its channel and cell.
core::Expected<std::vector<float>> stackChannels(const core::Observation& obs,
                                                 const std::vector<int>& channels);

// An input of `values` floats fits the card's [C, H, W], and `threads` is in [1, 64].
core::Status checkForwardInput(const ModelCard& card, std::size_t values, int threads);

}  // namespace orfield::learn
