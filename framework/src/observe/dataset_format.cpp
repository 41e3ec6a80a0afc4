#include "orfield/observe/dataset_format.hpp"

#include <nlohmann/json.hpp>

#include <bit>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "orfield/io/atomic_file.hpp"

namespace orfield::observe {

static_assert(std::endian::native == std::endian::little, "the sample format is little-endian");

SampleTensors toTensors(const TrainingSample& s) {
  SampleTensors t;
  t.rows = s.bev.rows();
  t.cols = s.bev.cols();
  const std::size_t n = static_cast<std::size_t>(t.rows) * t.cols;
  t.input.assign(6 * n, 0.f);
  for (std::size_t k = 0; k < n; ++k) {
    for (int ch = 0; ch < 3; ++ch) t.input[ch * n + k] = s.bev.data()[k][ch];
    if (s.initial_field.vectors().size() == n) {
      t.input[3 * n + k] = s.initial_field.vectors().data()[k].x();
      t.input[4 * n + k] = s.initial_field.vectors().data()[k].y();
    }
    if (s.distance.size() == n) t.input[5 * n + k] = s.distance.data()[k];
  }
  t.target_angle.assign(s.target_angle.values().begin(), s.target_angle.values().end());
  t.mask.resize(n);
  for (std::size_t k = 0; k < n; ++k) t.mask[k] = s.mask.data()[k] ? 1.f : 0.f;
  return t;
}

core::Status writeSample(const std::filesystem::path& dir, const std::string& name,
                         const SampleTensors& t) {
  const std::size_t n = static_cast<std::size_t>(t.rows) * t.cols;
  if (t.input.size() != 6 * n || t.target_angle.size() != n || t.mask.size() != n) {
    return core::invalidArgument("sample '" + name + "': tensor sizes do not match " +
                                 std::to_string(t.rows) + " x " + std::to_string(t.cols));
  }
  std::string bin;
  bin.reserve(8 * n * sizeof(float));
  auto append = [&](const std::vector<float>& v) {
    bin.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  };
  append(t.input);
  append(t.target_angle);
  append(t.mask);
  nlohmann::json h;
  h["format"] = "orfield-sample-v1";
  h["dtype"] = "float32";
  h["byte_order"] = "little";
  h["data"] = name + ".bin";
  h["tensors"] = {
      {{"name", "input"},
       {"shape", {6, t.rows, t.cols}},
       {"offset", 0},
       {"channels",
        {"bev_intensity", "bev_height", "bev_density", "initial_x", "initial_y", "distance"}}},
      {{"name", "target_angle"},
       {"shape", {t.rows, t.cols}},
       {"offset", 6 * n * sizeof(float)},
       {"unit", "rad, atan2(v_y, v_x), body frame"}},
      {{"name", "mask"}, {"shape", {t.rows, t.cols}}, {"offset", 7 * n * sizeof(float)}}};
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(dir / (name + ".bin"), bin));
  return io::writeFileAtomic(dir / (name + ".json"), h.dump(2) + "\n");
}

namespace {

// The string at `key` of an object; empty when it is absent or not a string.
std::string stringField(const nlohmann::json& h, const char* key) {
  const auto it = h.find(key);
  return it != h.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

core::Expected<SampleTensors> readSample(const std::filesystem::path& json_file) {
  std::ifstream in(json_file);
  if (!in) return core::ioError("cannot open sample header " + json_file.string());
  nlohmann::json h;
  try {
    in >> h;
  } catch (const std::exception& e) {
    return core::parseError(json_file.string() + ": " + e.what());
  }
  // value() throws on a non-object header or a non-string field (found by fuzz_sample_header).
  if (!h.is_object()) return core::parseError(json_file.string() + ": not a JSON object");
  if (stringField(h, "format") != "orfield-sample-v1" || stringField(h, "dtype") != "float32") {
    return core::parseError(json_file.string() + ": format/dtype is not orfield-sample-v1/float32");
  }
  SampleTensors t;
  try {
    const auto& shape = h.at("tensors").at(0).at("shape");
    // Integers only: get<int>() of 4e30 would be a float-to-int conversion (undefined).
    for (int k : {1, 2}) {
      if (!shape.at(k).is_number_integer() || shape.at(k).get<std::int64_t>() < 1 ||
          shape.at(k).get<std::int64_t>() > 20000)
        return core::parseError(json_file.string() + ": tensors[0].shape[" + std::to_string(k) +
                                "] = " + shape.at(k).dump() + ": not an integer in [1, 20000]");
    }
    t.rows = shape.at(1).get<int>();
    t.cols = shape.at(2).get<int>();
  } catch (const std::exception& e) {
    return core::parseError(json_file.string() + ": tensors[0].shape: " + e.what());
  }
  if (t.rows <= 0 || t.cols <= 0 || t.rows > 20000 || t.cols > 20000) {
    return core::parseError(json_file.string() + ": bad shape");
  }
  const std::size_t n = static_cast<std::size_t>(t.rows) * t.cols;
  const std::string data = stringField(h, "data");
  if (data.empty()) return core::parseError(json_file.string() + ": data: not a file name");
  const auto bin_file = json_file.parent_path() / data;
  std::ifstream bin(bin_file, std::ios::binary | std::ios::ate);
  if (!bin) return core::ioError("cannot open sample data " + bin_file.string());
  if (static_cast<std::size_t>(bin.tellg()) != 8 * n * sizeof(float)) {
    return core::parseError(bin_file.string() + ": size " + std::to_string(bin.tellg()) +
                            " bytes, expected " + std::to_string(8 * n * sizeof(float)));
  }
  bin.seekg(0);
  t.input.resize(6 * n);
  t.target_angle.resize(n);
  t.mask.resize(n);
  bin.read(reinterpret_cast<char*>(t.input.data()),
           static_cast<std::streamsize>(6 * n * sizeof(float)));
  bin.read(reinterpret_cast<char*>(t.target_angle.data()),
           static_cast<std::streamsize>(n * sizeof(float)));
  bin.read(reinterpret_cast<char*>(t.mask.data()), static_cast<std::streamsize>(n * sizeof(float)));
  if (!bin) return core::ioError(bin_file.string() + ": read failed");
  return t;
}

}  // namespace orfield::observe
