// prism collect: the variants scenes draw with, as a variant collection for
// `prism compile --collection`.

#include <iostream>

#include "../command_preamble.h"
#include "commands.h"
#include "prism/io/atomic_file.h"
#include "prism/tools/variant_collector.h"
#include "prism/diagnostics/json_text.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism collect [options] SCENE.scene.json... -o COLLECTION.json

Finds the (shader, pass, keywords) each scene draws with, by the renderer's own
light assignment and variant selection, without compiling or rendering, and
writes them as a variant collection (docs/COLLECTIONS.md) for
'prism compile --collection'. A SCENE of - is read from standard input and
names its files relative to the current folder.

options:
  -o, --output FILE            the collection to write (required; - for standard output)
)" PRISM_SHADER_SOURCE_USAGE PRISM_UNITY_SHADERS_USAGE R"(  --max-variants N             expand passes of up to N variants (default 65536); compiling
                               from the collection needs no such limit
  --json                       print the collection on stdout as well
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

const CommandSpec kCommand{
    "collect",
    kUsage,
    {{"max-variants", true}, {"json"}},
    OutputOption::Required,
    /*missingOutput=*/"no output file: give -o COLLECTION.json",
    /*minPositional=*/1,
    /*maxPositional=*/kAnyCount,
    /*badPositionalCount=*/"no scene files",
    /*shaderSources=*/true,
    /*unityShaders=*/true};

}  // namespace

int runCollectCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  const std::string& output = *command.output;

  CompileOptions options;
  if (const std::optional<int> exit = readMaxVariants(command, options.expansion.maxVariants)) return *exit;
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, options)) return *exit;
  DiagnosticList diagnostics;
  std::vector<scene::Scene> scenes;
  const std::optional<std::string> unity = unityShadersFolder(command);
  // A scene from standard input (-) resolves its relative paths against the current folder, as in render.
  for (const std::string& path : parsed.positional)
    if (const std::optional<std::string> text = readInput(path, diagnostics))
      if (auto scene = scene::parseScene(*text, inputName(path), diagnostics, {unity.value_or("")}))
        scenes.push_back(std::move(*scene));
  std::optional<VariantCollection> collection;
  if (!diagnostics.hasErrors()) collection = tools::collectSceneVariants(scenes, options, diagnostics, unity);
  const std::string text = collection ? jsonText(collectionJson(*collection), 2) + "\n" : "";
  if (collection && !diagnostics.hasErrors()) writeOutput(output, text, diagnostics);
  command.report(diagnostics);
  if (!collection || command.failed(diagnostics)) return kExitInputErrors;

  if (command.outputIsStdout()) return kExitSuccess;  // the collection was the output
  if (parsed.has("json")) {
    std::cout << text;
    return kExitSuccess;
  }
  for (const CollectedShader& shader : collection->shaders) {
    std::cout << shader.name << " (" << shader.source << ")\n";
    for (const CollectedVariant& v : shader.variants)
      std::cout << "  pass " << v.pass << " " << (v.lightMode.empty() ? "-" : v.lightMode) << ": "
                << variants::describeKeywordNames(v.keywords) << "\n";
  }
  std::cout << counted(collection->variantCount(), "variant") << " of " << counted(collection->shaders.size(), "shader")
            << " for " << counted(scenes.size(), "scene") << " -> " << output << "\n";
  return kExitSuccess;
}

}  // namespace prism::cli
