// catchopt: time- and energy-optimal motion along a path.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/core/error.hpp"
#include "catchopt/core/message_text.hpp"
#include "command.hpp"

namespace catchopt::cli {

namespace {
std::vector<CommandRegistration>& registrations() {
  static std::vector<CommandRegistration> list;
  return list;
}
}  // namespace

CommandRegistrar::CommandRegistrar(int order, CommandSetup setup) { registrations().push_back({order, setup}); }

std::vector<CommandRegistration> registeredCommands() {
  auto list = registrations();
  std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  return list;
}

}  // namespace catchopt::cli

namespace {

// Exit statuses: 0 success (an infeasible problem or a failed solve is a
// result with its status, not an error), 2 bad input or an environment that
// refuses the work (a full disk, an unwritable folder, a cap exceeded),
// 3 an internal error only (a bug: please report it).
int inputError(const std::string& message) {
  std::cerr << "catchopt: error: " << catchopt::oneLineMessage(message) << "\n";
  return 2;
}

int runCommand(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    catchopt::flushStandardOutput();
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    return inputError(std::string(error.what()) + " (see --help)");
  } catch (const catchopt::InputError& error) {
    return inputError(error.what());
  } catch (const std::filesystem::filesystem_error& error) {
    return inputError(error.what());
  } catch (const std::bad_alloc&) {
    return inputError("out of memory (see the resource caps in docs/cli.md)");
  } catch (const std::exception& error) {
    std::cerr << "catchopt: internal error: " << catchopt::oneLineMessage(error.what()) << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"catchopt: time- and energy-optimal motion along a path (ball catching with an ABB IRB 120)"};
  app.require_subcommand(1);
  app.fallthrough();  // --allow-symlinks before or after the subcommand
  app.add_flag_callback(
      "--allow-symlinks", [] { catchopt::setSymlinkOutputAllowed(true); },
      "Allow output paths (files, folders) that are symbolic links (refused by default)");
  for (const auto& command : catchopt::cli::registeredCommands()) command.setup(app);
  return runCommand(app, argc, argv);
}
