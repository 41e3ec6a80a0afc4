#include "orfield/learn/trainer.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>

#include "loss_curve.hpp"
#include "networks.hpp"
#include "orfield/io/atomic_file.hpp"
#include "orfield/version.hpp"
#include "training_batch.hpp"

namespace orfield::learn {

namespace {

using Clock = std::chrono::steady_clock;
using core::Status;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The optimiser of §4.5: AdamW, backbone at lr, the head at head_lr, weight decay (the instance
// norms have no parameters, so every parameter decays).
std::unique_ptr<torch::optim::AdamW> makeOptimiser(const net::Network& model,
                                                   const TrainConfig& c) {
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(model.backbone,
                      std::make_unique<torch::optim::AdamWOptions>(
                          torch::optim::AdamWOptions(c.lr).weight_decay(c.weight_decay)));
  groups.emplace_back(model.head,
                      std::make_unique<torch::optim::AdamWOptions>(
                          torch::optim::AdamWOptions(c.head_lr).weight_decay(c.weight_decay)));
  return std::make_unique<torch::optim::AdamW>(std::move(groups));
}

// Sets both groups' learning rate for iteration `it`; returns the backbone's.
double setPolyLr(torch::optim::AdamW& opt, const TrainConfig& c, long it) {
  const double f =
      std::pow(1.0 - static_cast<double>(it) / static_cast<double>(c.iterations), c.poly_power);
  auto& groups = opt.param_groups();
  static_cast<torch::optim::AdamWOptions&>(groups[0].options()).lr(c.lr * f);
  static_cast<torch::optim::AdamWOptions&>(groups[1].options()).lr(c.head_lr * f);
  return c.lr * f;
}

// A loss over a set of batches: the mean over every masked cell or valid waypoint.
template <class LossOf>
double meanOver(const std::vector<Batch>& batches, LossOf loss_of) {
  double err = 0.0, weight = 0.0;
  for (const Batch& b : batches) {
    const double w = b.mask.sum().item<double>();
    err += loss_of(b).template item<double>() * w;
    weight += w;
  }
  return weight > 0 ? err / weight : 0.0;
}

// The loss of the input alone (the initial field, or following the route): what to beat.
double identityLoss(const std::vector<Batch>& batches, const NetworkSpec& spec) {
  return meanOver(batches, [&](const Batch& b) { return inputLoss(b, spec); });
}

// The task loss over the validation set, evaluation mode.
double validationLoss(net::Network& model, const std::vector<Batch>& batches,
                      const NetworkSpec& spec) {
  torch::NoGradGuard no_grad;
  model.module->eval();
  const double loss =
      meanOver(batches, [&](const Batch& b) { return taskLoss(model.forward(b.input), b, spec); });
  model.module->train();
  return loss;
}

// checkpoint.pt: model, optimiser and counters in one archive, written to a temporary name and
// renamed, so a kill leaves the previous checkpoint intact.
Status saveCheckpoint(const std::filesystem::path& file, torch::nn::Module& model,
                      torch::optim::AdamW& opt, long it, long samples, double wall_s) {
  try {
    torch::serialize::OutputArchive archive, optim;
    model.save(archive);
    opt.save(optim);
    archive.write("optimizer", optim);
    archive.write("counters",
                  torch::tensor({static_cast<double>(it), static_cast<double>(samples), wall_s},
                                torch::kFloat64));
    const std::filesystem::path tmp = file.string() + ".tmp";
    archive.save_to(tmp.string());
    std::filesystem::rename(tmp, file);
  } catch (const std::exception& e) {
    return core::ioError("cannot write checkpoint " + file.string() + ": " + e.what());
  }
  return Status::ok();
}

// The network's weights alone (model.pt, best.pt), under a temporary name and renamed.
Status saveWeights(torch::nn::Module& model, const std::filesystem::path& file) {
  try {
    torch::serialize::OutputArchive archive;
    model.save(archive);
    const std::filesystem::path tmp = file.string() + ".tmp";
    archive.save_to(tmp.string());
    std::filesystem::rename(tmp, file);
  } catch (const std::exception& e) {
    return core::ioError("cannot write " + file.string() + ": " + e.what());
  }
  return Status::ok();
}

Status loadCheckpoint(const std::filesystem::path& file, torch::nn::Module& model,
                      torch::optim::AdamW& opt, long* it, long* samples, double* wall_s) {
  try {
    torch::serialize::InputArchive archive, optim;
    archive.load_from(file.string());
    model.load(archive);
    archive.read("optimizer", optim);
    opt.load(optim);
    torch::Tensor counters;
    archive.read("counters", counters);
    *it = static_cast<long>(counters[0].item<double>());
    *samples = static_cast<long>(counters[1].item<double>());
    *wall_s = counters[2].item<double>();
  } catch (const std::exception& e) {
    return core::parseError("cannot resume from " + file.string() + ": " +
                            net::firstLine(e.what()));
  }
  return Status::ok();
}

// train.jsonl keeps the records up to `it` (those after the checkpoint are redone).
core::Expected<std::vector<nlohmann::json>> readLog(const std::filesystem::path& file, long it) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      nlohmann::json j = nlohmann::json::parse(line);
      if (j.value("iteration", 0L) <= it) out.push_back(std::move(j));
    } catch (const nlohmann::json::exception&) {
      break;  // a half-written last line after a kill
    }
  }
  return out;
}

