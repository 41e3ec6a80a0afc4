// `orfield render`: panels of one frame of a recorded sequence (pipeline/reports/render_frame.hpp):
// the BEV, the free space and every configured field source, each with its title (sequence, frame,
// what), legend, direction key and scale bar.
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/eval/category.hpp"
#include "orfield/observe/observer.hpp"
#include "orfield/observe/sequence_frame.hpp"
#include "orfield/pipeline/reports/render_frame.hpp"

namespace orfield::cli {
namespace {

struct RenderOptions {
  std::string sequence;
  std::int64_t frame = 0;
  std::string config;
  std::string out = "render";
};

void setup(CLI::App& app, GlobalOptions& options) {
  auto* render =
      app.add_subcommand("render", "Write the BEV, free space and field pictures of one frame");
  auto opt = std::make_shared<RenderOptions>();
  render->add_option("--sequence", opt->sequence, "KITTI-layout sequence folder (…/sequences/NN)")
      ->required();
  render->add_option("--frame", opt->frame, "Frame index (>= 0)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& text) {
            return text.rfind('-', 0) == 0 ? "must be >= 0 (a frame index), got " + text
                                           : std::string();
          },
          "INDEX >= 0"));
  render->add_option(
      "--config", opt->config,
      "YAML with `observation:` and `fields:` (default: geometric free space and "
      "the classic sources Ne, IOr, Di, Di_full, Gr, Gr_full, FS_IOr and the learned DOr, "
      "FS_DOr with the shipped model)");
  render->add_option("--out", opt->out, "Output folder")->capture_default_str();
  render->footer(
      "Examples:\n"
      "  orfield render --sequence ../shared/data/kitti/sequences/00 --frame 0 --out /tmp/r\n"
      "  orfield render --sequence data/sim/00 --frame 40 --config my_fields.yaml\n"
      "Writes bev.png, free_space.png, full_free_space.png and field_<id>.png, each a panel\n"
      "titled \"seq NN | frame F | ...\" with its legend, direction key (forward arrow or the\n"
      "field hue wheel) and a scale bar. Without guidance_osm.txt the route is the driven\n"
      "trajectory.");
  render->callback([&options, opt] {
    auto host = makeHost(options, makeCliLogger(options));
    (void)host->scan();
    YAML::Node root;
    if (!opt->config.empty()) {
      auto loaded = config::loadYamlFile(opt->config);
      if (!loaded) {
        std::cerr << loaded.status().message() << "\n";
        throw Exit{1};
      }
      root = *loaded;
    }
    YAML::Node obs_yaml = root["observation"];
    if (!obs_yaml) obs_yaml = YAML::Load("{free_space: geometric}");
    auto params = observe::ObserverParams::fromYaml(obs_yaml);
    if (!params) {
      std::cerr << opt->config << ": " << params.status().message() << "\n";
      throw Exit{1};
    }
    auto fields =
        observe::createFieldSet(root["fields"] ? root["fields"] : observe::defaultFieldsYaml(),
                                *host, opt->config.empty() ? "(defaults)" : opt->config);
    if (!fields) {
      std::cerr << fields.status().message() << "\n";
      throw Exit{1};
    }
    auto seq = io::KittiSequence::open(opt->sequence);
    if (!seq) {
      std::cerr << seq.status().message() << "\n";
      throw Exit{1};
    }
    auto frame = observe::loadSequenceFrame(*seq, static_cast<std::size_t>(opt->frame), {});
    if (!frame) {
      std::cerr << frame.status().message() << "\n";
      throw Exit{1};
    }
    pipeline::FrameLabel label{frame->sequence, frame->index, {}};
    observe::Observer observer(*params);
    auto obs = observer.observe(std::make_shared<core::Frame>(std::move(frame.value())));
    if (!obs) {
      std::cerr << obs.status().message() << "\n";
      throw Exit{1};
    }
    label.category = eval::observationCategory(*obs);
    auto result = pipeline::renderFrame(*obs, *fields, opt->out, label);
    if (!result) {
      std::cerr << result.status().message() << "\n";
      throw Exit{1};
    }
    for (const auto& p : result->pictures) std::cout << p.string() << "\n";
    int failed = 0;
    for (const auto& f : result->fields) {
      std::cout << std::left << std::setw(10) << f.id << std::right << std::fixed
                << std::setprecision(2) << std::setw(9) << f.compute_ms << " ms  mean |v| "
                << f.mean_strength << (f.status.isOk() ? "" : "  FAILED: " + f.status.message())
                << "\n";
      failed += !f.status.isOk();
    }
    if (failed) throw Exit{kExitError};
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("render", setup);
}  // namespace orfield::cli
