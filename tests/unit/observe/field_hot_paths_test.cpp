// The streamed / fused hot paths against plain references: the initial field against a brute-force
// nearest curve sample, the gradient field against its definition composed of the public EDT,
// Sobel and Dijkstra-field steps (to the bit), the Dijkstra against a textbook priority queue.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "orfield/observe/curve.hpp"
#include "orfield/observe/distance_transform.hpp"
#include "orfield/observe/field_builders.hpp"
#include "orfield/observe/grid_dijkstra.hpp"
#include "orfield/observe/initial_field.hpp"

namespace {

using namespace orfield::observe;
using orfield::core::CellIndex;
using orfield::core::Grid;
using orfield::core::GridGeometry;
using orfield::core::OrField;

// Random blobs of free space (discs), a few hundred cells each.
Grid<std::uint8_t> blobs(const GridGeometry& g, unsigned seed) {
  Grid<std::uint8_t> free(g, 0);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> r(0, g.rows - 1), c(0, g.cols - 1), rad(2, 9);
  for (int i = 0; i < 25; ++i) {
    const int cr = r(rng), cc = c(rng), rr = rad(rng);
    for (int y = std::max(0, cr - rr); y <= std::min(g.rows - 1, cr + rr); ++y) {
      for (int x = std::max(0, cc - rr); x <= std::min(g.cols - 1, cc + rr); ++x) {
        if ((y - cr) * (y - cr) + (x - cc) * (x - cc) <= rr * rr) free.at(y, x) = 1;
      }
    }
  }
  return free;
}

TEST(FieldHotPaths, InitialFieldIsTheNearestCurveSample) {
  const GridGeometry g = GridGeometry::centred(0.5, 61, 47);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  for (int trial = 0; trial < 6; ++trial) {
    orfield::core::Path route;
    for (int i = 0; i < 5; ++i) route.points.push_back({u(rng) * 1.5, u(rng) * 1.5});
    CurveParams cp;
    cp.kind = trial % 2 ? CurveKind::kPiecewiseCubic : CurveKind::kPaperQuadratic;
    auto curve = fitCurve(route, cp);
    ASSERT_TRUE(curve.hasValue());
    InitialFieldParams ip;
    ip.clip_distance = trial % 3 == 0;
    OrField f;
    Grid<float> d;
    initialFieldFromCurve(*curve, g, ip, &f, &d);
    const float inv_half = 2.f / static_cast<float>(std::min(g.rows, g.cols));
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.cols; ++c) {
        // The paper: samples cast to cells, the nearest one (Euclidean, in cells) gives the cell
        // its tangent. Samples farther than one grid size out are clamped to that margin.
        double best = 1e18;
        for (const auto& p : curve->points) {
          const CellIndex s = g.cellOf(p);
          const int sr = std::clamp(s.row, -g.rows, 2 * g.rows - 1);
          const int sc = std::clamp(s.col, -g.cols, 2 * g.cols - 1);
          best = std::min(best, std::hypot(sr - r, sc - c));
        }
        float want = 1.f - static_cast<float>(best) * inv_half;
        if (ip.clip_distance) want = std::clamp(want, 0.f, 1.f);
        ASSERT_NEAR(d.at(r, c), want, 1e-5) << trial << " " << r << " " << c;
        bool tangent_of_a_nearest = false;
        for (std::size_t i = 0; i < curve->points.size(); ++i) {
          const CellIndex s = g.cellOf(curve->points[i]);
          const int sr = std::clamp(s.row, -g.rows, 2 * g.rows - 1);
          const int sc = std::clamp(s.col, -g.cols, 2 * g.cols - 1);
          if (std::abs(std::hypot(sr - r, sc - c) - best) < 1e-6 &&
              f.vectors().at(r, c) == curve->tangents[i].cast<float>()) {
            tangent_of_a_nearest = true;
          }
        }
        ASSERT_TRUE(tangent_of_a_nearest) << trial << " " << r << " " << c;
      }
    }
  }
}

