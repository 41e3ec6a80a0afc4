#include "orfield/pipeline/records/provenance.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "orfield/version.hpp"
#include "source_revision.hpp"

namespace orfield::pipeline {
namespace {

constexpr std::array<std::uint32_t, 64> kRoundConstants = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// SHA-256 (FIPS 180-4) over a byte stream, one 64-byte block at a time.
class Sha256 {
 public:
  void update(const unsigned char* data, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      block_[fill_++] = data[i];
      if (fill_ == 64) {
        compress();
        fill_ = 0;
      }
    }
    bits_ += static_cast<std::uint64_t>(n) * 8;
  }

  std::string hex() {
    const std::uint64_t bits = bits_;
    const unsigned char one = 0x80, zero = 0;
    update(&one, 1);
    while (fill_ != 56) update(&zero, 1);
    unsigned char length[8];
    for (int i = 0; i < 8; ++i) length[i] = static_cast<unsigned char>(bits >> (56 - 8 * i));
    update(length, 8);
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (std::uint32_t word : h_) {
      for (int shift = 28; shift >= 0; shift -= 4) out += digits[(word >> shift) & 0xf];
    }
    return out;
  }

 private:
  void compress() {
    std::array<std::uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i) {
      w[i] = std::uint32_t(block_[4 * i]) << 24 | std::uint32_t(block_[4 * i + 1]) << 16 |
             std::uint32_t(block_[4 * i + 2]) << 8 | std::uint32_t(block_[4 * i + 3]);
    }
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::array<std::uint32_t, 8> v = h_;
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t s1 = rotr(v[4], 6) ^ rotr(v[4], 11) ^ rotr(v[4], 25);
      const std::uint32_t ch = (v[4] & v[5]) ^ (~v[4] & v[6]);
      const std::uint32_t t1 = v[7] + s1 + ch + kRoundConstants[i] + w[i];
      const std::uint32_t s0 = rotr(v[0], 2) ^ rotr(v[0], 13) ^ rotr(v[0], 22);
      const std::uint32_t maj = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
      std::rotate(v.rbegin(), v.rbegin() + 1, v.rend());  // h = g, ..., b = a
      v[4] += t1;
      v[0] = t1 + s0 + maj;
    }
    for (int i = 0; i < 8; ++i) h_[i] += v[i];
  }

  std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                     0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<unsigned char, 64> block_{};
  std::size_t fill_ = 0;
  std::uint64_t bits_ = 0;
};

PluginLibraryRecord recordOf(const plugin::PluginHost& host, const std::string& type) {
  PluginLibraryRecord r;
  r.type = type;
  auto info = host.find(type);
  if (!info) {
    r.library = "unknown: " + info.status().message();
    return r;
  }
  r.kind = std::string(plugin::pluginKindName(info.value()->kind));
  r.library = info.value()->library.string();
  r.version = info.value()->framework_version;
  r.fingerprint = info.value()->fingerprint;
  auto sha = sha256OfFile(info.value()->library);
  r.sha256 = sha ? sha.value() : "unreadable: " + sha.status().message();
  return r;
}

}  // namespace

std::string sourceRevision() { return kSourceRevision; }

core::Expected<std::string> sha256OfFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return core::ioError(file.string() + ": cannot open");
  Sha256 sha;
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    sha.update(reinterpret_cast<const unsigned char*>(buffer.data()),
               static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return core::ioError(file.string() + ": read error");
  return sha.hex();
}

Provenance runProvenance(const config::Experiment& experiment, const plugin::PluginHost& host,
                         const PluginSet& plugins) {
  std::map<std::string, bool> types;  // sorted, one per type
  if (experiment.driver) types[experiment.driver->type] = true;
  for (const std::string& id : plugins.fieldIds()) {
    if (const config::PluginSpec* s = experiment.findField(id)) types[s->type] = true;
  }
  for (const std::string& id : plugins.plannerIds()) {
    if (const config::PluginSpec* s = experiment.findPlanner(id)) types[s->type] = true;
  }
  Provenance p;
  p.source_revision = sourceRevision();
  p.framework_version = ORFIELD_VERSION_STRING;
  for (const auto& [type, used] : types) p.plugins.push_back(recordOf(host, type));
  return p;
}

RunSelection runSelection(const FrameSelection& frames, const Shard& shard,
                          const std::vector<std::string>& only) {
  RunSelection s;
  s.frames = std::to_string(frames.begin) + ":" +
             (frames.end < 0 ? std::string() : std::to_string(frames.end)) + ":" +
             std::to_string(frames.step);
  s.shard = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  s.only = only;
  return s;
}

namespace {

// "I/N" -> (I, N); (-1, -1) when it is not that form.
std::pair<int, int> parseShard(const std::string& text) {
  int index = -1, count = -1;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> index >> slash >> count) || slash != '/' || !in.eof()) return {-1, -1};
  return {index, count};
}

}  // namespace

RunSelection mergeSelections(const std::vector<RunSelection>& shards, std::string* missing) {
  const auto say = [&](const std::string& line) {
    if (missing) *missing = line;
  };
  if (shards.empty()) return {};
  RunSelection out = shards.front();
  const int count = parseShard(out.shard).second;
  std::vector<int> seen(static_cast<std::size_t>(std::max(count, 0)), 0);
  for (const RunSelection& s : shards) {
    const auto [index, n] = parseShard(s.shard);
    if (s.frames != out.frames || s.only != out.only || n != count || index < 0 || index >= n) {
      say("the folders were run with different selections (" + selectionFlags(out) + " and " +
          selectionFlags(s) + "); the first is recorded");
      return out;
    }
    ++seen[static_cast<std::size_t>(index)];
  }
  std::string have, lacking;
  for (int i = 0; i < count; ++i) {
    const std::string id = std::to_string(i);
    if (seen[static_cast<std::size_t>(i)] > 0) have += (have.empty() ? "" : ",") + id;
    if (seen[static_cast<std::size_t>(i)] == 0) lacking += (lacking.empty() ? "" : ", ") + id;
  }
  if (lacking.empty()) {
    out.shard = "0/1";
  } else {
    out.shard = have + "/" + std::to_string(count);
    say("shard " + lacking + " of " + std::to_string(count) + " not merged");
  }
  return out;
}

std::string selectionFlags(const RunSelection& selection) {
  std::string flags = "--frames " + selection.frames + " --shard " + selection.shard;
  if (!selection.only.empty()) flags += " --only";
  for (const std::string& o : selection.only) flags += " " + o;
  return flags;
}

std::optional<RunSelection> recordedSelection(const std::filesystem::path& config_file) {
  std::ifstream in(config_file.parent_path() / "run.json");
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.contains("selection")) return std::nullopt;
    const nlohmann::json& s = j.at("selection");
    RunSelection out;
    out.frames = s.at("frames").get<std::string>();
    out.shard = s.at("shard").get<std::string>();
    out.only = s.at("only").get<std::vector<std::string>>();
    return out;
  } catch (const std::exception&) {
    return std::nullopt;  // not a run folder's run.json: nothing to say
  }
}

}  // namespace orfield::pipeline