Status writeLog(const std::filesystem::path& file, const std::vector<nlohmann::json>& records) {
  std::string text;
  for (const auto& r : records) text += r.dump() + "\n";
  return io::writeFileAtomic(file, text);
}

struct RunFiles {
  std::filesystem::path dir, checkpoint, best, log, curve, config, model;
  explicit RunFiles(const std::filesystem::path& d)
      : dir(d),
        checkpoint(d / "checkpoint.pt"),
        best(d / "best.pt"),
        log(d / "train.jsonl"),
        curve(d / "loss.png"),
        config(d / "config.yaml"),
        model(d / "model.pt") {}
};

Status prepareFolder(const TrainConfig& c, const RunFiles& f, bool resume) {
  std::error_code ec;
  std::filesystem::create_directories(f.dir, ec);
  if (ec) return core::ioError("cannot create " + f.dir.string() + ": " + ec.message());
  if (resume && !std::filesystem::exists(f.checkpoint)) {
    return core::notFound("--resume: " + f.checkpoint.string() + " does not exist");
  }
  if (!resume && std::filesystem::exists(f.checkpoint)) {
    return core::failedPrecondition(f.dir.string() +
                                    " already holds a training run; add --resume to go on, or "
                                    "choose another --out");
  }
  YAML::Emitter em;
  em << c.source;
  if (resume && std::filesystem::exists(f.config)) {
    std::ifstream in(f.config);
    std::stringstream old;
    old << in.rdbuf();
    if (old.str() != std::string(em.c_str()) + "\n") {
      return core::failedPrecondition("--resume: the config differs from " + f.config.string() +
                                      " (the run it would continue)");
    }
    return Status::ok();
  }
  return io::writeFileAtomic(f.config, std::string(em.c_str()) + "\n");
}

ModelCard makeCard(const TrainConfig& c, long params) {
  ModelCard card;
  card.network = c.network;
  if (c.network.predictsTrajectory()) card.output = kTrajectoryOutput;
  card.rows = c.data.observation.bev.geometry.rows;
  card.cols = c.data.observation.bev.geometry.cols;
  card.resolution_m = c.data.observation.bev.geometry.resolution_m;
  card.framework_version = ORFIELD_VERSION_STRING;
  if (!c.network.predictsTrajectory())
    card.curve = observe::curveKindName(c.data.observation.curve.kind);
  card.parameters = params;
  for (const auto& t : c.data.towns) card.training.towns.push_back(t.name());
  card.training.validation_town = c.validation.name();
  card.training.batch_size = c.batch_size;
  return card;
}

std::vector<Batch> toBatches(const std::vector<observe::SampleTensors>& set,
                             const NetworkSpec& spec, int batch_size) {
  std::vector<Batch> out;
  for (std::size_t i = 0; i < set.size(); i += static_cast<std::size_t>(batch_size)) {
    const auto end = std::min(set.size(), i + static_cast<std::size_t>(batch_size));
    out.push_back(
        toBatch({set.begin() + static_cast<long>(i), set.begin() + static_cast<long>(end)}, spec));
  }
  return out;
}

// The task's sample recipe: the learned field's (null, the stream's default) or the end-to-end
// baseline's with the network's waypoints.
std::shared_ptr<const SampleRecipe> recipeOf(const TrainConfig& c) {
  if (!c.network.predictsTrajectory()) return nullptr;
  TrajectorySampleParams p = c.trajectory;
  p.waypoints = c.network.waypoints;
  p.spacing_m = c.network.waypoint_spacing_m;
  return trajectoryRecipe(c.data.observation, p);
}

