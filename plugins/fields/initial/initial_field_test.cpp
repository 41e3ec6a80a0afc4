// Behaviour of the `initial` field source (IOr.), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

using orfield_test::angleDeg;

TEST(InitialField, IsTheCurveTangentOnAStraightRoute) {
  orfield_test::LoadedSources loaded;
  auto src = orfield_test::loadField(&loaded, FIELD_PLUGIN_DIR, "IOr", "initial");
  ASSERT_TRUE(src);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(src->compute(obs, &f).isOk());
  ASSERT_TRUE(f.validate().isOk());
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 8), Eigen::Vector2d(-12, -10)}) {
    EXPECT_LT(angleDeg(f.at(obs.geometry.cellOf(p)), {1.0, 0.0}), 1.0) << p.transpose();
  }
}

TEST(InitialField, RotatingTheRouteRotatesTheField) {
  orfield_test::LoadedSources loaded;
  YAML::Node params;
  params["curve"] = "piecewise_cubic";
  auto src = orfield_test::loadField(&loaded, FIELD_PLUGIN_DIR, "IOr", "initial", params);
  ASSERT_TRUE(src);
  const std::vector<Eigen::Vector2d> route = {{-12, 0}, {0, 0}, {6, 2}, {8, 10}, {8, 14}};
  std::vector<Eigen::Vector2d> rotated;
  for (const auto& p : route) rotated.push_back({-p.y(), p.x()});  // +90 deg about the ego
  auto all = [](double, double) { return true; };
  auto a = orfield_test::makeScene(all, route), b = orfield_test::makeScene(all, rotated);
  orfield::core::OrField fa, fb;
  ASSERT_TRUE(src->compute(a, &fa).isOk());
  ASSERT_TRUE(src->compute(b, &fb).isOk());
  // Curve samples snap to cells, so cells equidistant from two parts of the bend may pick
  // either: nearly all cells, not every one, must agree.
  int checked = 0, agree = 0;
  for (double x = -14; x <= 14; x += 0.7) {
    for (double y = -14; y <= 14; y += 0.7) {
      const Eigen::Vector2f va = fa.at(a.geometry.cellOf({x, y}));
      const Eigen::Vector2f vb = fb.at(b.geometry.cellOf({-y, x}));
      agree += angleDeg(vb, Eigen::Vector2d(-va.y(), va.x())) < 5.0;
      ++checked;
    }
  }
  EXPECT_GT(agree, checked * 97 / 100) << agree << " / " << checked;
}

TEST(InitialField, RejectsAnUnknownCurve) {
  orfield_test::LoadedSources loaded;
  loaded.host = std::make_unique<orfield::plugin::PluginHost>(
      orfield::log::makeLogger("test", spdlog::level::off));
  loaded.host->setSearchPaths({FIELD_PLUGIN_DIR});
  ASSERT_TRUE(loaded.host->scan().isOk());
  auto info = loaded.host->find("initial");
  ASSERT_TRUE(info.hasValue());
  YAML::Node params = info.value()->schema->defaults();
  params["curve"] = "spline9";
  EXPECT_FALSE(info.value()->schema->validate(params, "test.yaml", "fields.IOr").empty());
}

}  // namespace
