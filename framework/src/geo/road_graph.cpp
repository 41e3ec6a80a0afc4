#include "orfield/geo/road_graph.hpp"

#include <osmium/handler.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/visitor.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string_view>
#include <unordered_map>

#include "../io/markup_escape.hpp"
#include "osm_decompress.hpp"

namespace orfield::geo {
namespace {

struct Collector : public osmium::handler::Handler {
  std::unordered_map<std::int64_t, osmium::Location> nodes;
  struct RawWay {
    std::int64_t id;
    std::string highway;
    HighwayClass cls;
    int lanes;
    int oneway;  // 0 no, 1 yes, -1 reversed
    std::vector<std::int64_t> refs;
  };
  std::vector<RawWay> ways;
  std::size_t unknown = 0;

  void node(const osmium::Node& n) { nodes[n.id()] = n.location(); }

  void way(const osmium::Way& w) {
    const char* hw = w.tags()["highway"];
    if (hw == nullptr) return;
    const char* area = w.tags()["area"];
    if (area != nullptr && std::string(area) == "yes") return;
    auto cls = classifyHighway(hw);
    if (!cls) return;
    if (*cls == HighwayClass::kUnknown) ++unknown;
    RawWay r{w.id(), hw, *cls, 0, 0, {}};
    if (const char* lanes = w.tags()["lanes"]) {
      r.lanes = std::atoi(lanes);
      if (r.lanes < 0 || r.lanes > 16) r.lanes = 0;
    }
    if (const char* ow = w.tags()["oneway"]) {
      const std::string v = ow;
      if (v == "yes" || v == "1" || v == "true") r.oneway = 1;
      if (v == "-1" || v == "reverse") r.oneway = -1;
    } else if (*cls == HighwayClass::kMotorway) {
      r.oneway = 1;  // OSM's implied default
    }
    for (const auto& nr : w.nodes()) r.refs.push_back(nr.ref());
    if (r.refs.size() >= 2) ways.push_back(std::move(r));
  }
};

// libosmium 2.18's coordinate parser scales a lat/lon to an int64_t by multiplying by ten once per
// unit of its decimal exponent: `lat="48e9800"` overflows (undefined behaviour; in practice the
// value wraps to 0 and the node lands at 0 deg, silently). Found by fuzz_osm_xml. Below 1000 in
// magnitude nothing overflows, and no coordinate is larger, so the text formats (XML and OPL, after
// decompression) are checked before libosmium parses them: a coordinate that reads as a number of
// 1000 or more (or beyond double) is an error naming the line and the key. Text that is not a
// number is left to libosmium.
core::Status checkCoordinate(const std::string& text, std::size_t first, std::size_t end,
                             std::string_view key, const std::filesystem::path& file) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data() + first, text.data() + end, v);
  if (ec == std::errc::invalid_argument || (ec == std::errc() && std::abs(v) < 1000.0)) {
    return core::Status::ok();
  }
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(first), '\n');
  return core::parseError("OSM file " + file.string() + ":" + std::to_string(line) + ": " +
                          std::string(key) + "=\"" +
                          text.substr(first, std::min<std::size_t>(32, end - first)) +
                          "\" is not a latitude or longitude (1000 or more)");
}

// XML: the `lat` and `lon` attributes.
core::Status checkXmlCoordinates(const std::string& xml, const std::filesystem::path& file) {
  const auto space = [&](std::size_t i) {
    return i < xml.size() && std::isspace(static_cast<unsigned char>(xml[i]));
  };
  for (const char* key : {"lat", "lon"}) {
    for (std::size_t at = xml.find(key); at != std::string::npos; at = xml.find(key, at + 3)) {
      if (at == 0 || !space(at - 1)) continue;
      std::size_t i = at + 3;
      while (space(i)) ++i;
      if (i >= xml.size() || xml[i] != '=') continue;
      for (++i; space(i);) ++i;
      if (i >= xml.size() || (xml[i] != '"' && xml[i] != '\'')) continue;
      const std::size_t end = std::min(xml.find(xml[i], i + 1), xml.size());
      ORFIELD_RETURN_IF_ERROR(checkCoordinate(xml, i + 1, end, key, file));
    }
  }
  return core::Status::ok();
}

