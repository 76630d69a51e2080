// catchopt: time- and energy-optimal motion along a path.
#include <algorithm>
#include <exception>
#include <iostream>

#include "catchopt/core/error.hpp"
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

int main(int argc, char** argv) {
  CLI::App app{"catchopt: time- and energy-optimal motion along a path (ball catching with an ABB IRB 120)"};
  app.require_subcommand(1);
  for (const auto& command : catchopt::cli::registeredCommands()) command.setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "catchopt: error: " << error.what() << " (see --help)\n";
    return 2;
  } catch (const catchopt::InputError& error) {
    std::cerr << "catchopt: error: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "catchopt: internal error: " << error.what() << "\n";
    return 3;
  }
  return 0;
}
