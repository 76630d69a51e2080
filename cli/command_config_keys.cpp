// catchopt config-keys [--markdown]
// Every key of the configuration schema (experiments/config.hpp): key path,
// type, default, unit and meaning, from the readers' own ConfigKey rows.
// --markdown prints the reference table of docs/experiments.md.
#include <iostream>

#include "catchopt/experiments/config.hpp"
#include "command.hpp"
#include "command_support.hpp"

namespace catchopt::cli {
namespace {

struct ConfigKeysArguments {
  bool markdown = false;
};

void runConfigKeys(const ConfigKeysArguments& args) {
  if (args.markdown) {
    std::cout << experiments::configKeysMarkdown();
    return;
  }
  for (const experiments::ConfigKey& key : experiments::allConfigKeys()) {
    std::cout << key.path << "  (" << key.type << ", default " << key.default_value
              << (key.unit.empty() ? "" : ", " + key.unit) << ")\n    " << key.meaning << "\n";
  }
}

void setupConfigKeys(CLI::App& app) {
  auto [command, args] =
      addCommand(app, "config-keys", "Every key of the configuration files: type, default, unit, meaning", &runConfigKeys);
  command->add_flag("--markdown", args->markdown, "Print the reference table of docs/experiments.md");
}

const CommandRegistrar registrar(90, &setupConfigKeys);

}  // namespace
}  // namespace catchopt::cli
