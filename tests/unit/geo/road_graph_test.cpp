// OSM road graph: classes, lanes, oneway, unknown tags kept, bad files, XML round trip and the
// real berlin (.osm.gz) and monaco (.osm.pbf) extracts.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <osmium/io/bzip2_compression.hpp>
#include <osmium/io/gzip_compression.hpp>

#include <fstream>
#include <random>
#include <string>
#include <utility>

#include "orfield/geo/road_graph.hpp"

namespace {

using orfield::geo::HighwayClass;

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  std::random_device rd;
  auto dir = std::filesystem::temp_directory_path() / ("orfield_geo_" + std::to_string(rd()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kSmallOsm = R"(<?xml version="1.0"?>
<osm version="0.6">
  <node id="1" lat="48.9800" lon="8.3900"/>
  <node id="2" lat="48.9810" lon="8.3900"/>
  <node id="3" lat="48.9810" lon="8.3910"/>
  <node id="4" lat="48.9800" lon="8.3910"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/><tag k="lanes" v="2"/></way>
  <way id="11"><nd ref="2"/><nd ref="3"/><tag k="highway" v="primary_link"/><tag k="oneway" v="-1"/></way>
  <way id="12"><nd ref="3"/><nd ref="4"/><tag k="highway" v="hovercraft_lane"/></way>
  <way id="13"><nd ref="4"/><nd ref="1"/><tag k="highway" v="footway"/></way>
  <way id="14"><nd ref="1"/><nd ref="3"/><tag k="building" v="yes"/></way>
</osm>
)";

TEST(RoadGraph, ReadsClassesLanesOnewayAndKeepsUnknownHighways) {
  const auto file = writeTemp("small.osm", kSmallOsm);
  orfield::geo::OsmReadOptions opt;
  opt.anchor_lat_deg = 48.98;
  opt.anchor_lon_deg = 8.39;
  auto g = orfield::geo::readOsmRoads(file, opt);
  ASSERT_TRUE(g) << g.status().message();
  ASSERT_EQ(g->ways.size(), 3u);  // footway and building skipped
  EXPECT_EQ(g->ways[0].highway_class, HighwayClass::kResidential);
  EXPECT_EQ(g->ways[0].lanes, 2);
  EXPECT_FALSE(g->ways[0].oneway);
  EXPECT_EQ(g->ways[1].highway_class, HighwayClass::kPrimary);
  EXPECT_TRUE(g->ways[1].oneway);
  // oneway=-1: stored in driving direction, node 3 first.
  EXPECT_EQ(g->nodes[g->ways[1].nodes.front()].osm_id, 3);
  EXPECT_EQ(g->ways[2].highway_class, HighwayClass::kUnknown);
  EXPECT_EQ(g->ways[2].highway, "hovercraft_lane");
  EXPECT_EQ(g->unknown_highway_ways, 1u);
  EXPECT_NEAR(g->polyline(g->ways[0]).lengthM(), 111.2, 0.3);
}

TEST(RoadGraph, XmlWrittenByTheGraphReadsBackTheSame) {
  const auto file = writeTemp("small.osm", kSmallOsm);
  auto g = orfield::geo::readOsmRoads(file);
  ASSERT_TRUE(g);
  auto xml = orfield::geo::writeOsmXml(*g);
  ASSERT_TRUE(xml);
  const auto again_file = writeTemp("again.osm", *xml);
  orfield::geo::OsmReadOptions opt;
  opt.anchor_lat_deg = g->anchor_lat_deg;
  opt.anchor_lon_deg = g->anchor_lon_deg;
  auto again = orfield::geo::readOsmRoads(again_file, opt);
  ASSERT_TRUE(again) << again.status().message();
  ASSERT_EQ(again->ways.size(), g->ways.size());
  EXPECT_NEAR(again->totalLengthM(), g->totalLengthM(), 1e-3);
  EXPECT_EQ(again->ways[0].lanes, 2);
}

TEST(RoadGraph, RejectsMalformedEmptyAndRoadlessFiles) {
  const auto bad = writeTemp("bad.osm", "<osm version=\"0.6\"><node id=\"1\" lat=\"4");
  auto g1 = orfield::geo::readOsmRoads(bad);
  ASSERT_FALSE(g1);
  EXPECT_EQ(g1.status().code(), orfield::core::StatusCode::kParseError);
  EXPECT_NE(g1.status().message().find("bad.osm"), std::string::npos);

  const auto empty = writeTemp("empty.osm", "");
  auto g2 = orfield::geo::readOsmRoads(empty);
  ASSERT_FALSE(g2);
  EXPECT_NE(g2.status().message().find("empty"), std::string::npos);

  const auto roadless =
      writeTemp("roadless.osm", "<osm version=\"0.6\"><node id=\"1\" lat=\"48\" lon=\"8\"/></osm>");
  auto g3 = orfield::geo::readOsmRoads(roadless);
  ASSERT_FALSE(g3);
  EXPECT_NE(g3.status().message().find("no road ways"), std::string::npos);

  EXPECT_EQ(orfield::geo::readOsmRoads("/nonexistent.osm").status().code(),
            orfield::core::StatusCode::kNotFound);
}

TEST(RoadGraph, RejectsANodeOutsideTheLatLonRange) {
  const auto file = writeTemp("range.osm", R"(<osm version="0.6">
  <node id="1" lat="48.98" lon="8.39"/><node id="2" lat="95.0" lon="8.39"/>
  <way id="5"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way></osm>)");
  auto g = orfield::geo::readOsmRoads(file);
  ASSERT_FALSE(g);
  EXPECT_NE(g.status().message().find("node 2"), std::string::npos) << g.status().message();
}

// Found by fuzz/fuzz_osm_xml: libosmium's coordinate parser overflows int64_t on a huge decimal
// exponent (undefined behaviour; the node would land at 0 deg). A coordinate of 1000 or more is
// refused before libosmium, naming the line; ordinary exponents still read.
TEST(RoadGraph, ACoordinateOfAThousandOrMoreIsAnErrorNamingItsLine) {
  const auto file = writeTemp("exponent.osm", R"(<osm version="0.6">
  <node id="1" lat="48.98" lon="8.39"/>
  <node id="2" lat = '48e9800' lon="8.39"/>
  <way id="5"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way></osm>)");
  auto g = orfield::geo::readOsmRoads(file);
  ASSERT_FALSE(g);
  EXPECT_NE(g.status().message().find(
                "exponent.osm:3: lat=\"48e9800\" is not a latitude or longitude (1000 or more)"),
            std::string::npos)
      << g.status().message();
  const auto fine = writeTemp("fine.osm", R"(<osm version="0.6">
  <node id="1" lat="4898e-2" lon="8.39"/><node id="2" lat="0.4899E2" lon="8.39"/>
  <way id="5"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way></osm>)");
  auto ok = orfield::geo::readOsmRoads(fine);
  ASSERT_TRUE(ok) << ok.status().message();
  EXPECT_EQ(ok->nodes.size(), 2u);
}

// The same parser reads compressed XML and OPL: readOsmRoads decompresses .gz and .bz2 itself
// (zlib and libbz2) and checks the text, so the huge exponent is refused there too,
// naming the line, and an ordinary compressed file reads as its uncompressed form.
template <class Compressor>
std::filesystem::path writeCompressed(const std::string& name, const std::string& text) {
  const auto file = writeTemp(name, "");
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC);
  Compressor c{fd, osmium::io::fsync::no};
  c.write(text);
  c.close();
  return file;
}

TEST(RoadGraph, AHugeCoordinateInGzipBzip2OrOplIsAnErrorNamingItsLine) {
  const std::string bad = R"(<osm version="0.6">
  <node id="1" lat="48.98" lon="8.39"/>
  <node id="2" lat="48.98" lon="-8e9800"/>
  <way id="5"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/></way></osm>)";
  const std::string want = ":3: lon=\"-8e9800\" is not a latitude or longitude (1000 or more)";
  for (const auto& file :
       {writeCompressed<osmium::io::GzipCompressor>("exponent.osm.gz", bad),
        writeCompressed<osmium::io::Bzip2Compressor>("exponent.osm.bz2", bad),
        writeTemp("exponent.opl",
                  "n1 v1 x8.39 y48.98\nn2 v1 x8.39 y48e9800\n"
                  "w5 v1 Thighway=residential Nn1,n2\n"),
        writeTemp("inline.opl", "n1 v1 x8.39 y48.98\nw5 v1 Thighway=2x9999 Nn1x8.39y1e999,n2\n")}) {
    auto g = orfield::geo::readOsmRoads(file);
    ASSERT_FALSE(g) << file;
    const std::string expected = file.extension() != ".opl"  ? want
                                 : file.stem() == "exponent" ? ":2: y=\"48e9800\""
                                                             : ":2: y=\"1e999\"";
    EXPECT_NE(g.status().message().find(file.filename().string() + expected), std::string::npos)
        << g.status().message();
  }
  auto plain = orfield::geo::readOsmRoads(writeTemp("small.osm", kSmallOsm));
  ASSERT_TRUE(plain) << plain.status().message();
  for (const auto& file : {writeCompressed<osmium::io::GzipCompressor>("small.osm.gz", kSmallOsm),
                           writeCompressed<osmium::io::Bzip2Compressor>("small.osm.bz2", kSmallOsm),
                           writeTemp("small.opl",
                                     "n1 v1 x8.39 y48.98\nn2 v1 x8.39 y48.981\n"
                                     "n3 v1 x8.391 y48.981\nn4 v1 x8.391 y48.98\n"
                                     "w10 v1 Thighway=residential,lanes=2 Nn1,n2\n"
                                     "w11 v1 Thighway=primary_link,oneway=-1 Nn2,n3\n"
                                     "w12 v1 Thighway=hovercraft_lane Nn3,n4\n"
                                     "w13 v1 Thighway=footway Nn4,n1\n")}) {
    auto g = orfield::geo::readOsmRoads(file);
    ASSERT_TRUE(g) << file << ": " << g.status().message();
    EXPECT_EQ(g->nodes.size(), plain->nodes.size()) << file;
    EXPECT_EQ(g->ways.size(), plain->ways.size()) << file;
    EXPECT_NEAR(g->totalLengthM(), plain->totalLengthM(), 1e-6) << file;
  }
  EXPECT_EQ(plain->nodes.size(), 4u);
}

