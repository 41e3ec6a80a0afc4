// How a method looks in every report and picture of a run: its colour (the same for the method's
// index in the run's pairs in every panel, trajectory, coverage curve and map) and the file-name
// form of its name or of an id.
#pragma once

#include <cstddef>
#include <string>

#include "orfield/export.hpp"
#include "orfield/observe/picture.hpp"

namespace orfield::pipeline {

// The colour of the method with this index in every picture of a run (observe::paletteColour:
// pairwise different at any count).
ORFIELD_API observe::Rgb methodColour(std::size_t index);

// File-name form of a method or id ("Di.'/RRT" -> "Di._prime_RRT").
ORFIELD_API std::string fileSafe(const std::string& name);

}  // namespace orfield::pipeline
