#pragma once
// Subcommand registration for the catchopt program.
//
// Each command_<name>.cpp defines a setup function that adds its subcommand
// (options and callback) to the app, and registers it with a static
// CommandRegistrar. Callbacks report bad input by throwing InputError; main()
// prints it as one line and exits with status 2.

#include <CLI/CLI.hpp>
#include <vector>

namespace catchopt::cli {

using CommandSetup = void (*)(CLI::App& app);

struct CommandRegistration {
  int order;  ///< position in --help
  CommandSetup setup;
};

/// Every registered command, sorted by order.
std::vector<CommandRegistration> registeredCommands();

struct CommandRegistrar {
  CommandRegistrar(int order, CommandSetup setup);
};

}  // namespace catchopt::cli
