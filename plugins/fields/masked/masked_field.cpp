// masked (FS-): wraps another field source of the same experiment, by id, and sets the field's
// length to 0 outside free space (the paper's FS-DOr. when it wraps the learned field).
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/field_source_common.hpp"
#include "orfield/plugin/register.hpp"

namespace orfield_masked {

using orfield::core::Status;

class MaskedField : public orfield::plugin::FieldSource {
 public:
  Status configure(const orfield::plugin::PluginContext& context) override {
    const YAML::Node source = context.params["source"];
    if (!source || !source.IsScalar()) {
      return orfield::core::invalidArgument(
          "source is required: the id of the field source to mask");
    }
    source_ = source.as<std::string>();
    if (source_.empty()) return orfield::core::invalidArgument("source must name a field id");
    ORFIELD_RETURN_IF_ERROR(common_.configure(context.params));
    if (source_ == context.id) {
      return orfield::core::invalidArgument("source = '" + source_ + "' wraps itself");
    }
    if (!context.field_source) {
      return orfield::core::failedPrecondition(
          "masked: the host gives no access to other field sources");
    }
    auto inner = context.field_source(source_);
    if (!inner) return inner.status().withContext("masked: source '" + source_ + "'");
    inner_ = inner.value();
    if (!inner_) return orfield::core::notFound("masked: source '" + source_ + "' is null");
    return Status::ok();
  }

  Status compute(const orfield::core::Observation& obs, orfield::core::OrField* field) override {
    if (field == nullptr) return orfield::core::invalidArgument("field must not be null");
    const auto* free = common_.freeSpace(obs);
    if (!free) {
      return orfield::core::failedPrecondition("masked: the observation has no " +
                                               common_.observation + " free space");
    }
    ORFIELD_RETURN_IF_ERROR(inner_->compute(obs, field).withContext("masked(" + source_ + ")"));
    common_.postProcess(field);
    orfield::observe::maskField(field, *free);
    return Status::ok();
  }

 private:
  orfield::observe::FreeSpaceFieldParams common_;  // observation, uniform_filter_size
  std::string source_;
  std::shared_ptr<orfield::plugin::FieldSource> inner_;
};

}  // namespace orfield_masked

ORFIELD_REGISTER_FIELD_SOURCE(orfield_masked::MaskedField, "masked",
                              "FS-: another field source with length 0 outside free space");