// OPL: a node's `x` (lon) and `y` (lat) fields, and the locations a way's node list may carry
// (`Nn1x8.39y48.98,n2...`). Fields are separated by spaces; tag text escapes its spaces and commas.
core::Status checkOplCoordinates(const std::string& opl, const std::filesystem::path& file) {
  std::size_t at = 0;
  while (at < opl.size()) {
    const std::size_t end = std::min(opl.find_first_of(" \n", at), opl.size());
    const char kind = opl[at];
    if (kind == 'x' || kind == 'y') {
      ORFIELD_RETURN_IF_ERROR(
          checkCoordinate(opl, at + 1, end, std::string_view(&opl[at], 1), file));
    } else if (kind == 'N') {
      for (std::size_t i = at + 1; i < end; ++i) {
        if (opl[i] != 'x' && opl[i] != 'y') continue;
        const std::size_t stop = std::min(opl.find_first_of(",xy", i + 1), end);
        ORFIELD_RETURN_IF_ERROR(
            checkCoordinate(opl, i + 1, stop, std::string_view(&opl[i], 1), file));
        i = stop - 1;
      }
    }
    at = end + 1;
  }
  return core::Status::ok();
}

core::Status checkCoordinateMagnitudes(const std::string& text, osmium::io::file_format format,
                                       const std::filesystem::path& file) {
  if (format == osmium::io::file_format::xml) return checkXmlCoordinates(text, file);
  if (format == osmium::io::file_format::opl) return checkOplCoordinates(text, file);
  return core::Status::ok();  // PBF and O5M store coordinates as integers
}

}  // namespace

const char* highwayClassName(HighwayClass c) {
  switch (c) {
    case HighwayClass::kMotorway:
      return "motorway";
    case HighwayClass::kTrunk:
      return "trunk";
    case HighwayClass::kPrimary:
      return "primary";
    case HighwayClass::kSecondary:
      return "secondary";
    case HighwayClass::kTertiary:
      return "tertiary";
    case HighwayClass::kUnclassified:
      return "unclassified";
    case HighwayClass::kResidential:
      return "residential";
    case HighwayClass::kLivingStreet:
      return "living_street";
    case HighwayClass::kService:
      return "service";
    case HighwayClass::kUnknown:
      return "unknown";
  }
  return "unknown";
}

std::optional<HighwayClass> classifyHighway(const std::string& value) {
  std::string v = value;
  const auto link = v.rfind("_link");
  if (link != std::string::npos && link + 5 == v.size()) v = v.substr(0, link);
  static const std::pair<const char*, HighwayClass> kTable[] = {
      {"motorway", HighwayClass::kMotorway},
      {"trunk", HighwayClass::kTrunk},
      {"primary", HighwayClass::kPrimary},
      {"secondary", HighwayClass::kSecondary},
      {"tertiary", HighwayClass::kTertiary},
      {"unclassified", HighwayClass::kUnclassified},
      {"road", HighwayClass::kUnclassified},
      {"residential", HighwayClass::kResidential},
      {"living_street", HighwayClass::kLivingStreet},
      {"service", HighwayClass::kService}};
  for (const auto& [name, cls] : kTable) {
    if (v == name) return cls;
  }
  static const char* kNotRoads[] = {
      "footway",  "path",     "cycleway", "steps",    "pedestrian",   "bridleway",  "corridor",
      "elevator", "platform", "bus_stop", "proposed", "construction", "abandoned",  "razed",
      "track",    "escape",   "raceway",  "busway",   "crossing",     "via_ferrata"};
  for (const char* name : kNotRoads) {
    if (v == name) return std::nullopt;
  }
  return HighwayClass::kUnknown;
}

core::Path RoadGraph::polyline(const RoadWay& way) const {
  core::Path p;
  for (std::size_t i : way.nodes) p.points.push_back(nodes[i].xy);
  return p;
}

double RoadGraph::totalLengthM() const {
  double sum = 0.0;
  for (const auto& w : ways) sum += polyline(w).lengthM();
  return sum;
}

