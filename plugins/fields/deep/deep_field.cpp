// deep (DOr.): the learned orientation field. A trained DeepOrField network (orfield::learn)
// predicts per cell the angle offset that turns the initial field into the road's direction;
// the field is the rotated initial field, unit length (or the distance map's confidence), then the
// paper's 15 x 15 uniform filter. FS-DOr. is `masked` over `deep`.
#include "orfield/learn/field_model.hpp"
#include "orfield/learn/shipped_model.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_deep {

using orfield::core::Status;

struct Params {
  std::string model;
  int threads = 1;
  std::string strength = "unit";
  int uniform_filter_size = 15;

  Status validate() const {
    if (threads < 1 || threads > 64)
      return orfield::core::invalidArgument("threads = " + std::to_string(threads) +
                                            " must be in [1, 64]");
    if (strength != "unit" && strength != "distance")
      return orfield::core::invalidArgument("strength = '" + strength +
                                            "' must be unit or distance");
    if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0)
      return orfield::core::invalidArgument(
          "uniform_filter_size = " + std::to_string(uniform_filter_size) +
          " must be an odd number >= 1");
    return Status::ok();
  }
};

class DeepField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    params_.model = context.params["model"].as<std::string>();
    params_.threads = context.params["threads"].as<int>();
    params_.strength = context.params["strength"].as<std::string>();
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    std::filesystem::path file = params_.model;
    if (file.empty()) {
      auto shipped = orfield::learn::shippedModelPath();
      if (!shipped) return shipped.status().withContext("deep");
      file = *shipped;
    } else if (file.is_relative() && !context.config_dir.empty()) {
      file = context.config_dir / file;
    }
    auto model = orfield::learn::FieldModel::load(file);
    if (!model) return model.status().withContext("deep: model");
    model_ = std::make_unique<orfield::learn::FieldModel>(std::move(*model));
    return warmUp();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    if (!model_) return orfield::core::failedPrecondition("deep: compute() before configure()");
    auto learned = model_->predictField(obs, params_.threads);
    if (!learned) return learned.status().withContext("deep");
    *field = std::move(*learned);
    if (params_.strength == "distance") {
      if (!obs.distance_map) {
        return orfield::core::failedPrecondition(
            "deep: strength = distance needs the observation's distance map");
      }
      auto* v = field->vectors().data();
      for (std::size_t k = 0; k < field->vectors().size(); ++k) {
        v[k] *= std::clamp(obs.distance_map->data()[k], 0.f, 1.f);
      }
    }
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    return Status::ok();
  }

 private:
  // One forward on zeros: LibTorch allocates its buffers and picks its kernels on the first call,
  // which would otherwise make the first frame several times slower than the others (in
  // `orfield serve`, a first cycle past the deadline).
  Status warmUp() const {
    const auto& c = model_->card();
    const std::vector<float> zeros(
        static_cast<std::size_t>(c.network.inputChannels()) * c.rows * c.cols, 0.f);
    auto out = model_->predictOffset(zeros, params_.threads);
    return out ? Status::ok() : out.status().withContext("deep: warm-up");
  }

  Params params_;
  std::unique_ptr<orfield::learn::FieldModel> model_;
};

}  // namespace orfield_deep

ORFIELD_REGISTER_FIELD_SOURCE(orfield_deep::DeepField, "deep",
                              "DOr.: the learned orientation field (DeepOrField network)");
