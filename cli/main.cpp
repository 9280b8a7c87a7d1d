// prism: the command-line front end. Each subcommand lives in cli/commands/;
// what they share (help, output, diagnostics format, usage errors) in
// cli/command_preamble.h.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands/commands.h"

namespace {

std::string usage() {
  std::string text = "usage: prism <command> [options]\n\ncommands:\n";
  for (const prism::cli::Subcommand& command : prism::cli::subcommands()) {
    std::string name = command.name;
    name.resize(11, ' ');
    text += "  " + name + command.summary + "\n";
  }
  return text + "\nRun 'prism <command> --help' for the options of a command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prism::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << usage();
    return kExitUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "-h" || command == "--help" || command == "help") {
    std::cout << usage();
    return kExitSuccess;
  }
  if (command == "--version") {
    std::cout << "prism " << PRISM_VERSION << '\n';
    return kExitSuccess;
  }
  for (const Subcommand& subcommand : subcommands()) {
    if (command != subcommand.name) continue;
    // The libraries report through diagnostics; this is the last line, so that
    // nothing a user gives can end in an abort.
    try {
      return subcommand.run(args);
    } catch (const std::exception& e) {
      std::cerr << "prism " << command << ": error: " << e.what() << '\n';
      return kExitInputErrors;
    }
  }
  std::cerr << "prism: unknown command '" << command << "'\n" << usage();
  return kExitUsage;
}