// The state of one training run while it iterates.
class Run {
 public:
  Run(const TrainConfig& c, const RunFiles& f, const std::function<void(const TrainProgress&)>& p)
      : c_(c), f_(f), progress_(p), model_(net::makeTrainable(c.network)) {
    opt_ = makeOptimiser(model_, c);
  }

  Status begin(bool resume) {
    if (resume) {
      ORFIELD_RETURN_IF_ERROR(
          loadCheckpoint(f_.checkpoint, *model_.module, *opt_, &it_, &samples_, &wall_before_));
      auto log = readLog(f_.log, it_);
      if (!log) return log.status();
      log_ = std::move(*log);
      for (const auto& r : log_) {
        if (r.contains("val_loss")) last_val_ = r["val_loss"].get<double>();
        if (r.value("best", false)) {
          best_val_ = last_val_;
          best_it_ = r.value("iteration", 0L);
        }
      }
      ORFIELD_RETURN_IF_ERROR(writeLog(f_.log, log_));
      say("resumed at iteration " + std::to_string(it_) + " of " + std::to_string(c_.iterations));
    } else if (!c_.init_from.empty()) {
      ORFIELD_RETURN_IF_ERROR(
          net::loadCheckedWeights(c_.init_from, *model_.module, c_.network.architecture)
              .withContext("optimiser.init_from"));
      say("initialised from " + c_.init_from.string());
    }
    return Status::ok();
  }

  Status prepareData(const std::filesystem::path& cache) {
    auto log = [&](const std::string& line) { say(line); };
    auto train_seqs = recordTowns(c_.data.towns, cache, log);
    if (!train_seqs) return train_seqs.status();
    auto val_seqs = recordTowns({c_.validation}, cache, log);
    if (!val_seqs) return val_seqs.status();
    const auto recipe = recipeOf(c_);
    auto val = SampleStream::fixedSet(c_.data, *val_seqs, c_.validation_samples, c_.validation_seed,
                                      recipe);
    if (!val) return val.status().withContext("validation town " + c_.validation.name());
    validation_ = toBatches(*val, c_.network, c_.batch_size);
    if (!c_.network.predictsTrajectory() && c_.ego_weight != 1.0 && c_.ego_radius_m > 0.0) {
      const core::GridGeometry& g = c_.data.observation.bev.geometry;
      std::vector<float> w = egoLossWeights(g, c_.ego_weight, c_.ego_radius_m);
      loss_weight_ = torch::from_blob(w.data(), {1, 1, g.rows, g.cols}, torch::kFloat32).clone();
    }
    identity_val_ = identityLoss(validation_, c_.network);
    say("validation set: " + std::to_string(val->size()) + " samples; loss of the input alone (" +
        (c_.network.predictsTrajectory() ? "following the OSM route window"
                                         : "the initial field itself, delta = 0") +
        "): " + std::to_string(identity_val_));
    SampleStreamParams p = c_.data;
    p.seed = c_.seed * 7919u + static_cast<std::uint64_t>(it_);  // a fresh stream on resume
    auto stream = SampleStream::start(p, *train_seqs, recipe);
    if (!stream) return stream.status();
    stream_ = std::move(*stream);
    return Status::ok();
  }

  // Iterates until the end or a stop request; checkpoints on the way.
  core::Expected<bool> loop(const std::atomic<bool>* stop) {
    model_.module->train();
    torch::set_num_threads(c_.threads);
    window_start_ = Clock::now();
    run_start_ = Clock::now();
    while (it_ < c_.iterations) {
      if (stop && stop->load()) {
        ORFIELD_RETURN_IF_ERROR(checkpoint());
        say("stopped at iteration " + std::to_string(it_) + "; go on with --resume");
        return false;
      }
      ORFIELD_RETURN_IF_ERROR(step());
      if (it_ % c_.log_every == 0 || it_ == c_.iterations) ORFIELD_RETURN_IF_ERROR(logWindow());
      if (it_ % c_.checkpoint_every == 0) ORFIELD_RETURN_IF_ERROR(checkpoint());
    }
    ORFIELD_RETURN_IF_ERROR(checkpoint());
    return true;
  }