TEST(FieldHotPaths, InitialFieldMatchesTheNearestSeedTransform) {
  const GridGeometry g = GridGeometry::centred(0.16, 80, 90);
  orfield::core::Path route;
  for (double s = -20; s <= 20; s += 0.5) route.points.push_back({s, 6.0 * std::sin(s / 5.0)});
  auto curve = fitCurve(route, {});
  ASSERT_TRUE(curve.hasValue());
  std::vector<CellIndex> seeds;
  for (const auto& p : curve->points) seeds.push_back(g.cellOf(p));
  const NearestSeed ns = nearestSeedTransform(g, seeds);
  OrField f;
  Grid<float> d;
  InitialFieldParams ip;
  ip.clip_distance = false;
  initialFieldFromCurve(*curve, g, ip, &f, &d);
  const float inv_half = 2.f / static_cast<float>(std::min(g.rows, g.cols));
  for (std::size_t k = 0; k < g.cellCount(); ++k) {
    ASSERT_EQ(f.vectors().data()[k], curve->tangents[ns.nearest.data()[k]].cast<float>()) << k;
    ASSERT_EQ(d.data()[k], 1.f - ns.distance.data()[k] * inv_half) << k;
  }
}

// gradientField as defined step by step (the label field of the method reference, section 3.2).
GradientField referenceGradient(const Grid<std::uint8_t>& free,
                                const std::vector<CellIndex>& targets, bool fill_ridges) {
  const GridGeometry& g = free.geometry();
  GradientField out{OrField(g), Grid<std::uint8_t>(g, 0), {}};
  const OrField toward = dijkstraField(free, targets, false, &out.dijkstra);
  Grid<float> s_in = maskDistance(free);
  Grid<std::uint8_t> outside(g, 0);
  for (std::size_t k = 0; k < free.size(); ++k) outside.data()[k] = free.data()[k] ? 0 : 1;
  Grid<std::int32_t> nearest_free;
  Grid<float> s_out = maskDistance(outside, &nearest_free);
  for (std::size_t k = 0; k < free.size(); ++k) {
    if (!free.data()[k] || !std::isfinite(s_in.data()[k]))
      s_in.data()[k] = free.data()[k] ? 1e4f : 0.f;
    if (free.data()[k] || !std::isfinite(s_out.data()[k])) s_out.data()[k] = 0.f;
  }
  const auto g_in = sobel5(s_in), g_out = sobel5(s_out);
  const float eps = 1e-3f * 128.f;
  auto body = [](float dr, float dc) {
    const float n = std::hypot(dr, dc);
    return n > 0.f ? Eigen::Vector2f(-dr / n, -dc / n) : Eigen::Vector2f(Eigen::Vector2f::Zero());
  };
  for (std::size_t k = 0; k < free.size(); ++k) {
    const int r = static_cast<int>(k) / g.cols, c = static_cast<int>(k) % g.cols;
    if (free.data()[k]) {
      const Eigen::Vector2f gr = g_in.data()[k];
      const bool reached = out.dijkstra.cost.data()[k] < 1e30f;
      const bool source = reached && out.dijkstra.parent.data()[k] < 0;
      const Eigen::Vector2f dij = toward.vectors().data()[k];
      if (gr.norm() <= eps) {
        if (fill_ridges) out.field.vectors().data()[k] = dij;
        continue;
      }
      Eigen::Vector2f t = body(-gr.y(), gr.x());
      if (reached && t.dot(dij) < 0.f) t = -t;
      out.field.vectors().data()[k] = t;
      out.supervised.data()[k] = (reached && !source) ? 1 : 0;
    } else {
      const Eigen::Vector2f go = g_out.data()[k];
      if (go.norm() > eps) {
        out.field.vectors().data()[k] = body(-go.x(), -go.y());
        out.supervised.data()[k] = 1;
      } else if (nearest_free.data()[k] >= 0) {
        const std::int32_t n = nearest_free.data()[k];
        out.field.vectors().data()[k] =
            body(static_cast<float>(n / g.cols - r), static_cast<float>(n % g.cols - c));
      }
    }
  }
  return out;
}

