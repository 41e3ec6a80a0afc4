#include "osm_decompress.hpp"

#include <bzlib.h>
#include <zlib.h>

#include <limits>
#include <memory>

namespace orfield::geo::detail {
namespace {

constexpr unsigned int kChunk = 1u << 20;

core::Status tooLarge(const std::filesystem::path& file) {
  return core::parseError("OSM file " + file.string() + " decompresses to more than 4 GiB");
}

core::Status broken(const std::filesystem::path& file, const char* format, const std::string& why,
                    std::size_t text_bytes) {
  return core::parseError("OSM file " + file.string() + " is truncated or corrupt " + format +
                          " data (" + why + " after " + std::to_string(text_bytes) +
                          " bytes of text)");
}

// zlib directly (gzip or zlib headers, told apart by zlib). Members one after another (`cat
// a.gz b.gz`) are read to the end; libosmium's buffer decompressor stops after the first.
core::Expected<std::string> gunzip(const std::string& bytes, const std::filesystem::path& file) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) {
    return core::internalError("zlib could not start decompressing OSM file " + file.string());
  }
  const std::unique_ptr<z_stream, int (*)(z_stream*)> end(&z, inflateEnd);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string text;
  for (;;) {
    const std::size_t old = text.size();
    text.resize(old + kChunk);
    z.next_out = reinterpret_cast<Bytef*>(text.data() + old);
    z.avail_out = kChunk;
    const int rc = inflate(&z, Z_NO_FLUSH);
    text.resize(old + kChunk - z.avail_out);
    if (text.size() > kMaxOsmTextBytes) return tooLarge(file);
    if (rc == Z_STREAM_END) {
      if (z.avail_in == 0) return text;
      inflateReset(&z);  // the next member
    } else if (rc == Z_BUF_ERROR || (rc == Z_OK && z.avail_in == 0 && z.avail_out > 0)) {
      return broken(file, "gzip", "the stream ends early", text.size());
    } else if (rc != Z_OK) {
      return broken(file, "gzip",
                    "zlib error " + std::to_string(rc) + (z.msg ? ", " : "") + (z.msg ? z.msg : ""),
                    text.size());
    }
  }
}

// libbz2 directly: libosmium's bzip2 buffer decompressor ends a truncated stream as if it were
// whole (BZ_OK with the input used up) and stops after the first of several streams (pbzip2 and
// lbzip2 write one per block), either of which would hand the parser a shorter map.
core::Expected<std::string> bunzip2(const std::string& bytes, const std::filesystem::path& file) {
  std::string text;
  std::size_t used = 0;
  while (used < bytes.size()) {  // one bzip2 stream per pass
    bz_stream s{};
    if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) {
      return core::internalError("libbz2 could not start decompressing OSM file " + file.string());
    }
    const std::unique_ptr<bz_stream, int (*)(bz_stream*)> end(&s, BZ2_bzDecompressEnd);
    s.next_in = const_cast<char*>(bytes.data() + used);
    s.avail_in = static_cast<unsigned int>(bytes.size() - used);
    int rc = BZ_OK;
    while (rc == BZ_OK) {
      const std::size_t old = text.size();
      text.resize(old + kChunk);
      s.next_out = text.data() + old;
      s.avail_out = kChunk;
      rc = BZ2_bzDecompress(&s);
      text.resize(old + kChunk - s.avail_out);
      if (text.size() > kMaxOsmTextBytes) return tooLarge(file);
      if (rc == BZ_OK && s.avail_in == 0 && s.avail_out > 0) {
        return broken(file, "bzip2", "the stream ends early", text.size());
      }
    }
    if (rc != BZ_STREAM_END) {
      return broken(file, "bzip2", "bzlib error " + std::to_string(rc), text.size());
    }
    used = bytes.size() - s.avail_in;
  }
  return text;
}

}  // namespace

core::Expected<std::string> decompressedOsm(std::string bytes,
                                            osmium::io::file_compression compression,
                                            const std::filesystem::path& file) {
  if (compression == osmium::io::file_compression::none) return bytes;
  if (bytes.size() >= std::numeric_limits<unsigned int>::max()) {
    return core::parseError("OSM file " + file.string() + " is over 4 GiB compressed");
  }
  if (compression == osmium::io::file_compression::bzip2) return bunzip2(bytes, file);
  return gunzip(bytes, file);
}

}  // namespace orfield::geo::detail
