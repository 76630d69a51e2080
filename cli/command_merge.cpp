// catchopt merge SRC_DIR... --out DEST_DIR [--allow-missing] [--fail-if-incomplete]:
// joins the result databases of a sharded sweep (each SRC_DIR/results.sqlite,
// opened read-only) into DEST_DIR/results.sqlite and DEST_DIR/results.csv
// (sweep_merge.hpp). Missing and incomplete shards are named on stderr;
// --fail-if-incomplete then exits 1 after writing the merge (the Slurm merge
// job, which runs afterany, is then marked failed, its log naming them).
#include <cstdlib>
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
  bool fail_if_incomplete = false;
};

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

void runMerge(const MergeArguments& args) {
  makeOutputFolder(args.out);  // an --out that cannot be a folder is refused before any source is read
  const auto summary = experiments::mergeShards(args.sources, args.out, args.allow_missing);
  for (std::size_t k = 0; k < args.sources.size(); ++k) {
    std::cout << args.sources[k] << ": " << summary.added[k] << " cells\n";
  }
  if (!summary.missing.empty()) std::cerr << "catchopt: warning: merged without shards " << joined(summary.missing) << "\n";
  if (!summary.incomplete.empty()) {
    std::cerr << "catchopt: warning: incomplete shards " << joined(summary.incomplete)
              << " (re-run them: they resume)\n";
  }
  std::cout << summary.database << ": " << summary.cells << " cells\n" << summary.csv << "\n";
  if (args.fail_if_incomplete && !(summary.missing.empty() && summary.incomplete.empty())) {
    std::cout.flush();
    std::exit(1);
  }
}

void setupMerge(CLI::App& app) {
  auto [command, args] = addCommand(app, "merge", "Join the result databases of sweep shards", &runMerge);
  command->add_option("sources", args->sources, "Result folders of the shards (each with results.sqlite)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--out", args->out, "Folder of the merged database and results.csv")->required();
  command->add_flag("--allow-missing", args->allow_missing, "Merge a subset of the shards (warns naming the rest)");
  command->add_flag("--fail-if-incomplete", args->fail_if_incomplete,
                    "Exit 1 after merging if a shard was missing or lacks cells (the merge is still written)");
}

const CommandRegistrar registrar(80, &setupMerge);

}  // namespace
}  // namespace catchopt::cli
