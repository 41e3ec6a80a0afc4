// Test support for orfield::learn: small synthetic observations and samples, temporary folders.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "orfield/core/observation.hpp"
#include "orfield/learn/network_spec.hpp"
#include "orfield/observe/dataset_format.hpp"

namespace orfield::learn::test {

// A fresh empty folder under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             (name + "_" + std::to_string(std::random_device{}()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// A tiny network for 32 x 32 grids: 8 channels, downsample 2, depth 1 (side multiple 4).
inline NetworkSpec tinySpec() {
  NetworkSpec s;
  s.base_channels = 8;
  s.downsample = 2;
  s.depth = 1;
  s.context_blocks = 1;
  s.dropout = 0.0;
  return s;
}

inline core::GridGeometry tinyGrid() { return core::GridGeometry::centred(0.5, 32, 32); }

// A road along x with |y| < 3 m in the BEV, the initial field straight ahead, the distance map
// 1 on the route (y = 0) falling to 0 at |y| = 10 m.
inline core::Observation roadObservation(const core::GridGeometry& g) {
  core::Observation obs;
  obs.geometry = g;
  obs.bev = core::Grid<std::array<float, 3>>(g, {0.f, 0.f, 0.f});
  obs.initial_field = core::OrField::uniform(g, {1.f, 0.f});
  obs.distance_map = core::Grid<float>(g, 0.f);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double y = g.centreOf({r, c}).y();
      obs.bev.at(r, c) = std::abs(y) < 3.0 ? std::array<float, 3>{0.3f, 0.1f, 0.8f}
                                           : std::array<float, 3>{0.6f, 0.9f, 0.2f};
      obs.distance_map->at(r, c) = static_cast<float>(std::max(0.0, 1.0 - std::abs(y) / 10.0));
    }
  }
  return obs;
}

// A sample on the road scene whose label turns the straight initial field by `turn_rad` on the
// road's left half and by -turn_rad on its right half; every cell supervised.
inline observe::SampleTensors turnSample(const core::GridGeometry& g, double turn_rad) {
  const core::Observation obs = roadObservation(g);
  observe::SampleTensors s;
  s.rows = g.rows;
  s.cols = g.cols;
  const std::size_t n = g.cellCount();
  s.input.assign(6 * n, 0.f);
  s.target_angle.assign(n, 0.f);
  s.mask.assign(n, 1.f);
  for (std::size_t k = 0; k < n; ++k) {
    for (int ch = 0; ch < 3; ++ch) s.input[ch * n + k] = obs.bev.data()[k][ch];
    s.input[3 * n + k] = 1.f;
    s.input[5 * n + k] = obs.distance_map->data()[k];
    const int col = static_cast<int>(k % static_cast<std::size_t>(g.cols));
    s.target_angle[k] = static_cast<float>(col < g.cols / 2 ? turn_rad : -turn_rad);
  }
  return s;
}

}  // namespace orfield::learn::test