// Two gzip members or bzip2 streams one after another (`cat`, pbzip2, lbzip2) are one file: all
// of it is read, not the first part. A cut file is an error naming it, never a shorter map.
template <class Compressor>
std::filesystem::path writeInTwoParts(const std::string& name, const std::string& text) {
  const auto a = writeCompressed<Compressor>(name + ".a", text.substr(0, text.size() / 2));
  const auto b = writeCompressed<Compressor>(name + ".b", text.substr(text.size() / 2));
  const auto file = writeTemp(name, "");
  std::ofstream out(file, std::ios::binary);
  out << std::ifstream(a, std::ios::binary).rdbuf() << std::ifstream(b, std::ios::binary).rdbuf();
  return file;
}

TEST(RoadGraph, ConcatenatedStreamsAreReadWholeAndACutOneIsAnError) {
  auto plain = orfield::geo::readOsmRoads(writeTemp("small.osm", kSmallOsm));
  ASSERT_TRUE(plain) << plain.status().message();
  for (const auto& file :
       {writeInTwoParts<osmium::io::GzipCompressor>("two.osm.gz", kSmallOsm),
        writeInTwoParts<osmium::io::Bzip2Compressor>("two.osm.bz2", kSmallOsm)}) {
    auto g = orfield::geo::readOsmRoads(file);
    ASSERT_TRUE(g) << file << ": " << g.status().message();
    EXPECT_EQ(g->ways.size(), plain->ways.size()) << file;
    EXPECT_NEAR(g->totalLengthM(), plain->totalLengthM(), 1e-6) << file;
  }
  const std::pair<std::filesystem::path, std::string> cut[] = {
      {writeCompressed<osmium::io::GzipCompressor>("cut.osm.gz", kSmallOsm),
       "cut.osm.gz is truncated or corrupt gzip data"},
      {writeCompressed<osmium::io::Bzip2Compressor>("cut.osm.bz2", kSmallOsm),
       "cut.osm.bz2 is truncated or corrupt bzip2 data"}};
  for (const auto& [file, expected] : cut) {
    std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
    auto g = orfield::geo::readOsmRoads(file);
    ASSERT_FALSE(g) << file;
    EXPECT_NE(g.status().message().find(expected), std::string::npos) << g.status().message();
  }
}

