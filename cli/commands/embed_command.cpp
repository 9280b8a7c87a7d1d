// prism embed: compiled shaders as C++ source, so a program carries them in
// its binary and the runtime loads them from memory.

#include <iostream>

#include "../command_line.h"
#include "../diagnostics_output.h"
#include "commands.h"
#include "prism/io/atomic_file.h"
#include "prism/tools/embedded_source.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism embed [options] MANIFEST... -o OUT.cpp --function NAME

Writes a C++ source holding each manifest written by prism compile and every
blob it names as constant byte arrays, and a function NAME returning them as
prism::runtime::EmbeddedShaders (prism/runtime/embedded_shaders.h). Pass the
result to prism::runtime::RendererOptions::shaders.embedded, or load one with
loadEmbeddedShader (prism/runtime/shader_library.h).

options:
  -o, --output FILE            the C++ source to write (required)
  --header FILE                also write a header declaring the function
  --function NAME              the function's name, may be qualified: my::shaders (required)
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

}  // namespace

int runEmbedCommand(const std::vector<std::string>& args) {
  std::string error;
  const auto parsed = parseArguments(args,
                                     {{"o", true}, {"output", true}, {"header", true}, {"function", true},
                                      {"diagnostics-format", true}, {"help"}, {"h"}},
                                     error);
  auto usage = [](const std::string& message) { return usageError("embed", message); };
  if (!parsed) return usage(error);
  if (parsed->has("help") || parsed->has("h")) {
    std::cout << kUsage;
    return kExitSuccess;
  }
  if (parsed->positional.empty()) return usage("no manifests given");
  const auto output = parsed->value("o") ? parsed->value("o") : parsed->value("output");
  if (!output) return usage("no output file: give -o OUT.cpp");
  const auto function = parsed->value("function");
  if (!function) return usage("no function name: give --function NAME");
  if (!tools::isQualifiedCppName(*function))
    return usage("--function needs a C++ name such as my::shaders, got '" + *function + "'");
  DiagnosticsFormat format = DiagnosticsFormat::Text;
  if (auto text = parsed->value("diagnostics-format"))
    if (!parseDiagnosticsFormat(*text, format)) return usage("--diagnostics-format is text or json, got '" + *text + "'");

  DiagnosticList diagnostics;
  std::vector<tools::ShaderToEmbed> shaders;
  for (const std::string& manifest : parsed->positional)
    if (auto shader = tools::readShaderToEmbed(manifest, diagnostics)) shaders.push_back(std::move(*shader));
  if (!diagnostics.hasErrors()) {
    const tools::EmbeddedSource generated = tools::generateEmbeddedSource(shaders, *function);
    std::string why;
    if (const auto header = parsed->value("header"); header && !writeFileAtomically(*header, generated.header, why))
      diagnostics.error({*header, 0, 0}, why);
    else if (!writeFileAtomically(*output, generated.source, why))
      diagnostics.error({*output, 0, 0}, why);
  }
  writeDiagnostics(std::cerr, diagnostics, format);
  return diagnostics.hasErrors() ? kExitInputErrors : kExitSuccess;
}

}  // namespace prism::cli
