// The method palette: distinct, well-separated colours at every count a run may have, a prefix
// of the same sequence at every count, away from the reserved neutral colours; and the one hue
// map of the field pictures (forward red, strength = brightness).
#include "orfield/observe/picture_palette.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace orfield::observe {
namespace {

double minPairDistance(const std::vector<Rgb>& colours) {
  double best = 1e9;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    for (std::size_t j = i + 1; j < colours.size(); ++j) {
      best = std::min(best, colourDistance(colours[i], colours[j]));
    }
  }
  return best;
}

TEST(PicturePalette, EveryCountFromOneToFortyIsWellSeparated) {
  for (std::size_t n = 1; n <= 40; ++n) {
    const std::vector<Rgb> p = methodPalette(n);
    ASSERT_EQ(p.size(), n);
    if (n >= 2) {
      EXPECT_GE(minPairDistance(p), kPaletteMinDistance) << "n = " << n;
    }
    for (const Rgb& c : p) {
      for (const Rgb& r : reservedColours()) {
        EXPECT_GE(colourDistance(c, r), kPaletteMinDistance) << "n = " << n;
      }
    }
  }
}

TEST(PicturePalette, TheTenthAndFirstMethodDifferUnlikeTheOldNineColourCycle) {
  // The demo drew Mo (index 0) and IOr/Smooth (index 9) in the same blue.
  EXPECT_GE(colourDistance(paletteColour(0), paletteColour(9)), kPaletteMinDistance);
  EXPECT_GE(colourDistance(paletteColour(0), paletteColour(12)), kPaletteMinDistance);
}

TEST(PicturePalette, AColourDoesNotDependOnTheCount) {
  const std::vector<Rgb> big = methodPalette(60);
  for (std::size_t n : {1u, 7u, 12u, 13u, 40u}) {
    const std::vector<Rgb> small = methodPalette(n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(small[i], big[i]) << "n = " << n << " i = " << i;
  }
  for (std::size_t i = 0; i < big.size(); ++i) EXPECT_EQ(paletteColour(i), big[i]) << i;
}

TEST(PicturePalette, ManyMethodsStillGetPairwiseDifferentColours) {
  const std::vector<Rgb> p = methodPalette(400);
  const std::set<Rgb> unique(p.begin(), p.end());
  EXPECT_EQ(unique.size(), p.size());
  EXPECT_GE(minPairDistance(methodPalette(kWellSeparatedCount)), kPaletteMinDistance);
}

TEST(PicturePalette, ColourDistanceIsZeroForEqualAndLargeForBlackAndWhite) {
  EXPECT_EQ(colourDistance({10, 20, 30}, {10, 20, 30}), 0.0);
  EXPECT_GT(colourDistance({0, 0, 0}, {255, 255, 255}), 700.0);
}

TEST(FieldHueMap, ForwardIsRedLeftIsGreenishAndStrengthIsBrightness) {
  EXPECT_EQ(directionColour({1.f, 0.f}), (Rgb{255, 0, 0}));
  const Rgb left = directionColour({0.f, 1.f});  // 90 deg: chartreuse
  EXPECT_GT(left[1], 200);
  EXPECT_LT(left[2], 10);
  const Rgb back = directionColour({-1.f, 0.f});  // 180 deg: cyan
  EXPECT_LT(back[0], 10);
  EXPECT_GT(back[1], 200);
  EXPECT_GT(back[2], 200);
  EXPECT_EQ(directionColour({0.f, 0.f}), (Rgb{0, 0, 0}));
  EXPECT_EQ(directionColour({0.5f, 0.f}), (Rgb{128, 0, 0}));
  EXPECT_EQ(directionColour({NAN, 0.f}), (Rgb{0, 0, 0}));
}

}  // namespace
}  // namespace orfield::observe
