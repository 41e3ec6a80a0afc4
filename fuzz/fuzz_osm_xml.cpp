// libFuzzer target: geo::readOsmRoads (libosmium, the road-graph builder) on an OSM XML file. Any
// input must give a value or a Status error: never a crash, a sanitizer report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/geo/road_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)geo::readOsmRoads(fuzz::writeInput("map.osm", fuzz::asBytes(data, size)));
  return 0;
}
