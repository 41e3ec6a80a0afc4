#include "orfield/observe/dataset_builder.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include "orfield/config/yaml_read.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/observe/dataset_format.hpp"
#include "orfield/observe/dataset_shard.hpp"
#include "orfield/observe/sequence_frame.hpp"

namespace orfield::observe {

namespace {

template <class T>
core::Status readKey(const YAML::Node& node, const std::string& section, const std::string& key,
                     T* out) {
  return config::readOptional(node, key, section + "." + key, out);
}

}  // namespace

core::Expected<TrainingLabelParams> labelParamsFromYaml(const YAML::Node& l,
                                                        const std::string& origin) {
  TrainingLabelParams p;
  if (!l || l.IsNull()) return p;
  if (!l.IsMap()) return core::invalidArgument(origin + ": labels must be a map");
  for (const auto& kv : l) {
    const std::string k = kv.first.as<std::string>();
    if (k == "field") {
      std::string name;
      ORFIELD_RETURN_IF_ERROR(readKey(l, "labels", k, &name).withContext(origin));
      if (name != "gradient" && name != "route_tangent") {
        return core::invalidArgument(origin + ": labels.field = '" + name +
                                     "' is not one of: gradient, route_tangent");
      }
      p.field = name == "gradient" ? LabelField::kGradient : LabelField::kRouteTangent;
      continue;
    }
    double* dv = k == "min_route_m"          ? &p.min_route_m
                 : k == "shift_m"            ? &p.shift_m
                 : k == "rotation_noise_deg" ? &p.rotation_noise_deg
                 : k == "p_augment"          ? &p.p_augment
                 : k == "p_rotate"           ? &p.p_rotate
                 : k == "p_flip"             ? &p.p_flip
                 : k == "p_dropout"          ? &p.p_dropout
                 : k == "dropout_fraction"   ? &p.dropout_fraction
                 : k == "route_rdp_m"        ? &p.route_rdp_m
                 : k == "route_decimation_m" ? &p.route_decimation_m
                 : k == "route_jitter_m"     ? &p.route_jitter_m
                                             : nullptr;
    if (dv == nullptr)
      return core::invalidArgument(origin + ": labels." + k + " is not a known key");
    ORFIELD_RETURN_IF_ERROR(readKey(l, "labels", k, dv).withContext(origin));
  }
  ORFIELD_RETURN_IF_ERROR(p.validate().withContext(origin));
  return p;
}

core::Expected<DatasetConfig> DatasetConfig::fromFile(const std::filesystem::path& file) {
  auto root = config::loadYamlFile(file);
  if (!root) return root.status();
  DatasetConfig c;
  const YAML::Node d = (*root)["dataset"];
  if (!d || !d.IsMap() || !d["sequence"]) {
    return core::invalidArgument(file.string() +
                                 ": dataset.sequence (a KITTI sequence folder) is required");
  }
  for (const auto& kv : d) {
    const std::string k = kv.first.as<std::string>();
    if (k != "sequence" && k != "first_frame" && k != "last_frame" && k != "frame_step" &&
        k != "samples_per_frame" && k != "seed") {
      return core::invalidArgument(file.string() + ": dataset." + k + " is not a known key");
    }
  }
  std::string seq;
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "sequence", &seq));
  c.sequence = std::filesystem::path(seq).is_absolute() ? std::filesystem::path(seq)
                                                        : file.parent_path() / seq;
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "first_frame", &c.first_frame));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "last_frame", &c.last_frame));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "frame_step", &c.frame_step));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "samples_per_frame", &c.samples_per_frame));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "dataset", "seed", &c.seed));
  if (c.first_frame < 0 || c.frame_step < 1 || c.samples_per_frame < 1 ||
      c.samples_per_frame > 1000) {
    return core::invalidArgument(file.string() +
                                 ": dataset.first_frame >= 0, frame_step >= 1 and "
                                 "samples_per_frame in [1, 1000] are required");
  }
  auto obs = ObserverParams::fromYaml((*root)["observation"]);
  if (!obs) return obs.status().withContext(file.string());
  c.observation = *obs;
  auto labels = labelParamsFromYaml((*root)["labels"], file.string());
  if (!labels) return labels.status();
  c.labels = *labels;
  c.labels.curve = c.observation.curve;  // the sample's initial field as inference builds it
  c.labels.initial = c.observation.initial;
  return c;
}

core::Expected<FrameTrainingInputs> frameTrainingInputs(const core::Frame& frame,
                                                        const ObserverParams& params) {
  if (!frame.ground_truth || frame.ground_truth->full_observation.empty()) {
    return core::failedPrecondition("frame " + std::to_string(frame.index) +
                                    " has no full observation for the training labels");
  }
  const BevParams& bev = params.bev;
  FrameTrainingInputs in;
  in.partial = rasterizeBev(frame.cloud, bev);
  const core::PointCloud& full = frame.ground_truth->full_observation;
  if (full.hasLabels()) {
    in.free = freeSpaceFromLabels(rasterizeLabels(full, bev), params.label_free_space);
  } else {
    auto g = geometricFreeSpace(full, bev, params.geometric_free_space);
    if (!g) return g.status();
    in.free = std::move(g.value());
  }
  // Blind: cells the full observation never saw (no point) that are not free.
  const BevGrid full_bev = rasterizeBev(full, bev);
  in.blind = Mask(bev.geometry, 0);
  for (std::size_t k = 0; k < in.blind.size(); ++k) {
    in.blind.data()[k] = (full_bev.data()[k][2] == 0.f && !in.free.data()[k]) ? 1 : 0;
  }
  return in;
}

