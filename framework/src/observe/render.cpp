#include "orfield/observe/render.hpp"

#include <chrono>

#include "orfield/observe/picture.hpp"

namespace orfield::observe {

namespace {

void overlayRoute(RgbImage* img, const core::Observation& obs) {
  drawPath(img, obs.geometry, obs.route_window, {255, 255, 255}, 1);
  drawPath(img, obs.geometry, obs.curve, {255, 0, 255}, 1);
}

}  // namespace

core::Expected<RenderResult> renderObservation(const core::Observation& obs, FieldSet& fields,
                                               const std::filesystem::path& out) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return core::ioError("cannot create " + out.string() + ": " + ec.message());
  RenderResult result;
  auto write = [&](const std::string& name, const RgbImage& img) -> core::Status {
    const auto file = out / name;
    ORFIELD_RETURN_IF_ERROR(writePng(file, img));
    result.pictures.push_back(file);
    return core::Status::ok();
  };
  if (!obs.bev.empty()) {
    RgbImage bev = bevPicture(obs.bev);
    overlayRoute(&bev, obs);
    ORFIELD_RETURN_IF_ERROR(write("bev.png", bev));
  }
  if (obs.free_space)
    ORFIELD_RETURN_IF_ERROR(write("free_space.png", maskPicture(*obs.free_space)));
  if (obs.full_free_space) {
    ORFIELD_RETURN_IF_ERROR(write("full_free_space.png", maskPicture(*obs.full_free_space)));
  }
  for (auto& [id, source] : fields.sources) {
    RenderedField rf;
    rf.id = id;
    core::OrField field;
    const auto t0 = std::chrono::steady_clock::now();
    rf.status = source->compute(obs, &field);
    rf.compute_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (rf.status.isOk()) {
      double sum = 0.0;
      for (const auto& v : field.vectors().values()) sum += v.norm();
      rf.mean_strength =
          field.vectors().size() ? sum / static_cast<double>(field.vectors().size()) : 0.0;
      RgbImage img = fieldPicture(field, std::max(8, obs.geometry.rows / 20));
      overlayRoute(&img, obs);
      rf.png = out / ("field_" + id + ".png");
      ORFIELD_RETURN_IF_ERROR(writePng(rf.png, img));
      result.pictures.push_back(rf.png);
    }
    result.fields.push_back(std::move(rf));
  }
  return result;
}

}  // namespace orfield::observe
