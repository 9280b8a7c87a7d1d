// prism generate: the ShaderLab a surface shader stands for, as Unity's "Show generated code" shows it.

#include <iostream>

#include "../command_preamble.h"
#include "commands.h"
#include "prism/compiler/shaderlab/parser.h"
#include "prism/compiler/surface/surface_passes.h"
#include "prism/io/read_file.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism generate [options] FILE

Prints FILE with each surface shader program (a CGPROGRAM block holding
'#pragma surface') replaced by the passes Prism generates for it: ForwardBase,
ForwardAdd and, with addshadow, ShadowCaster (docs/SURFACE_SHADERS.md). The
output is ShaderLab that 'prism compile' reads as it is. A FILE of - is the
shader on standard input (<stdin> in messages; its includes are found from the
current folder).

options:
)" PRISM_SHADER_SOURCE_USAGE R"(  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

const CommandSpec kCommand{"generate",
                           kUsage,
                           {},
                           OutputOption::None,
                           /*missingOutput=*/"",
                           /*minPositional=*/1,
                           /*maxPositional=*/1,
                           /*badPositionalCount=*/"expected one input file",
                           /*shaderSources=*/true};

}  // namespace

int runGenerateCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  CompileOptions options;
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, options)) return *exit;

  const std::string& argument = command.parsed.positional[0];
  const std::string path = inputName(argument);
  DiagnosticList diagnostics;
  SourceFileCache files;
  std::string generated;
  std::shared_ptr<const std::string> text;
  if (argument == "-") {
    if (std::optional<std::string> input = readInput(argument, diagnostics))
      text = std::make_shared<const std::string>(std::move(*input));
  } else {
    text = files.read(path);
  }
  if (text) {
    if (std::optional<shaderlab::Shader> shader = shaderlab::parseShaderLab(*text, path, diagnostics)) {
      if (!diagnostics.hasErrors()) {
        const std::vector<surface::GeneratedText> passes =
            surface::generateSurfacePasses(*shader, options.includes, files, diagnostics);
        generated = surface::withGeneratedPasses(*text, passes);
      }
    }
  } else if (argument != "-") {
    const std::string why = files.whyUnreadable(path);
    diagnostics.error({path, 0, 0}, why.empty() ? "cannot open file" : why);
  }
  diagnostics.sortByLocation();
  command.report(diagnostics);
  if (command.failed(diagnostics)) return kExitInputErrors;
  std::cout << generated;
  std::cout.flush();
  return std::cout ? kExitSuccess : kExitInputErrors;
}

}  // namespace prism::cli
