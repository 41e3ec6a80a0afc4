// libFuzzer target: geo::readOsmRoads on a gzip-compressed OSM XML file (.osm.gz): our
// decompression through libosmium's gzip buffer decompressor, then the XML path. The input is
// the compressed file itself, so corrupt, truncated and concatenated gzip streams are what the
// mutations reach. Any input must give a value or a Status error: never a crash, a sanitizer
// report, a leak or a hang.
#include "fuzz_input.hpp"
#include "orfield/geo/road_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  (void)geo::readOsmRoads(fuzz::writeInput("map.osm.gz", fuzz::asBytes(data, size)));
  return 0;
}
