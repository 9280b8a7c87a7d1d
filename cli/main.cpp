// prism: the command-line front end. Each subcommand lives in cli/commands/.

#include <iostream>
#include <string>
#include <vector>

#include "commands/commands.h"

namespace {

const char* const kUsage = R"(usage: prism <command> [options]

commands:
  variants   show the passes of ShaderLab files and the keyword variants of each
  compile    compile every variant to SPIR-V with reflection and a manifest
  reflect    show the reflection of a manifest's blobs or of a .spv file
  render     render a scene on Vulkan to a PNG, with frame statistics
  embed      write compiled shaders as C++ source, to load them from memory
  collect    list the variants scenes draw with, for compile --collection
  validate   render every variant against the CPU reference and compare

Run 'prism <command> --help' for the options of a command.
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace prism::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "-h" || command == "--help" || command == "help") {
    std::cout << kUsage;
    return kExitSuccess;
  }
  if (command == "--version") {
    std::cout << "prism " << PRISM_VERSION << '\n';
    return kExitSuccess;
  }
  if (command == "variants") return runVariantsCommand(args);
  if (command == "compile") return runCompileCommand(args);
  if (command == "reflect") return runReflectCommand(args);
  if (command == "render") return runRenderCommand(args);
  if (command == "embed") return runEmbedCommand(args);
  if (command == "collect") return runCollectCommand(args);
  if (command == "validate") return runValidateCommand(args);
  std::cerr << "prism: unknown command '" << command << "'\n" << kUsage;
  return kExitUsage;
}
