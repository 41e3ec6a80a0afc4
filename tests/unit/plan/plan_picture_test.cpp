// Pictures of planning results: a PNG is written (atomically) and bad options are named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "orfield/plan/field_bezier.hpp"
#include "orfield/plan/field_rrt_star.hpp"
#include "orfield/plan/plan_picture.hpp"
#include "orfield/plan/synthetic_fields.hpp"

namespace {

std::string readHead(const std::filesystem::path& p, std::size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  return s;
}

TEST(PlanPicture, WritesPngsOfTheTreeAndOfTheCandidates) {
  const auto g = orfield::core::GridGeometry::centred(0.16, 400, 400);
  const auto field = orfield::plan::leftTurnField(g);
  orfield::plugin::PlanRequest request;
  request.field = &field;
  orfield::plugin::PlanResult bez, rrt;
  ASSERT_TRUE(orfield::plan::planFieldBezier(request, {}, &bez).isOk());
  ASSERT_TRUE(orfield::plan::planFieldRrtStar(request, {}, &rrt).isOk());
  const auto dir = std::filesystem::temp_directory_path() / "orfield_plan_picture_test";
  std::filesystem::create_directories(dir);
  for (const auto& [name, result] : {std::pair{"bezier.png", &bez}, std::pair{"rrt.png", &rrt}}) {
    const auto file = dir / name;
    std::filesystem::remove(file);
    ASSERT_TRUE(orfield::plan::writePlanPicture(file, field, *result).isOk());
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(readHead(file, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_GT(std::filesystem::file_size(file), 10000u);
  }
}

TEST(PlanPicture, RejectsABadScaleAndAnEmptyField) {
  orfield::plugin::PlanResult result;
  orfield::plan::PlanPictureOptions options;
  options.scale = 0;
  const auto g = orfield::core::GridGeometry::centred(1.0, 10, 10);
  const auto st =
      orfield::plan::writePlanPicture("/tmp/x.png", orfield::core::OrField(g), result, {}, options);
  EXPECT_NE(st.message().find("scale = 0"), std::string::npos);
  EXPECT_FALSE(
      orfield::plan::writePlanPicture("/tmp/x.png", orfield::core::OrField(), result).isOk());
}

}  // namespace