TEST(FieldHotPaths, GradientFieldEqualsItsStepByStepDefinition) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const GridGeometry g = GridGeometry::centred(0.16, 70 + 7 * seed, 64);
    const Grid<std::uint8_t> free = blobs(g, seed);
    std::vector<CellIndex> targets;
    for (std::size_t k = 0; k < free.size() && targets.size() < 6; k += 97) {
      if (free.data()[k])
        targets.push_back({static_cast<int>(k) / g.cols, static_cast<int>(k) % g.cols});
    }
    ASSERT_FALSE(targets.empty());
    for (bool fill : {true, false}) {
      GradientFieldOptions o;
      o.fill_ridges = fill;
      const GradientField a = gradientField(free, targets, o);
      const GradientField b = referenceGradient(free, targets, fill);
      EXPECT_EQ(a.field.vectors().values(), b.field.vectors().values()) << seed;
      EXPECT_EQ(a.supervised.values(), b.supervised.values()) << seed;
      EXPECT_EQ(a.dijkstra.cost.values(), b.dijkstra.cost.values()) << seed;
      EXPECT_EQ(a.dijkstra.parent.values(), b.dijkstra.parent.values()) << seed;
    }
  }
}

TEST(FieldHotPaths, BackInsideGradientIsTheOutsideHalfOfTheGradientField) {
  for (unsigned seed : {4u, 5u}) {
    const GridGeometry g = GridGeometry::centred(0.16, 66, 58 + 5 * seed);
    const Grid<std::uint8_t> free = blobs(g, seed);
    std::vector<CellIndex> targets;
    for (std::size_t k = 0; k < free.size() && targets.empty(); ++k) {
      if (free.data()[k])
        targets.push_back({static_cast<int>(k) / g.cols, static_cast<int>(k) % g.cols});
    }
    const GradientField full = gradientField(free, targets);
    const GradientField out = backInsideGradient(free);
    std::size_t outside = 0, supervised = 0;
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (free.data()[k]) {
        EXPECT_EQ(out.field.vectors().data()[k], Eigen::Vector2f::Zero()) << k;
        EXPECT_EQ(out.supervised.data()[k], 0) << k;
        continue;
      }
      ++outside;
      supervised += out.supervised.data()[k];
      EXPECT_EQ(out.field.vectors().data()[k], full.field.vectors().data()[k]) << seed << " " << k;
      EXPECT_EQ(out.supervised.data()[k], full.supervised.data()[k]) << seed << " " << k;
    }
    EXPECT_GT(outside, 0u);
    EXPECT_GT(supervised, outside / 4) << "most outside cells have a gradient";
    EXPECT_TRUE(out.dijkstra.cost.empty());
  }
}

TEST(FieldHotPaths, Sobel5IsTheSeparable5x5Kernel) {
  const GridGeometry g = GridGeometry::centred(1.0, 9, 13);
  Grid<float> v(g, 0.f);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.f, 10.f);
  for (auto& x : v.values()) x = u(rng);
  const auto s = sobel5(v);
  const double smooth[5] = {1, 4, 6, 4, 1}, deriv[5] = {-1, -2, 0, 2, 1};
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      double gr = 0, gc = 0;
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 5; ++j) {
          const double x =
              v.at(std::clamp(r + i - 2, 0, g.rows - 1), std::clamp(c + j - 2, 0, g.cols - 1));
          gr += deriv[i] * smooth[j] * x;
          gc += smooth[i] * deriv[j] * x;
        }
      }
      EXPECT_NEAR(s.at(r, c).x(), gr, 1e-3) << r << " " << c;
      EXPECT_NEAR(s.at(r, c).y(), gc, 1e-3) << r << " " << c;
    }
  }
}