  core::Expected<TrainSummary> finish(const std::string& command_line, bool finished) {
    TrainSummary s;
    s.iteration = it_;
    s.finished = finished;
    long params = 0;
    for (const auto& p : model_.module->parameters()) params += p.numel();
    s.card = makeCard(c_, params);
    TrainingRecord& t = s.card.training;
    t.iterations = it_;
    t.samples = samples_;
    t.final_train_loss = last_loss_;
    t.final_val_loss = last_val_ >= 0 ? last_val_ : validationLoss(model_, validation_, c_.network);
    const bool use_best = c_.keep_best && best_it_ > 0 && std::filesystem::exists(f_.best);
    if (use_best) {
      t.final_val_loss = best_val_;
      t.selected_iteration = best_it_;
    }
    t.identity_val_loss = identity_val_;
    t.wall_s = wall();
    t.samples_per_s = t.wall_s > 0 ? static_cast<double>(samples_) / t.wall_s : 0.0;
    t.command = command_line;
    if (finished) {
      if (use_best) {
        std::error_code ec;
        std::filesystem::copy_file(f_.best, f_.model,
                                   std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) return core::ioError("cannot write " + f_.model.string() + ": " + ec.message());
      } else {
        ORFIELD_RETURN_IF_ERROR(saveWeights(*model_.module, f_.model));
      }
      ORFIELD_RETURN_IF_ERROR(s.card.write(ModelCard::cardPathFor(f_.model)));
      s.model = f_.model;
    }
    return s;
  }

 private:
  Status step() {
    const auto t0 = Clock::now();
    std::vector<observe::SampleTensors> samples;
    for (int i = 0; i < c_.batch_size; ++i) {
      auto s = stream_->next();
      if (!s) return s.status();
      samples.push_back(std::move(*s));
    }
    wait_s_ += secondsSince(t0);
    Batch b = toBatch(samples, c_.network);
    if (loss_weight_.defined()) b.mask = b.mask * loss_weight_;
    lr_ = setPolyLr(*opt_, c_, it_);
    opt_->zero_grad();
    const torch::Tensor loss = taskLoss(model_.forward(b.input), b, c_.network);
    if (!std::isfinite(loss.item<double>())) {
      return core::internalError("the loss is not finite at iteration " + std::to_string(it_));
    }
    loss.backward();
    torch::nn::utils::clip_grad_norm_(model_.module->parameters(), c_.grad_clip);
    opt_->step();
    window_loss_ += loss.item<double>();
    ++window_steps_;
    ++it_;
    samples_ += c_.batch_size;
    return Status::ok();
  }

  Status logWindow() {
    const double span = secondsSince(window_start_);
    TrainProgress p;
    p.iteration = it_;
    p.iterations = c_.iterations;
    p.loss = window_steps_ ? window_loss_ / window_steps_ : 0.0;
    p.samples_per_s = span > 0 ? window_steps_ * c_.batch_size / span : 0.0;
    p.data_wait_share = span > 0 ? wait_s_ / span : 0.0;
    p.eta_s = p.samples_per_s > 0
                  ? static_cast<double>(c_.iterations - it_) * c_.batch_size / p.samples_per_s
                  : 0.0;
    last_loss_ = p.loss;
    nlohmann::json r{{"iteration", it_},
                     {"loss", p.loss},
                     {"lr", lr_},
                     {"samples_per_s", p.samples_per_s},
                     {"data_wait_share", p.data_wait_share},
                     {"wall_s", wall()}};
    if (it_ % c_.validate_every == 0 || it_ == c_.iterations) {
      last_val_ = validationLoss(model_, validation_, c_.network);
      r["val_loss"] = last_val_;
      if (c_.keep_best && (best_val_ < 0 || last_val_ < best_val_)) {
        ORFIELD_RETURN_IF_ERROR(saveWeights(*model_.module, f_.best));
        best_val_ = last_val_;
        best_it_ = it_;
        r["best"] = true;
      }
    }
    p.val_loss = last_val_;
    log_.push_back(r);
    {
      std::ofstream out(f_.log, std::ios::app);
      out << r.dump() << "\n";
      if (!out) return core::ioError("cannot append to " + f_.log.string());
    }
    if (progress_) progress_(p);
    window_loss_ = 0.0;
    window_steps_ = 0;
    wait_s_ = 0.0;
    window_start_ = Clock::now();
    return Status::ok();
  }

