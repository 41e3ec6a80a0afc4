// Free space from labels (padding, cleaning, drivable classes) and geometric (PCL ground plane),
// compared on an in-memory labelled street scene.
#include <gtest/gtest.h>

#include <random>

#include "orfield/observe/free_space.hpp"

namespace {

using namespace orfield::observe;

// A street: road |y| <= 4 m (label 40), sidewalks 4..7 m raised 0.15 m (48), building walls at
// |y| = 7.5 m (50), parked car box at x = 10, y = 2..4 (10). Points on LiDAR-like rings.
orfield::core::PointCloud streetScene() {
  orfield::core::PointCloud cloud;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.f, 0.01f);
  const float ground = -1.73f;
  auto add = [&](float x, float y, float z, std::uint32_t label) {
    cloud.points.push_back({x, y, z + noise(rng), 0.3f});
    cloud.labels.push_back(label);
  };
  for (float x = -31.9f; x < 32.f; x += 0.1f) {
    for (float y = -7.4f; y <= 7.4f; y += 0.1f) {
      const bool car = x > 9.f && x < 13.f && y > 2.f && y < 4.f;
      if (car) {
        add(x, y, ground + 1.4f, 10);
        continue;
      }
      if (std::abs(y) <= 4.f)
        add(x, y, ground, 40);
      else
        add(x, y, ground + 0.15f, 48);
    }
    for (float z = 0.f; z < 3.f; z += 0.2f) {
      add(x, 7.5f, ground + z, 50);
      add(x, -7.5f, ground + z, 50);
    }
  }
  return cloud;
}

TEST(FreeSpace, LabelsGiveTheDrivableRegionHoldingTheEgo) {
  BevParams bev;
  const auto cloud = streetScene();
  const auto labels = rasterizeLabels(cloud, bev);
  const Mask free = freeSpaceFromLabels(labels, {});
  const auto& g = bev.geometry;
  EXPECT_EQ(free.at(g.cellOf({0.0, 0.0})), 1);
  EXPECT_EQ(free.at(g.cellOf({20.0, -3.5})), 1);
  EXPECT_EQ(free.at(g.cellOf({0.0, 5.5})), 0);   // sidewalk
  EXPECT_EQ(free.at(g.cellOf({11.0, 3.0})), 0);  // parked car
  EXPECT_EQ(free.at(g.cellOf({0.0, 15.0})), 0);  // unobserved beyond the wall
}

TEST(FreeSpace, LabelPaddingFillsSmallGapsAndErasesSpecks) {
  BevParams bev;
  bev.geometry = orfield::core::GridGeometry::centred(0.16, 100, 100);
  orfield::core::Grid<std::uint16_t> labels(bev.geometry, 40);
  for (int r = 0; r < 100; r += 5) labels.at(r, 70) = 0;  // scan-line holes
  labels.at(10, 10) = 48;                                 // a one-cell speck
  const auto padded = padLabels(labels, {});
  EXPECT_EQ(padded.at(10, 10), 40);
  EXPECT_EQ(padded.at(5, 70), 40);
}

TEST(FreeSpace, GeometricMatchesTheLabelFreeSpaceOnAStreet) {
  BevParams bev;
  const auto cloud = streetScene();
  auto geo = geometricFreeSpace(cloud, bev, {});
  ASSERT_TRUE(geo.hasValue()) << geo.status().message();
  const Mask truth = freeSpaceFromLabels(rasterizeLabels(cloud, bev), {});
  const double iou = maskIoU(*geo, truth);
  EXPECT_GE(iou, 0.85) << "IoU " << iou;
}

TEST(FreeSpace, GeometricRejectsBadParameters) {
  GeometricFreeSpaceParams p;
  p.max_slope_deg = 95;
  const auto r = geometricFreeSpace({}, BevParams{}, p);
  ASSERT_FALSE(r.hasValue());
  EXPECT_NE(r.status().message().find("max_slope_deg"), std::string::npos);
}

}  // namespace
