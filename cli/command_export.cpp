// catchopt export DIR [--format csv|json] [--out FILE] [--where KEY=VALUE ...] [--profiles]
// The current cells of DIR/results.sqlite (opened read-only), ordered by
// cell index, as typed CSV or JSON; --where keeps the cells whose swept
// parameter KEY equals VALUE (bound as SQL parameters). --profiles writes
// the cells' stored arrays (store: profiles / trajectory) instead of their
// figures, numbers with 17 significant digits (exact).
#include <filesystem>
#include <iostream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/experiments/result_store.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct ExportArguments {
  std::string dir;
  std::string format = "csv";
  std::string out;
  std::vector<std::string> where;
  bool profiles = false;
};

void runExport(const ExportArguments& args) {
  if (args.format != "csv" && args.format != "json") {
    throw InputError("--format: expected csv or json, got '" + args.format + "'");
  }
  std::vector<experiments::ParameterFilter> filters;
  for (const auto& item : args.where) {
    const auto equals = item.find('=');
    if (equals == std::string::npos || equals == 0) throw InputError("--where: expected KEY=VALUE, got '" + item + "'");
    filters.push_back({item.substr(0, equals), item.substr(equals + 1)});
  }
  const std::string path = (std::filesystem::path(args.dir) / "results.sqlite").string();
  if (!std::filesystem::exists(path)) throw InputError(path + ": no results database there");
  const experiments::ResultStore store(path, experiments::StoreMode::kReadOnly);
  const auto records = store.select(filters);
  std::string text;
  if (args.profiles) {
    text = args.format == "csv" ? experiments::profilesCsv(store, records) : experiments::profilesJson(store, records);
  } else {
    text = args.format == "csv" ? experiments::recordsCsv(records) : experiments::recordsJson(records);
  }
  if (args.out.empty()) {
    std::cout << text;
    return;
  }
  writeFileAtomically(args.out, text);
  std::cerr << args.out << ": " << records.size() << " cells\n";
}

void setupExport(CLI::App& app) {
  auto [command, args] = addCommand(app, "export", "Write a sweep's stored cells as CSV or JSON", &runExport);
  command->add_option("dir", args->dir, "Result folder (with results.sqlite)")->required()->check(CLI::ExistingDirectory);
  command->add_option("--format", args->format, "csv or json")->capture_default_str();
  command->add_option("--out", args->out, "File to write (default: standard output)");
  command->add_option("--where", args->where, "Keep cells with parameter KEY equal to VALUE (KEY=VALUE, repeatable)");
  command->add_flag("--profiles", args->profiles,
                    "Write the stored arrays (s, b, a, tau, trajectory.*; sweep store: profiles) instead of the figures");
}

const CommandRegistrar registrar(85, &setupExport);

}  // namespace
}  // namespace catchopt::cli
