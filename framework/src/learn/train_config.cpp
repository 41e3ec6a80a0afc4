// TrainConfig: the `orfield train` file (configs/train/*.yaml).
#include "orfield/config/yaml_read.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/learn/trainer.hpp"
#include "orfield/observe/dataset_builder.hpp"

namespace orfield::learn {

namespace {

using core::Status;

// node[key] into *out when present; errors name section.key.
template <class T>
Status readKey(const YAML::Node& node, const std::string& section, const std::string& key, T* out) {
  return config::readOptional(node, key, section.empty() ? key : section + "." + key, out);
}

Status onlyKeys(const YAML::Node& node, const std::string& section,
                const std::vector<std::string>& keys) {
  return config::checkKnownKeys(node, section, keys);
}

core::Expected<TownSpec> readTown(const YAML::Node& node, const std::string& where,
                                  const std::filesystem::path& dir) {
  ORFIELD_RETURN_IF_ERROR(onlyKeys(node, where, {"config", "seed", "lidar", "frames"}));
  if (!node || !node["config"]) return core::invalidArgument(where + ".config is required");
  TownSpec t;
  std::string config;
  ORFIELD_RETURN_IF_ERROR(readKey(node, where, "config", &config));
  t.config =
      std::filesystem::path(config).is_absolute() ? std::filesystem::path(config) : dir / config;
  ORFIELD_RETURN_IF_ERROR(readKey(node, where, "seed", &t.seed));
  ORFIELD_RETURN_IF_ERROR(readKey(node, where, "lidar", &t.lidar));
  ORFIELD_RETURN_IF_ERROR(readKey(node, where, "frames", &t.frames));
  if (!t.lidar.empty() && t.lidar != "hdl64e" && t.lidar != "livox_mid360") {
    return core::invalidArgument(where + ".lidar = '" + t.lidar +
                                 "' must be hdl64e or livox_mid360");
  }
  if (t.frames < 10 || t.frames > 100000) {
    return core::invalidArgument(where + ".frames = " + std::to_string(t.frames) +
                                 " must be in [10, 100000]");
  }
  if (!std::filesystem::exists(t.config)) {
    return core::notFound(where + ".config: " + t.config.string() + " does not exist");
  }
  return t;
}

Status readData(const YAML::Node& d, const std::filesystem::path& dir, TrainConfig* c) {
  ORFIELD_RETURN_IF_ERROR(
      onlyKeys(d, "data",
               {"towns", "validation", "validation_samples", "validation_seed", "pool_frames",
                "uses_per_frame", "workers", "full_scans", "town_cache"}));
  if (!d || !d["towns"] || !d["towns"].IsSequence())
    return core::invalidArgument(
        "data.towns (a list of {config, seed, lidar, frames}) is required");
  for (std::size_t i = 0; i < d["towns"].size(); ++i) {
    auto t = readTown(d["towns"][i], "data.towns[" + std::to_string(i) + "]", dir);
    if (!t) return t.status();
    c->data.towns.push_back(*t);
  }
  if (!d["validation"]) return core::invalidArgument("data.validation (a town) is required");
  auto v = readTown(d["validation"], "data.validation", dir);
  if (!v) return v.status();
  c->validation = *v;
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "validation_samples", &c->validation_samples));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "validation_seed", &c->validation_seed));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "pool_frames", &c->data.pool_frames));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "uses_per_frame", &c->data.uses_per_frame));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "workers", &c->data.workers));
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "full_scans", &c->data.full_scans));
  std::string cache;
  ORFIELD_RETURN_IF_ERROR(readKey(d, "data", "town_cache", &cache));
  if (!cache.empty()) {
    c->town_cache =
        std::filesystem::path(cache).is_absolute() ? std::filesystem::path(cache) : dir / cache;
  }
  return Status::ok();
}

Status readOptimiser(const YAML::Node& o, const std::filesystem::path& dir, TrainConfig* c) {
  ORFIELD_RETURN_IF_ERROR(
      onlyKeys(o, "optimiser",
               {"iterations", "batch_size", "lr", "head_lr", "weight_decay", "poly_power",
                "grad_clip", "init_from", "ego_weight", "ego_radius_m"}));
  if (!o) return Status::ok();
  std::string init;
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "init_from", &init));
  if (!init.empty()) {
    c->init_from =
        std::filesystem::path(init).is_absolute() ? std::filesystem::path(init) : dir / init;
    if (!std::filesystem::exists(c->init_from)) {
      return core::notFound("optimiser.init_from: " + c->init_from.string() + " does not exist");
    }
  }
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "iterations", &c->iterations));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "batch_size", &c->batch_size));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "lr", &c->lr));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "head_lr", &c->head_lr));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "weight_decay", &c->weight_decay));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "poly_power", &c->poly_power));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "grad_clip", &c->grad_clip));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "ego_weight", &c->ego_weight));
  ORFIELD_RETURN_IF_ERROR(readKey(o, "optimiser", "ego_radius_m", &c->ego_radius_m));
  return Status::ok();
}

Status readRun(const YAML::Node& r, TrainConfig* c) {
  ORFIELD_RETURN_IF_ERROR(onlyKeys(
      r, "run", {"threads", "log_every", "validate_every", "checkpoint_every", "keep_best"}));
  if (!r) return Status::ok();
  ORFIELD_RETURN_IF_ERROR(readKey(r, "run", "threads", &c->threads));
  ORFIELD_RETURN_IF_ERROR(readKey(r, "run", "log_every", &c->log_every));
  ORFIELD_RETURN_IF_ERROR(readKey(r, "run", "validate_every", &c->validate_every));
  ORFIELD_RETURN_IF_ERROR(readKey(r, "run", "checkpoint_every", &c->checkpoint_every));
  ORFIELD_RETURN_IF_ERROR(readKey(r, "run", "keep_best", &c->keep_best));
  return Status::ok();
}

