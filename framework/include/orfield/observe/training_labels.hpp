// Training labels for the learned field: frontiers of the full free space, a synthetic route
// between two frontiers (Dijkstra, >= 32 m), route noise (shift and rotation), augmentation by
// inverse warping, the label field as a target angle and a supervision mask. Cells and radians.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/or_field.hpp"
#include "orfield/core/path.hpp"
#include "orfield/core/typed_grid.hpp"
#include "orfield/export.hpp"
#include "orfield/observe/bev_raster.hpp"
#include "orfield/observe/curve.hpp"
#include "orfield/observe/initial_field.hpp"

namespace orfield::observe {

// What the label field is inside free space. kGradient: the paper's EDT iso-line field towards
// the target frontier (the Gr. field). kRouteTangent: the direction of the nearest segment of the
// clean synthetic route (before its noise; RDP-simplified), i.e. the Ne. field of the route the
// noisy one was made from; that route runs along the middle of the road (a Dijkstra that keeps
// off the free-space edges), as an OSM way does, not the shortest path's corner-cutting line.
// Outside free space both point back in (the Gr. field's outside part).
enum class LabelField { kGradient, kRouteTangent };

struct ORFIELD_API TrainingLabelParams {
  int border_cells = 8;           // free cells this close to the edge are frontier
  int major_blind_cells = 160;    // unobserved components at least this big make frontiers
  int min_frontier_cells = 40;    // smaller frontier clusters are dropped
  double min_route_m = 32.0;      // the route between frontiers is longer than this
                                  // (paper: 200 cells at 0.16 m; metric here, any grid)
  double shift_m = 16.0;          // route noise: translation U(-s, s) per axis [m]
  double rotation_noise_deg = 0;  // route noise: rotation U(-a, a) about the ego (paper: 0)
  double p_augment = 0.5;         // augmentation as a whole, then each part independently:
  double p_rotate = 0.5;          //   rotation U(0, 2 pi) about the grid centre
  double p_flip = 0.5;            //   mirror of the column axis (left <-> right)
  double p_dropout = 0.5;         //   up to dropout_fraction of the BEV cells zeroed
  double dropout_fraction = 0.25;
  LabelField field = LabelField::kGradient;  // `field: gradient | route_tangent`
  double route_rdp_m = 1.0;                  // kRouteTangent: RDP tolerance of the clean route
  // Route shape noise, as an OSM way is drawn (0: off, the paper): the route is kept only at
  // vertices about route_decimation_m apart (plus its ends), then each vertex moves by
  // N(0, route_jitter_m) per axis [m]. Applied before the shift and rotation.
  double route_decimation_m = 0.0;
  double route_jitter_m = 0.0;
  // The initial field of the sample is built as the observation builds it at inference (the
  // training config's `observation:` curve and distance settings, not keys of `labels:`).
  CurveParams curve;
  InitialFieldParams initial;

  core::Status validate() const;
};

// Frontier clusters: id >= 1 per cell, 0 elsewhere; `blind` = cells never observed. When
// `free_distance` is given it receives maskDistance(free), computed on the way.
ORFIELD_API core::Grid<std::int32_t> frontierClusters(const core::Grid<std::uint8_t>& free,
                                                      const core::Grid<std::uint8_t>& blind,
                                                      const TrainingLabelParams& params, int* count,
                                                      core::Grid<float>* free_distance = nullptr);

struct TrainingSample {
  BevGrid bev;                     // 3 channels, augmented
  core::OrField initial_field;     // from the noisy, augmented route (params.curve)
  core::Grid<float> distance;      // distance map, clipped to [0, 1]
  core::Grid<float> target_angle;  // atan2(v_y, v_x) of the label field, body frame [rad]
  core::Grid<std::uint8_t> mask;   // 1 = supervised
  core::Path route;                // noisy, augmented route, ego frame [m]
  bool has_route = false;          // false: no route found, the mask is empty
};

// One sample from a BEV, the full free space and its blind cells. Deterministic for a given
// rng state. Fails only on inconsistent input (geometries differ).
ORFIELD_API core::Expected<TrainingSample> makeTrainingSample(const BevGrid& bev,
                                                              const core::Grid<std::uint8_t>& free,
                                                              const core::Grid<std::uint8_t>& blind,
                                                              const TrainingLabelParams& params,
                                                              std::mt19937_64* rng);

}  // namespace orfield::observe