namespace {

// The frames of the config that have a scan, in order.
std::vector<long> datasetFrames(const DatasetConfig& c, const io::KittiSequence& seq) {
  std::size_t scans = 0;
  while (std::filesystem::exists(seq.scanPath(scans))) ++scans;
  const long last = c.last_frame < 0 ? static_cast<long>(scans) - 1
                                     : std::min<long>(c.last_frame, static_cast<long>(scans) - 1);
  std::vector<long> frames;
  for (long i = c.first_frame; i <= last; i += c.frame_step) frames.push_back(i);
  return frames;
}

// The draws of one frame's samples: seeded by the dataset's seed and the frame alone, so a
// shard draws what the whole build draws.
std::mt19937_64 frameRng(std::uint64_t seed, long frame) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(frame)};
  return std::mt19937_64(seq);
}

// One frame's samples, named by their place in the whole build; appended to `index`.
core::Status writeFrameSamples(const DatasetConfig& c, const io::KittiSequence& seq, long frame,
                               std::size_t first_sample, const std::filesystem::path& out,
                               nlohmann::json* index, DatasetSummary* summary, double* label_ms) {
  auto loaded = loadSequenceFrame(seq, static_cast<std::size_t>(frame), {});
  if (!loaded) return loaded.status();
  auto inputs = frameTrainingInputs(*loaded, c.observation);
  if (!inputs) return inputs.status().withContext("frame " + std::to_string(frame));
  const auto& [partial, free, blind] = *inputs;
  std::mt19937_64 rng = frameRng(c.seed, frame);
  for (int s = 0; s < c.samples_per_frame; ++s) {
    const auto t0 = std::chrono::steady_clock::now();
    auto sample = makeTrainingSample(partial, free, blind, c.labels, &rng);
    *label_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!sample) return sample.status();
    char name[64];
    std::snprintf(name, sizeof(name), "sample_%06zu", first_sample + static_cast<std::size_t>(s));
    ORFIELD_RETURN_IF_ERROR(writeSample(out, name, toTensors(*sample)));
    index->push_back({{"name", name}, {"frame", frame}, {"has_route", sample->has_route}});
    ++summary->samples;
    summary->with_route += sample->has_route;
  }
  return core::Status::ok();
}

}  // namespace

core::Expected<DatasetSummary> buildDataset(
    const DatasetConfig& c, const std::filesystem::path& out,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  return buildDatasetShard(c, out, DatasetShard{}, progress);
}

core::Expected<DatasetSummary> buildDatasetShard(
    const DatasetConfig& c, const std::filesystem::path& out, DatasetShard shard,
    const std::function<void(std::size_t, std::size_t)>& progress) {
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    return core::invalidArgument("dataset shard " + std::to_string(shard.index) + "/" +
                                 std::to_string(shard.count) + ": need 0 <= I < N");
  }
  auto seq = io::KittiSequence::open(c.sequence);
  if (!seq) return seq.status();
  if (!seq->hasScans())
    return core::failedPrecondition(c.sequence.string() + " has no velodyne scans");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return core::ioError("cannot create " + out.string() + ": " + ec.message());
  const std::vector<long> frames = datasetFrames(c, *seq);
  DatasetSummary summary;
  double label_ms = 0.0;
  nlohmann::json index = nlohmann::json::array();
  const std::size_t count = static_cast<std::size_t>(shard.count);
  const std::size_t mine =
      (frames.size() + count - 1 - static_cast<std::size_t>(shard.index)) / count;
  std::size_t done = 0;
  for (std::size_t n = static_cast<std::size_t>(shard.index); n < frames.size(); n += count) {
    const std::size_t first = n * static_cast<std::size_t>(c.samples_per_frame);
    ORFIELD_RETURN_IF_ERROR(
        writeFrameSamples(c, *seq, frames[n], first, out, &index, &summary, &label_ms));
    if (progress) progress(++done, mine);
  }
  summary.label_ms_per_sample =
      summary.samples ? label_ms / static_cast<double>(summary.samples) : 0.0;
  const BevParams& bev = c.observation.bev;
  nlohmann::json doc{{"format", "orfield-sample-v1"},
                     {"sequence", c.sequence.string()},
                     {"rows", bev.geometry.rows},
                     {"cols", bev.geometry.cols},
                     {"resolution_m", bev.geometry.resolution_m},
                     {"samples", index}};
  if (shard.count > 1)
    doc["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  ORFIELD_RETURN_IF_ERROR(io::writeFileAtomic(out / "index.json", doc.dump(2) + "\n"));
  return summary;
}

}  // namespace orfield::observe
