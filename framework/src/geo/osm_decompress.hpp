// The text of an OSM file as libosmium's parser will read it: a .gz or .bz2 file decompressed in
// memory (so that the coordinate checks in road_graph.cpp see the same bytes), at most 4 GiB,
// every gzip member and bzip2 stream of the file in order. A truncated or corrupt stream is an
// error naming the file, never a silently shorter map.
#pragma once

#include <osmium/io/file_compression.hpp>

#include <filesystem>
#include <string>

#include "orfield/core/expected.hpp"

namespace orfield::geo::detail {

inline constexpr std::size_t kMaxOsmTextBytes = std::size_t{4} << 30;

// `bytes` as read from `file`, decompressed when `compression` says so (none: returned as is).
core::Expected<std::string> decompressedOsm(std::string bytes,
                                            osmium::io::file_compression compression,
                                            const std::filesystem::path& file);

}  // namespace orfield::geo::detail