// Reference: std::priority_queue of (cost, cell), ties popped by cell index; each step into a
// cell costs its length times w (1 without w).
DijkstraResult textbookDijkstra(const Grid<std::uint8_t>& free,
                                const std::vector<CellIndex>& sources, const Grid<float>* w) {
  const GridGeometry& g = free.geometry();
  DijkstraResult out{Grid<float>(g, std::numeric_limits<float>::infinity()),
                     Grid<std::int8_t>(g, -1)};
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (const auto& s : sources) {
    const auto k = static_cast<std::int32_t>(g.linearIndex(s));
    if (out.cost.data()[k] == 0.f) continue;
    out.cost.data()[k] = 0.f;
    open.push({0.f, k});
  }
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > out.cost.data()[k]) continue;
    for (int n = 0; n < 8; ++n) {
      const int nr = k / g.cols + DijkstraResult::kNeighbours[n][0];
      const int nc = k % g.cols + DijkstraResult::kNeighbours[n][1];
      if (nr < 0 || nr >= g.rows || nc < 0 || nc >= g.cols || !free.at(nr, nc)) continue;
      const std::int32_t nk = nr * g.cols + nc;
      const float step = (n & 1) ? 1.41421356f : 1.f;
      const float nd = d + (w != nullptr ? step * w->data()[nk] : step);
      if (nd < out.cost.data()[nk]) {
        out.cost.data()[nk] = nd;
        out.parent.data()[nk] = static_cast<std::int8_t>((n + 4) & 7);
        open.push({nd, nk});
      }
    }
  }
  return out;
}

TEST(FieldHotPaths, DijkstraMatchesATextbookPriorityQueue) {
  const GridGeometry g = GridGeometry::centred(0.16, 57, 66);
  const Grid<std::uint8_t> free = blobs(g, 9);
  std::vector<CellIndex> sources;
  for (std::size_t k = 0; k < free.size() && sources.size() < 4; k += 331) {
    if (free.data()[k])
      sources.push_back({static_cast<int>(k) / g.cols, static_cast<int>(k) % g.cols});
  }
  const DijkstraResult got = gridDijkstra(free, sources);
  const DijkstraResult want = textbookDijkstra(free, sources, nullptr);
  EXPECT_EQ(got.cost.values(), want.cost.values());
  EXPECT_EQ(got.parent.values(), want.parent.values());
}

TEST(FieldHotPaths, WeightedDijkstraMatchesATextbookPriorityQueue) {
  const GridGeometry g = GridGeometry::centred(0.16, 61, 52);
  const Grid<std::uint8_t> free = blobs(g, 12);
  Grid<float> w(g, 1.f);
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(1.f, 9.f);
  for (auto& x : w.values()) x = u(rng);
  std::vector<CellIndex> sources;
  for (std::size_t k = 0; k < free.size() && sources.size() < 2; k += 417) {
    if (free.data()[k])
      sources.push_back({static_cast<int>(k) / g.cols, static_cast<int>(k) % g.cols});
  }
  const DijkstraResult got = gridDijkstra(free, sources, &w);
  const DijkstraResult want = textbookDijkstra(free, sources, &w);
  EXPECT_EQ(got.cost.values(), want.cost.values());
  EXPECT_EQ(got.parent.values(), want.parent.values());
  std::size_t reached = 0;
  for (float c : got.cost.values()) reached += c < 1e30f;
  EXPECT_GT(reached, 100u);
}

TEST(FieldHotPaths, MaskDistanceReusesTheNearestGridAndGivesTheSameResult) {
  const GridGeometry g = GridGeometry::centred(0.16, 40, 50);
  Grid<std::int32_t> reused;
  for (unsigned seed : {5u, 6u}) {
    const Grid<std::uint8_t> m = blobs(g, seed);
    Grid<std::int32_t> fresh;
    const auto a = maskDistance(m, &reused);
    const auto b = maskDistance(m, &fresh);
    EXPECT_EQ(a.values(), b.values());
    EXPECT_EQ(reused.values(), fresh.values());
  }
}

}  // namespace
