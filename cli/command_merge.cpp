// catchopt merge SRC_DIR... --out DEST_DIR: joins the result databases of a
// sharded sweep (each SRC_DIR/results.sqlite) into DEST_DIR/results.sqlite.
#include <filesystem>
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct MergeArguments {
  std::vector<std::string> sources;
  std::string out;
};

void runMerge(const MergeArguments& args) {
  makeOutputFolder(args.out);
  experiments::ResultStore merged((std::filesystem::path(args.out) / "results.sqlite").string());
  for (const auto& source : args.sources) {
    const auto path = std::filesystem::path(source) / "results.sqlite";
    if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no results database there");
    const long long added = merged.mergeFrom(path.string());
    std::cout << source << ": " << added << " cells added\n";
  }
  std::cout << args.out << "/results.sqlite: " << merged.count() << " cells\n";
}

void setupMerge(CLI::App& app) {
  auto [command, args] = addCommand(app, "merge", "Join the result databases of sweep shards", &runMerge);
  command->add_option("sources", args->sources, "Result folders of the shards (each with results.sqlite)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--out", args->out, "Folder of the merged database")->required();
}

const CommandRegistrar registrar(80, &setupMerge);

}  // namespace
}  // namespace catchopt::cli
