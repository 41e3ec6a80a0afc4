// RoadGraph: the roads of an OSM extract (ways with a highway=* tag) with their nodes in a local
// ENU frame [m]: highway class, lane count and one-way flag per way. Read from OSM XML (.osm,
// .osm.gz, .osm.bz2) or PBF through libosmium; written back as OSM XML by the simulator.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orfield/core/expected.hpp"
#include "orfield/core/path.hpp"
#include "orfield/export.hpp"
#include "orfield/geo/enu.hpp"

namespace orfield::geo {

enum class HighwayClass {
  kMotorway,
  kTrunk,
  kPrimary,
  kSecondary,
  kTertiary,
  kUnclassified,
  kResidential,
  kLivingStreet,
  kService,
  kUnknown,  // a highway value this table does not know: kept, classed "unknown"
};

ORFIELD_API const char* highwayClassName(HighwayClass c);
// "primary_link" -> kPrimary, "residential" -> kResidential; non-road values (footway, path,
// cycleway, steps, ...) -> nullopt; anything else -> kUnknown.
ORFIELD_API std::optional<HighwayClass> classifyHighway(const std::string& value);

struct RoadNode {
  std::int64_t osm_id = 0;
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // ENU [m]
};

struct RoadWay {
  std::int64_t osm_id = 0;
  std::string highway;  // the tag value as written
  HighwayClass highway_class = HighwayClass::kUnknown;
  int lanes = 0;                   // 0 = not tagged
  bool oneway = false;             // oneway=yes/1/true (oneway=-1 is reversed on reading)
  std::vector<std::size_t> nodes;  // indices into RoadGraph::nodes
};

struct ORFIELD_API RoadGraph {
  std::vector<RoadNode> nodes;
  std::vector<RoadWay> ways;
  double anchor_lat_deg = 0.0;  // the ENU origin
  double anchor_lon_deg = 0.0;
  std::size_t unknown_highway_ways = 0;

  core::Path polyline(const RoadWay& way) const;
  double totalLengthM() const;
};

struct OsmReadOptions {
  // ENU anchor; unset = the centre of the nodes' bounding box.
  std::optional<double> anchor_lat_deg;
  std::optional<double> anchor_lon_deg;
};

// Reads the roads of an OSM file. Malformed, unreadable or road-less files are errors naming the
// file; a node outside the lat/lon ranges is an error naming its id and value.
ORFIELD_API core::Expected<RoadGraph> readOsmRoads(const std::filesystem::path& file,
                                                   const OsmReadOptions& options = {});

// OSM XML text of the graph (nodes by the graph's anchor; ids as stored, or 1.. when 0).
ORFIELD_API core::Expected<std::string> writeOsmXml(const RoadGraph& graph);

}  // namespace orfield::geo
