#include "orfield/pipeline/reports/render_frame.hpp"

#include <chrono>

namespace orfield::pipeline {
namespace {

// The driven future in the ego frame, when the frame carries its ground truth.
core::Path truthOf(const core::Observation& obs) {
  if (obs.frame && obs.frame->ground_truth) return obs.frame->ground_truth->future_ego;
  return {};
}

double meanStrength(const core::OrField& field) {
  double sum = 0.0;
  for (const auto& v : field.vectors().values()) sum += v.norm();
  return field.vectors().size() ? sum / static_cast<double>(field.vectors().size()) : 0.0;
}

class PictureWriter {
 public:
  PictureWriter(std::filesystem::path out, RenderResult* result)
      : out_(std::move(out)), result_(result) {}
  core::Status write(const std::string& name, const observe::RgbImage& image) {
    const auto file = out_ / name;
    ORFIELD_RETURN_IF_ERROR(observe::writePng(file, image));
    result_->pictures.push_back(file);
    return core::Status::ok();
  }
  const std::filesystem::path& out() const { return out_; }

 private:
  std::filesystem::path out_;
  RenderResult* result_;
};

core::Status renderFields(const core::Observation& obs, observe::FieldSet& fields,
                          const FrameLabel& label, const core::Path& truth, PictureWriter* writer,
                          RenderResult* result) {
  for (auto& [id, source] : fields.sources) {
    RenderedField rf;
    rf.id = id;
    core::OrField field;
    const auto t0 = std::chrono::steady_clock::now();
    rf.status = source->compute(obs, &field);
    rf.compute_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (rf.status.isOk()) {
      rf.mean_strength = meanStrength(field);
      const std::string name = "field_" + id + ".png";
      ORFIELD_RETURN_IF_ERROR(
          writer->write(name, composed(fieldPanel(label, id, field, obs, truth))));
      rf.png = writer->out() / name;
    }
    result->fields.push_back(std::move(rf));
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<RenderResult> renderFrame(const core::Observation& obs, observe::FieldSet& fields,
                                         const std::filesystem::path& out,
                                         const FrameLabel& label) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return core::ioError("cannot create " + out.string() + ": " + ec.message());
  RenderResult result;
  PictureWriter writer(out, &result);
  const core::Path truth = truthOf(obs);
  if (!obs.bev.empty())
    ORFIELD_RETURN_IF_ERROR(writer.write("bev.png", composed(bevPanel(label, obs, truth))));
  if (obs.free_space) {
    ORFIELD_RETURN_IF_ERROR(writer.write(
        "free_space.png", composed(freeSpacePanel(label, "free space", *obs.free_space, obs))));
  }
  if (obs.full_free_space) {
    ORFIELD_RETURN_IF_ERROR(
        writer.write("full_free_space.png",
                     composed(freeSpacePanel(label, "full free space (past and future scans)",
                                             *obs.full_free_space, obs))));
  }
  ORFIELD_RETURN_IF_ERROR(renderFields(obs, fields, label, truth, &writer, &result));
  return result;
}

}  // namespace orfield::pipeline
