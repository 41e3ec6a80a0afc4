// Colours of a run's pictures: one colour per method, by the method's index in the run's method
// order, the same in every picture of the run (per-frame panels, the paths panel, the fused
// trajectories, the drive report). The first twelve are a fixed list of well-separated colours;
// after them come golden-ratio hues at three saturations and three brightnesses, each accepted
// only if it is far enough from every earlier colour and from the reserved neutral colours
// (black, white and the greys used for the ground truth and the OSM route). The required distance
// shrinks only when no candidate is left, so any count of methods gets pairwise different
// colours. Colours are RGB; the distance is the "redmean" weighted RGB distance (0..~765).
#pragma once

#include <cstddef>
#include <vector>

#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::observe {

// The weighted RGB ("redmean") distance between two colours: 0 for equal colours, about 765
// between black and white.
ORFIELD_API double colourDistance(Rgb a, Rgb b);

// The distance that the first kWellSeparatedCount palette colours keep from each other and from
// the reserved neutral colours.
inline constexpr double kPaletteMinDistance = 90.0;
inline constexpr std::size_t kWellSeparatedCount = 48;

// The first `count` palette colours (a prefix of the same sequence for every count; pairwise
// different at any count).
ORFIELD_API std::vector<Rgb> methodPalette(std::size_t count);

// Palette colour `index` (= methodPalette(index + 1).back()).
ORFIELD_API Rgb paletteColour(std::size_t index);

// The neutral colours the palette keeps away from (black, white, greys 128 and 150).
ORFIELD_API const std::vector<Rgb>& reservedColours();

}  // namespace orfield::observe