  Status checkpoint() {
    ORFIELD_RETURN_IF_ERROR(
        saveCheckpoint(f_.checkpoint, *model_.module, *opt_, it_, samples_, wall()));
    return writeLossCurve(log_, f_.curve, c_.name);
  }

  void say(const std::string& line) {
    if (!progress_) return;
    TrainProgress p;
    p.iteration = it_;
    p.iterations = c_.iterations;
    p.message = line;
    progress_(p);
  }

  double wall() const { return wall_before_ + secondsSince(run_start_); }

  const TrainConfig& c_;
  const RunFiles& f_;
  const std::function<void(const TrainProgress&)>& progress_;
  net::Network model_;
  std::unique_ptr<torch::optim::AdamW> opt_;
  std::unique_ptr<SampleStream> stream_;
  std::vector<Batch> validation_;
  std::vector<nlohmann::json> log_;
  long it_ = 0, samples_ = 0;
  double identity_val_ = 0.0, lr_ = 0.0;  // lr_: the backbone's, last step
  torch::Tensor loss_weight_;  // [1, 1, H, W] egoLossWeights; undefined: every cell alike
  double wall_before_ = 0.0, window_loss_ = 0.0, wait_s_ = 0.0, last_loss_ = 0.0, last_val_ = -1;
  double best_val_ = -1;  // run.keep_best: the lowest validation loss so far, at best_it_
  long best_it_ = 0;
  int window_steps_ = 0;
  Clock::time_point window_start_ = Clock::now(), run_start_ = Clock::now();
};

}  // namespace

core::Expected<TrainSummary> train(const TrainConfig& c, const std::filesystem::path& out,
                                   bool resume, const std::string& command_line,
                                   const std::function<void(const TrainProgress&)>& progress,
                                   const std::atomic<bool>* stop) {
  ORFIELD_RETURN_IF_ERROR(c.validate());
  const RunFiles files(out);
  ORFIELD_RETURN_IF_ERROR(prepareFolder(c, files, resume));
  torch::manual_seed(c.seed);
  at::globalContext().setFlushDenormal(true);  // tiny gradients must not fall to the slow path
  Run run(c, files, progress);
  ORFIELD_RETURN_IF_ERROR(run.begin(resume));
  ORFIELD_RETURN_IF_ERROR(run.prepareData(c.town_cache.empty() ? out / "towns" : c.town_cache));
  auto finished = run.loop(stop);
  if (!finished) return finished.status();
  return run.finish(command_line, *finished);
}

std::vector<double> overfit(const NetworkSpec& spec,
                            const std::vector<observe::SampleTensors>& samples, int steps,
                            double lr, std::uint64_t seed) {
  torch::manual_seed(seed);
  net::Network model = net::makeTrainable(spec);
  TrainConfig c;
  c.lr = lr;
  c.head_lr = lr;
  auto opt = makeOptimiser(model, c);
  const Batch b = toBatch(samples, spec);
  std::vector<double> losses;
  model.module->train();
  for (int i = 0; i < steps; ++i) {
    opt->zero_grad();
    const torch::Tensor loss = taskLoss(model.forward(b.input), b, spec);
    losses.push_back(loss.item<double>());
    loss.backward();
    torch::nn::utils::clip_grad_norm_(model.module->parameters(), c.grad_clip);
    opt->step();
  }
  return losses;
}

std::vector<float> egoLossWeights(const core::GridGeometry& geometry, double ego_weight,
                                  double ego_radius_m) {
  std::vector<float> w(geometry.cellCount(), 1.f);
  for (int r = 0; r < geometry.rows; ++r) {
    for (int c = 0; c < geometry.cols; ++c) {
      if (geometry.centreOf({r, c}).norm() <= ego_radius_m) {
        w[geometry.linearIndex({r, c})] = static_cast<float>(ego_weight);
      }
    }
  }
  return w;
}

double measureTrainingThroughput(const NetworkSpec& spec, int rows, int cols, int batch_size,
                                 int steps, int threads) {
  torch::set_num_threads(threads);
  net::Network model = net::makeTrainable(spec);
  torch::optim::AdamW opt(model.module->parameters(), torch::optim::AdamWOptions(1e-3));
  const Batch b = randomBatch(spec, rows, cols, batch_size);
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    opt.zero_grad();
    taskLoss(model.forward(b.input), b, spec).backward();
    opt.step();
  }
  return steps * batch_size / secondsSince(t0);
}

}  // namespace orfield::learn
