// The learned field's recipe (sample_recipe.hpp): frontier labels on the full free space.
#include "orfield/learn/sample_recipe.hpp"
#include "orfield/observe/dataset_builder.hpp"
#include "orfield/observe/sequence_frame.hpp"

namespace orfield::learn {

PoolFrame::~PoolFrame() = default;
SampleRecipe::~SampleRecipe() = default;

namespace {

struct FieldFrame : PoolFrame {
  observe::FrameTrainingInputs inputs;
};

class FieldRecipe : public SampleRecipe {
 public:
  FieldRecipe(observe::ObserverParams observation, observe::TrainingLabelParams labels,
              int full_scans)
      : observation_(std::move(observation)), labels_(labels), full_scans_(full_scans) {
    labels_.curve = observation_.curve;  // the sample's initial field as inference builds it
    labels_.initial = observation_.initial;
  }

  core::Expected<std::shared_ptr<const PoolFrame>> load(const io::KittiSequence& sequence,
                                                        std::size_t index) const override {
    observe::SequenceFrameOptions options;
    options.full_scans = full_scans_;
    auto frame = observe::loadSequenceFrame(sequence, index, options);
    if (!frame) return frame.status();
    auto inputs = observe::frameTrainingInputs(*frame, observation_);
    if (!inputs) return inputs.status();
    auto out = std::make_shared<FieldFrame>();
    out->inputs = std::move(*inputs);
    return std::shared_ptr<const PoolFrame>(std::move(out));
  }

  core::Expected<std::optional<observe::SampleTensors>> draw(const PoolFrame& frame,
                                                             std::mt19937_64* rng) const override {
    const auto& in = static_cast<const FieldFrame&>(frame).inputs;
    auto sample = observe::makeTrainingSample(in.partial, in.free, in.blind, labels_, rng);
    if (!sample) return sample.status();
    if (!sample->has_route) return std::optional<observe::SampleTensors>();
    return std::optional<observe::SampleTensors>(observe::toTensors(*sample));
  }

 private:
  observe::ObserverParams observation_;
  observe::TrainingLabelParams labels_;
  int full_scans_;
};

}  // namespace

std::shared_ptr<const SampleRecipe> fieldRecipe(const observe::ObserverParams& observation,
                                                const observe::TrainingLabelParams& labels,
                                                int full_scans) {
  return std::make_shared<FieldRecipe>(observation, labels, full_scans);
}

}  // namespace orfield::learn
