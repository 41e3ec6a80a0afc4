// `orfield merge`: joins the run folders of `orfield ablate --shard I/N` or `orfield drive
// --shard I/N` into one (pipeline::mergeRuns, the one merge).
#include <iostream>

#include "command.hpp"
#include "orfield/pipeline/runners/merge.hpp"

namespace orfield::cli {
namespace {

void setup(CLI::App& app, GlobalOptions& options) {
  auto* cmd = app.add_subcommand("merge", "Merge ablation or drive run folders (shards) into one");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("DIR", *dirs, "Run folders of one ablation or drive run")
      ->required()
      ->expected(1, -1);
  cmd->add_option("--out", *out, "Merged run folder (created)")->required();
  cmd->footer(
      "Examples:\n"
      "  for i in 0 1 2 3; do orfield ablate CONFIG --out runs/s$i --shard $i/4; done\n"
      "  orfield merge runs/s0 runs/s1 runs/s2 runs/s3 --out runs/all\n"
      "The merged rows equal those of the same run in one piece (times aside).");
  cmd->callback([&options, dirs, out] {
    auto logger = makeCliLogger(options);
    std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) {
      std::cerr << *out << ": cannot create: " << ec.message() << "\n";
      throw Exit{1};
    }
    auto summary = pipeline::mergeRuns(paths, *out, logger);
    if (!summary) {
      std::cerr << summary.status().message() << "\n";
      throw Exit{1};
    }
    if (summary->drives) {
      std::cout << "merged " << summary->folders << " drive folders: " << summary->rows
                << " drives into " << *out << "\n";
      return;
    }
    std::cout << "merged " << summary->folders << " folders: " << summary->rows << " rows ("
              << summary->duplicates << " duplicates dropped) into " << *out << "\n";
  });
}

}  // namespace
ORFIELD_CLI_COMMAND("merge", setup);
}  // namespace orfield::cli
