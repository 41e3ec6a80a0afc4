// Behaviour of the `masked` field source (FS-), loaded through the plugin host.
#include "test_support/scenes.hpp"

namespace {

class MaskedField : public orfield_test::FieldSourceTest {};

TEST_F(MaskedField, KeepsTheWrappedFieldInsideAndZeroesItOutside) {
  auto inner = load("IOr", "initial");
  ASSERT_TRUE(inner);
  YAML::Node params;
  params["source"] = "IOr";
  auto masked = load("FS_IOr", "masked", params);
  ASSERT_TRUE(masked);
  auto obs = orfield_test::corridorScene();
  orfield::core::OrField fi, fm;
  ASSERT_TRUE(compute(inner.get(), obs, &fi));
  ASSERT_TRUE(compute(masked.get(), obs, &fm));
  int inside = 0;
  for (std::size_t k = 0; k < fm.vectors().size(); ++k) {
    if (obs.free_space->data()[k]) {
      EXPECT_EQ(fm.vectors().data()[k], fi.vectors().data()[k]);
      ++inside;
    } else {
      EXPECT_EQ(fm.vectors().data()[k].norm(), 0.f);
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST_F(MaskedField, RejectsAnUnknownSourceId) {
  orfield_test::LoadedSources loaded;
  loaded.host = std::make_unique<orfield::plugin::PluginHost>(
      orfield::log::makeLogger("test", spdlog::level::off));
  loaded.host->setSearchPaths({FIELD_PLUGIN_DIR});
  ASSERT_TRUE(loaded.host->scan().isOk());
  auto info = loaded.host->find("masked");
  ASSERT_TRUE(info.hasValue());
  orfield::plugin::PluginContext ctx;
  ctx.id = "FS";
  ctx.params = info.value()->schema->defaults();
  ctx.params["source"] = "nope";
  ctx.field_source = [](const std::string& id)
      -> orfield::core::Expected<std::shared_ptr<orfield::plugin::FieldSource>> {
    return orfield::core::notFound("no field source with id '" + id + "'");
  };
  auto created = loaded.host->createFieldSource("masked", ctx);
  ASSERT_FALSE(created.hasValue());
  EXPECT_NE(created.status().message().find("nope"), std::string::npos);
}

}  // namespace
