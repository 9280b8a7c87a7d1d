// prism embed: compiled shaders as C++ source, so a program carries them in
// its binary and the runtime loads them from memory.

#include <iostream>

#include "../command_preamble.h"
#include "commands.h"
#include "prism/io/atomic_file.h"
#include "prism/tools/embedded_source.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism embed [options] MANIFEST... -o OUT.cpp [--header OUT.h] --function NAME
       prism embed [options] MANIFEST... --header OUT.h --function NAME

Writes a C++ source holding each manifest written by prism compile and every
blob it names as constant byte arrays, and a function NAME returning them as
prism::runtime::EmbeddedShaders (prism/runtime/embedded_shaders.h). Pass the
result to prism::runtime::RendererOptions::shaders.embedded, or load one with
loadEmbeddedShader (prism/runtime/shader_library.h).

options:
  -o, --output FILE            the C++ source to write (- for standard output)
  --header FILE                write a header declaring the function (left alone when it
                               already holds the same text; - for standard output); at least
                               one of -o and --header
  --function NAME              the function's name, may be qualified: my::shaders (required)
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

const CommandSpec kCommand{
    "embed",
    kUsage,
    {{"header", true}, {"function", true}},
    OutputOption::Optional,
    /*missingOutput=*/"",
    /*minPositional=*/1,
    /*maxPositional=*/kAnyCount,
    /*badPositionalCount=*/"no manifests given",
    /*shaderSources=*/false,
    /*unityShaders=*/false,
    /*noStandardOutput=*/"",
    /*noStandardInput=*/"embed reads each manifest's blobs from the manifest's folder"};

}  // namespace

int runEmbedCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  const auto header = parsed.value("header");
  if (!command.output && !header) return command.usageError("no output file: give -o OUT.cpp, --header OUT.h or both");
  if (header && *header == "-" && command.outputIsStdout())
    return command.usageError("-o - and --header - cannot both be standard output");
  const auto function = parsed.value("function");
  if (!function) return command.usageError("no function name: give --function NAME");
  if (!tools::isQualifiedCppName(*function))
    return command.usageError("--function needs a C++ name such as my::shaders, got '" + *function + "'");

  DiagnosticList diagnostics;
  std::vector<tools::ShaderToEmbed> shaders;
  for (const std::string& manifest : parsed.positional)
    if (auto shader = tools::readShaderToEmbed(manifest, diagnostics)) shaders.push_back(std::move(*shader));
  if (!diagnostics.hasErrors()) {
    const tools::EmbeddedSource generated = tools::generateEmbeddedSource(shaders, *function);
    // An unchanged header keeps its time, so the C++ that includes it is not recompiled.
    const bool headerWritten = !header || (*header == "-" ? writeOutput(*header, generated.header, diagnostics)
                                                          : writeFileAtomicallyIfChanged(*header, generated.header,
                                                                                         {*header, 0, 0}, diagnostics));
    if (headerWritten && command.output)
      writeOutput(*command.output, generated.source, diagnostics);
  }
  command.report(diagnostics);
  return diagnostics.hasErrors() ? kExitInputErrors : kExitSuccess;
}

}  // namespace prism::cli
