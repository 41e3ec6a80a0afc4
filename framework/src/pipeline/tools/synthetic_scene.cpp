#include "orfield/pipeline/tools/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "orfield/core/frame.hpp"

namespace orfield::pipeline {
namespace {

constexpr double kRoadHalfWidthM = 3.5;
constexpr double kGroundHalfWidthM = 6.0;
constexpr double kFacadeHalfWidthM = 7.0;

std::shared_ptr<const core::Frame> straightRoadFrame(const core::Path& route) {
  auto frame = std::make_shared<core::Frame>();
  frame->sequence = "synthetic";
  frame->route = std::make_shared<const core::Path>(route);
  core::GroundTruth truth;
  for (double x = 0.0; x <= 30.0; x += 0.5) truth.future_ego.points.emplace_back(x, 0.0);
  frame->ground_truth = std::move(truth);
  return frame;
}

}  // namespace

core::Observation straightRoadObservation(const core::GridGeometry& geometry) {
  core::Observation obs;
  obs.geometry = geometry;
  obs.bev = core::Grid<std::array<float, 3>>(geometry, {0.f, 0.f, 0.f});
  obs.distance_map = core::Grid<float>(geometry, 0.f);
  core::Grid<std::uint8_t> free(geometry, 0);
  const double half_extent = 0.5 * geometry.resolution_m * std::max(geometry.rows, geometry.cols);
  for (int r = 0; r < geometry.rows; ++r) {
    for (int c = 0; c < geometry.cols; ++c) {
      const double y = std::abs(geometry.centreOf({r, c}).y());
      if (y < kRoadHalfWidthM) free.at(r, c) = 1;
      if (y < kGroundHalfWidthM)
        obs.bev.at(r, c) = {0.25f, 0.42f, 0.5f};  // ground
      else if (y < kFacadeHalfWidthM)
        obs.bev.at(r, c) = {0.2f, 1.0f, 0.9f};  // facade
      obs.distance_map->at(r, c) = static_cast<float>(std::max(0.0, 1.0 - y / half_extent));
    }
  }
  obs.free_space = free;
  obs.full_free_space = std::move(free);
  for (double x = -20.0; x <= 30.0; x += 0.5) obs.route_window.points.emplace_back(x, 0.0);
  obs.curve = obs.route_window;
  obs.route_matched = 40;  // x = 0
  obs.initial_field = core::OrField::uniform(geometry, {1.f, 0.f});
  obs.frame = straightRoadFrame(obs.route_window);
  return obs;
}

}  // namespace orfield::pipeline