Status readTrajectory(const YAML::Node& t, TrainConfig* c) {
  ORFIELD_RETURN_IF_ERROR(
      onlyKeys(t, "trajectory",
               {"mirror_probability", "route_shift_m", "route_rotate_deg", "min_future_m"}));
  if (!t) return Status::ok();
  TrajectorySampleParams& p = c->trajectory;
  ORFIELD_RETURN_IF_ERROR(readKey(t, "trajectory", "mirror_probability", &p.mirror_probability));
  ORFIELD_RETURN_IF_ERROR(readKey(t, "trajectory", "route_shift_m", &p.route_shift_m));
  ORFIELD_RETURN_IF_ERROR(readKey(t, "trajectory", "route_rotate_deg", &p.route_rotate_deg));
  ORFIELD_RETURN_IF_ERROR(readKey(t, "trajectory", "min_future_m", &p.min_future_m));
  return Status::ok();
}

Status positive(const std::string& key, double v, double lo, double hi) {
  if (v >= lo && v <= hi) return Status::ok();
  return core::invalidArgument(key + " = " + std::to_string(v) + " must be in [" +
                               std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace

Status TrainConfig::validate() const {
  ORFIELD_RETURN_IF_ERROR(network.validate());
  ORFIELD_RETURN_IF_ERROR(data.validate());
  ORFIELD_RETURN_IF_ERROR(trajectory.validate());
  const auto& g = data.observation.bev.geometry;
  if (g.rows % network.sideMultiple() != 0 || g.cols % network.sideMultiple() != 0) {
    return core::invalidArgument(
        "observation grid " + std::to_string(g.rows) + " x " + std::to_string(g.cols) +
        " is not a multiple of " + std::to_string(network.sideMultiple()) +
        (network.predictsTrajectory() ? " (network.downsample)"
                                      : " (network.downsample * 2^network.depth)"));
  }
  for (const TownSpec& t : data.towns) {
    if (t.name() == validation.name())
      return core::invalidArgument("data.validation is also a training town: " + t.name());
  }
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.iterations", iterations, 1, 1e8));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.batch_size", batch_size, 1, 256));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.lr", lr, 1e-8, 1.0));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.head_lr", head_lr, 1e-9, 1.0));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.weight_decay", weight_decay, 0, 1.0));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.poly_power", poly_power, 0, 10));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.grad_clip", grad_clip, 1e-6, 1e6));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.ego_weight", ego_weight, 1.0, 100.0));
  ORFIELD_RETURN_IF_ERROR(positive("optimiser.ego_radius_m", ego_radius_m, 0.0, 1000.0));
  ORFIELD_RETURN_IF_ERROR(positive("run.threads", threads, 1, 64));
  ORFIELD_RETURN_IF_ERROR(positive("run.log_every", log_every, 1, 1e6));
  ORFIELD_RETURN_IF_ERROR(positive("run.validate_every", validate_every, 1, 1e8));
  ORFIELD_RETURN_IF_ERROR(positive("run.checkpoint_every", checkpoint_every, 1, 1e8));
  ORFIELD_RETURN_IF_ERROR(positive("data.validation_samples", validation_samples, 1, 10000));
  return Status::ok();
}

core::Expected<TrainConfig> TrainConfig::fromFile(const std::filesystem::path& file) {
  auto root = config::loadYamlFile(file);
  if (!root) return root.status();
  const std::string origin = file.string();
  auto fail = [&](const Status& s) { return s.withContext(origin); };
  if (Status s = onlyKeys(*root, "",
                          {"name", "description", "seed", "network", "data", "observation",
                           "labels", "trajectory", "optimiser", "run"});
      !s) {
    return fail(s);
  }
  TrainConfig c;
  c.source = YAML::Clone(*root);
  const std::filesystem::path dir = file.parent_path();
  if (Status s = readKey(*root, "", "name", &c.name); !s) return fail(s);
  if (Status s = readKey(*root, "", "seed", &c.seed); !s) return fail(s);
  auto net = NetworkSpec::fromYaml((*root)["network"]);
  if (!net) return fail(net.status());
  c.network = *net;
  if (Status s = readData((*root)["data"], dir, &c); !s) return fail(s);
  auto obs = observe::ObserverParams::fromYaml((*root)["observation"]);
  if (!obs) return fail(obs.status());
  c.data.observation = *obs;
  auto labels = observe::labelParamsFromYaml((*root)["labels"], origin);
  if (!labels) return labels.status();
  c.data.labels = *labels;
  if (Status s = readTrajectory((*root)["trajectory"], &c); !s) return fail(s);
  if (!c.network.predictsTrajectory() && (*root)["trajectory"]) {
    return fail(core::invalidArgument(
        "trajectory: is for the end-to-end network (network.architecture: trajectory_cnn)"));
  }
  if (Status s = readOptimiser((*root)["optimiser"], dir, &c); !s) return fail(s);
  if (Status s = readRun((*root)["run"], &c); !s) return fail(s);
  c.data.seed = c.seed;
  if (Status s = c.validate(); !s) return fail(s);
  return c;
}

}  // namespace orfield::learn
