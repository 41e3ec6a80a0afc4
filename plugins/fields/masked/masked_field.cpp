// masked (FS-): wraps another field source of the same experiment, by id, and sets the field's
// length to 0 outside free space (the paper's FS-DOr. when it wraps the learned field).
#include "orfield/observe/field_builders.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_masked {

using orfield::core::Status;

struct Params {
  std::string source;
  std::string observation = "partial";
  int uniform_filter_size = 1;
  Status validate() const {
    if (source.empty()) return orfield::core::invalidArgument("source must name a field id");
    if (observation != "partial" && observation != "full") {
      return orfield::core::invalidArgument("observation = '" + observation +
                                            "' is not one of: partial, full");
    }
    if (uniform_filter_size < 1 || uniform_filter_size % 2 == 0) {
      return orfield::core::invalidArgument(
          "uniform_filter_size = " + std::to_string(uniform_filter_size) +
          " must be an odd number >= 1");
    }
    return Status::ok();
  }
};

class MaskedField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node source = context.params["source"];
    if (!source || !source.IsScalar()) {
      return orfield::core::invalidArgument(
          "source is required: the id of the field source to mask");
    }
    params_.source = source.as<std::string>();
    params_.observation = context.params["observation"].as<std::string>();
    params_.uniform_filter_size = context.params["uniform_filter_size"].as<int>();
    ORFIELD_RETURN_IF_ERROR(params_.validate());
    if (params_.source == context.id) {
      return orfield::core::invalidArgument("source = '" + params_.source + "' wraps itself");
    }
    if (!context.field_source) {
      return orfield::core::failedPrecondition(
          "masked: the host gives no access to other field sources");
    }
    auto inner = context.field_source(params_.source);
    if (!inner) return inner.status().withContext("masked: source '" + params_.source + "'");
    inner_ = inner.value();
    if (!inner_) return orfield::core::notFound("masked: source '" + params_.source + "' is null");
    return Status::ok();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const auto& free = params_.observation == "full" ? obs.full_free_space : obs.free_space;
    if (!free) {
      return orfield::core::failedPrecondition("masked: the observation has no " +
                                               params_.observation + " free space");
    }
    ORFIELD_RETURN_IF_ERROR(
        inner_->compute(obs, field).withContext("masked(" + params_.source + ")"));
    orfield::observe::uniformFilter(field, params_.uniform_filter_size);
    orfield::observe::maskField(field, *free);
    return Status::ok();
  }

 private:
  Params params_;
  std::shared_ptr<orfield::plugin::FieldSource> inner_;
};

}  // namespace orfield_masked

ORFIELD_REGISTER_FIELD_SOURCE(orfield_masked::MaskedField, "masked",
                              "FS-: another field source with length 0 outside free space");