// Found by fuzz/fuzz_osm_pbf: libosmium kept the descriptor of every malformed PBF it failed
// on, until open() failed. A malformed PBF read 50 times leaves the open descriptors as they were.
TEST(RoadGraph, AMalformedPbfLeavesNoFileDescriptorOpen) {
  const std::filesystem::path bad =
      std::filesystem::path(ORFIELD_SOURCE_DIR) / "fuzz/corpus/osm_pbf/fd_leak_malformed_blob";
  const auto file = std::filesystem::temp_directory_path() / "orfield_fd_leak_test.osm.pbf";
  std::filesystem::copy_file(bad, file, std::filesystem::copy_options::overwrite_existing);
  auto openFds = [] {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) (void)e, ++n;
    return n;
  };
  ASSERT_FALSE(orfield::geo::readOsmRoads(file).hasValue());
  const int before = openFds();
  for (int i = 0; i < 50; ++i) ASSERT_FALSE(orfield::geo::readOsmRoads(file).hasValue());
  EXPECT_EQ(openFds(), before);
  std::filesystem::remove(file);
}

const std::filesystem::path kData = ORFIELD_SHARED_DATA_DIR;

TEST(RoadGraphRealData, ReadsBerlinOsmGzAndMonacoPbf) {
  const auto berlin = kData / "osm/berlin-siegessaeule.osm.gz";
  const auto monaco = kData / "osm/monaco.osm.pbf";
  if (!std::filesystem::exists(berlin) || !std::filesystem::exists(monaco)) {
    GTEST_SKIP() << "real OSM extracts absent under " << kData.string();
  }
  auto b = orfield::geo::readOsmRoads(berlin);
  ASSERT_TRUE(b) << b.status().message();
  EXPECT_GT(b->ways.size(), 20u);
  EXPECT_NEAR(b->anchor_lat_deg, 52.51, 0.05);
  auto m = orfield::geo::readOsmRoads(monaco);
  ASSERT_TRUE(m) << m.status().message();
  EXPECT_GT(m->ways.size(), 500u);
  EXPECT_NEAR(m->anchor_lat_deg, 43.73, 0.05);
  EXPECT_GT(m->totalLengthM(), 50000.0);
}

}  // namespace
