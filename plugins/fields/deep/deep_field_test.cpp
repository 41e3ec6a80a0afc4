// Behaviour of the `deep` field source (DOr.), loaded through the plugin host: a model file from
// its parameters or the shipped one, the learned field on the observation's grid, clear errors.
#include "orfield/learn/field_model.hpp"
#include "test_support/scenes.hpp"

namespace {

class DeepField : public orfield_test::FieldSourceTest {
 protected:
  // An untrained model for the scenes' 100 x 100 grid (0.32 m).
  std::string tinyModel() {
    orfield::learn::NetworkSpec s;
    s.base_channels = 8;
    s.downsample = 2;
    s.depth = 1;
    s.context_blocks = 1;
    const auto dir = std::filesystem::temp_directory_path() / "orfield_deep_field_test";
    std::filesystem::create_directories(dir);
    const auto file = dir / "tiny.pt";
    EXPECT_TRUE(orfield::learn::writeUntrainedModel(s, orfield_test::smallGrid(), file, 1).isOk());
    return file.string();
  }
};

TEST_F(DeepField, GivesAValidFieldOnTheObservationGrid) {
  YAML::Node params;
  params["model"] = tinyModel();
  params["uniform_filter_size"] = 1;
  auto deep = load("DOr", "deep", params);
  ASSERT_TRUE(deep);
  const auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(deep.get(), obs, &f));
  EXPECT_EQ(f.geometry(), obs.geometry);
  EXPECT_TRUE(f.validate().isOk());
  for (const auto& v : f.vectors().values()) EXPECT_NEAR(v.norm(), 1.f, 1e-4);
}

TEST_F(DeepField, DistanceStrengthFadesAwayFromTheRoute) {
  YAML::Node params;
  params["model"] = tinyModel();
  params["uniform_filter_size"] = 1;
  params["strength"] = "distance";
  auto deep = load("DOr", "deep", params);
  ASSERT_TRUE(deep);
  const auto obs = orfield_test::corridorScene();
  orfield::core::OrField f;
  ASSERT_TRUE(compute(deep.get(), obs, &f));
  const auto near = obs.geometry.cellOf({5.0, 0.0});
  const auto far = obs.geometry.cellOf({5.0, 14.0});
  EXPECT_GT(f.strength(near), f.strength(far));
}

TEST_F(DeepField, AModelForAnotherGridIsAClearError) {
  YAML::Node params;
  params["model"] = tinyModel();
  auto deep = load("DOr", "deep", params);
  ASSERT_TRUE(deep);
  auto obs =
      orfield_test::makeScene([](double, double y) { return std::abs(y) < 3; }, {{-10, 0}, {10, 0}},
                              orfield::core::GridGeometry::centred(0.32, 80, 100));
  orfield::core::OrField f;
  const auto st = deep->compute(obs, &f);
  ASSERT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("100 x 100"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("80 x 100"), std::string::npos) << st.message();
}

TEST_F(DeepField, AMissingModelFileIsNamedAtConfigure) {
  orfield::plugin::PluginHost host(orfield::log::makeLogger("test", spdlog::level::off));
  host.setSearchPaths({FIELD_PLUGIN_DIR});
  ASSERT_TRUE(host.scan().isOk());
  auto info = host.find("deep");
  ASSERT_TRUE(info.hasValue());
  orfield::plugin::PluginContext ctx;
  ctx.id = "DOr";
  ctx.params = info.value()->schema->defaults();
  ctx.params["model"] = "/nonexistent/model.pt";
  auto created = host.createFieldSource("deep", ctx);
  ASSERT_FALSE(created.hasValue());
  EXPECT_NE(created.status().message().find("/nonexistent/model.pt"), std::string::npos)
      << created.status().message();
}

TEST_F(DeepField, NoParametersUseTheShippedModel) {
  auto deep = load("DOr", "deep");
  ASSERT_TRUE(deep) << "the shipped model must be in the build tree (models/ is copied there)";
}

}  // namespace