core::Expected<RoadGraph> readOsmRoads(const std::filesystem::path& file,
                                       const OsmReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return core::notFound("OSM file " + file.string() + " does not exist");
  }
  if (std::filesystem::file_size(file, ec) == 0) {
    return core::parseError("OSM file " + file.string() + " is empty");
  }
  Collector c;
  try {
    // libosmium leaks the descriptor of a file it fails to parse (fuzz_osm_pbf: one per
    // malformed PBF, until open() fails): it gets the bytes instead, format and compression
    // still from the file name.
    std::ifstream in(file, std::ios::binary);
    if (!in) return core::ioError("cannot open OSM file " + file.string());
    const osmium::io::File named(file.string());
    auto text = detail::decompressedOsm(
        std::string{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()},
        named.compression(), file);
    if (!text) return text.status();
    ORFIELD_RETURN_IF_ERROR(checkCoordinateMagnitudes(*text, named.format(), file));
    osmium::io::File input(text->data(), text->size());
    input.set_format(named.format()).set_compression(osmium::io::file_compression::none);
    osmium::io::Reader reader{input, osmium::osm_entity_bits::node | osmium::osm_entity_bits::way};
    osmium::apply(reader, c);
    reader.close();
  } catch (const std::exception& e) {
    return core::parseError("OSM file " + file.string() + " is malformed: " + e.what());
  }
  if (c.ways.empty()) {
    return core::parseError("OSM file " + file.string() + " has no road ways (highway=*)");
  }
  // Only nodes used by road ways matter; check them and find the bounding box.
  double min_lat = 90, max_lat = -90, min_lon = 180, max_lon = -180;
  std::unordered_map<std::int64_t, std::size_t> index;
  RoadGraph g;
  std::vector<osmium::Location> locs;
  for (const auto& w : c.ways) {
    for (std::int64_t ref : w.refs) {
      if (index.count(ref)) continue;
      auto it = c.nodes.find(ref);
      if (it == c.nodes.end()) continue;  // extracts cut ways at the border
      const osmium::Location& l = it->second;
      if (!l.valid()) {
        return core::parseError("OSM file " + file.string() + ": node " + std::to_string(ref) +
                                " has lat/lon " + std::to_string(l.lat_without_check()) + ", " +
                                std::to_string(l.lon_without_check()) +
                                " outside [-90, 90] x [-180, 180]");
      }
      index[ref] = locs.size();
      locs.push_back(l);
      min_lat = std::min(min_lat, l.lat());
      max_lat = std::max(max_lat, l.lat());
      min_lon = std::min(min_lon, l.lon());
      max_lon = std::max(max_lon, l.lon());
    }
  }
  if (locs.empty()) {
    return core::parseError("OSM file " + file.string() +
                            ": road ways reference no node present in the file");
  }
  g.anchor_lat_deg = options.anchor_lat_deg.value_or(0.5 * (min_lat + max_lat));
  g.anchor_lon_deg = options.anchor_lon_deg.value_or(0.5 * (min_lon + max_lon));
  auto enu = LocalEnu::create(g.anchor_lat_deg, g.anchor_lon_deg);
  if (!enu) return enu.status();
  g.nodes.resize(locs.size());
  for (const auto& [id, i] : index) {
    g.nodes[i].osm_id = id;
    g.nodes[i].xy = enu->toXY(locs[i].lat(), locs[i].lon());
  }
  for (auto& w : c.ways) {
    RoadWay out;
    out.osm_id = w.id;
    out.highway = w.highway;
    out.highway_class = w.cls;
    out.lanes = w.lanes;
    out.oneway = w.oneway != 0;
    for (std::int64_t ref : w.refs) {
      auto it = index.find(ref);
      if (it != index.end()) out.nodes.push_back(it->second);
    }
    if (w.oneway < 0) std::reverse(out.nodes.begin(), out.nodes.end());
    if (out.nodes.size() >= 2) g.ways.push_back(std::move(out));
  }
  g.unknown_highway_ways = c.unknown;
  return g;
}

core::Expected<std::string> writeOsmXml(const RoadGraph& graph) {
  auto enu = LocalEnu::create(graph.anchor_lat_deg, graph.anchor_lon_deg);
  if (!enu) return enu.status();
  std::string out =
      "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\" generator=\"orfield\">\n";
  char buf[256];
  auto node_id = [&](std::size_t i) {
    return graph.nodes[i].osm_id != 0 ? graph.nodes[i].osm_id : static_cast<std::int64_t>(i + 1);
  };
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    const Eigen::Vector3d lla = enu->reverse(graph.nodes[i].xy.x(), graph.nodes[i].xy.y());
    std::snprintf(buf, sizeof(buf),
                  "  <node id=\"%lld\" version=\"1\" lat=\"%.9f\" lon=\"%.9f\"/>\n",
                  static_cast<long long>(node_id(i)), lla.x(), lla.y());
    out += buf;
  }
  std::int64_t next_way = 1;
  for (const auto& w : graph.ways) {
    const std::int64_t id = w.osm_id != 0 ? w.osm_id : next_way;
    ++next_way;
    std::snprintf(buf, sizeof(buf), "  <way id=\"%lld\" version=\"1\">\n",
                  static_cast<long long>(id));
    out += buf;
    for (std::size_t n : w.nodes) {
      std::snprintf(buf, sizeof(buf), "    <nd ref=\"%lld\"/>\n",
                    static_cast<long long>(node_id(n)));
      out += buf;
    }
    out += "    <tag k=\"highway\" v=\"" + io::escapeMarkup(w.highway) + "\"/>\n";
    if (w.lanes > 0) out += "    <tag k=\"lanes\" v=\"" + std::to_string(w.lanes) + "\"/>\n";
    if (w.oneway) out += "    <tag k=\"oneway\" v=\"yes\"/>\n";
    out += "  </way>\n";
  }
  out += "</osm>\n";
  return out;
}

}  // namespace orfield::geo
