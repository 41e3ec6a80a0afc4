// libFuzzer target: geo::readOsmRoads on an OSM OPL file (libosmium's OPL parser, our check of
// its x/y fields and of the locations inline in a way's node list). Any input must give a value
// or a Status error: never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/geo/road_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)geo::readOsmRoads(fuzz::writeInput("map.opl", fuzz::asBytes(data, size)));
  return 0;
}
