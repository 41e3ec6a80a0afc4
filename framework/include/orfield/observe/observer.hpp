// Observer: builds the core::Observation of one frame (BEV, labels, free space, full-observation
// free space, local route window, curve, initial field and distance map) from the experiment's
// `observation:` settings. Keeps the causal route localisation state between frames.
#pragma once

#include <yaml-cpp/yaml.h>

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/observation.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/bev_raster.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/free_space.hpp"
#include "orfield/observe/initial_field.hpp"
#include "orfield/observe/route_window.hpp"

namespace orfield::observe {

enum class FreeSpaceSource { kNone, kLabels, kGeometric };
enum class RouteAlignment { kCausal, kDtw };

struct ORFIELD_API ObserverParams {
  BevParams bev;
  int past_scans = 0;  // partial observation: the current scan plus up to n past scans
  FreeSpaceSource free_space = FreeSpaceSource::kLabels;
  LabelFreeSpaceParams label_free_space;
  GeometricFreeSpaceParams geometric_free_space;
  RouteWindowParams route;
  RouteAlignment route_alignment = RouteAlignment::kCausal;
  CurveParams curve;
  InitialFieldParams initial;

  core::Status validate() const;
  // Reads an `observation:` map (null = defaults); unknown keys and bad values are errors that
  // name the key. Keys: resolution_m, rows, cols, sensor_height_m, z_min_m, z_max_m,
  // past_scans, free_space (none|labels|geometric), drivable_classes, route_alignment
  // (causal|dtw), swath_m, rdp_epsilon_m, curve (paper_quadratic|piecewise_cubic),
  // clip_distance.
  static core::Expected<ObserverParams> fromYaml(const YAML::Node& node);
  // Every key fromYaml reads, with its value here: fromYaml(toYaml()) gives these parameters.
  YAML::Node toYaml() const;
};

class ORFIELD_API Observer {
 public:
  explicit Observer(ObserverParams params);

  // For route_alignment = dtw: the matched route index of every frame index of the sequence
  // (see dtwAlign); frames beyond the list fall back to the causal localiser.
  void setDtwAlignment(std::vector<std::size_t> route_index_per_frame);

  // The observation of `frame`. Frames without a route give an empty route window and no
  // initial field; free space needs labels (labels source) or points (geometric).
  core::Expected<core::Observation> observe(std::shared_ptr<const core::Frame> frame);

  // Keeps `frame` in the scan history and the route localiser without observing it: for the
  // frames a runner skips, so the next observation sees the same past as in a full run.
  void remember(std::shared_ptr<const core::Frame> frame);

  const ObserverParams& params() const { return params_; }

 private:
  ObserverParams params_;
  CausalRouteLocaliser localiser_;
  std::vector<std::size_t> dtw_;
  std::deque<std::shared_ptr<const core::Frame>> history_;
};

// The current scan with the given past frames moved into its sensor frame (full 4x4 poses).
ORFIELD_API core::PointCloud aggregateScans(const core::Frame& current,
                                            const std::vector<const core::Frame*>& others);

// The paper's index selection inside the contiguous run [0, run_length) of in-window poses:
// floor(k (L - 1) / (n + 1)) for k = 1..n, then L - 1 (distinct, ascending).
ORFIELD_API std::vector<std::size_t> selectScanIndices(std::size_t run_length, int n);

// Per-cell majority vote of the non-zero labels of several label BEVs (ties: the smaller id).
ORFIELD_API core::Grid<std::uint16_t> voteLabels(
    const std::vector<core::Grid<std::uint16_t>>& bevs);

}  // namespace orfield::observe
