// catchopt merge SRC_DIR... --out DEST_DIR [--allow-missing]: joins the
// result databases of a sharded sweep (each SRC_DIR/results.sqlite, opened
// read-only) into DEST_DIR/results.sqlite and DEST_DIR/results.csv
// (sweep_merge.hpp).
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/sweep_merge.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct MergeArguments {
  std::vector<std::string> sources;
  std::string out;
  bool allow_missing = false;
};

void runMerge(const MergeArguments& args) {
  makeOutputFolder(args.out);  // an --out that cannot be a folder is refused before any source is read
  const auto summary = experiments::mergeShards(args.sources, args.out, args.allow_missing);
  for (std::size_t k = 0; k < args.sources.size(); ++k) {
    std::cout << args.sources[k] << ": " << summary.added[k] << " cells\n";
  }
  if (!summary.missing.empty()) {
    std::string names;
    for (const auto& shard : summary.missing) names += (names.empty() ? "" : ", ") + shard;
    std::cerr << "catchopt: warning: merged without shards " << names << "\n";
  }
  std::cout << summary.database << ": " << summary.cells << " cells\n" << summary.csv << "\n";
}

void setupMerge(CLI::App& app) {
  auto [command, args] = addCommand(app, "merge", "Join the result databases of sweep shards", &runMerge);
  command->add_option("sources", args->sources, "Result folders of the shards (each with results.sqlite)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--out", args->out, "Folder of the merged database and results.csv")->required();
  command->add_flag("--allow-missing", args->allow_missing, "Merge a subset of the shards (warns naming the rest)");
}

const CommandRegistrar registrar(80, &setupMerge);

}  // namespace
}  // namespace catchopt::cli
