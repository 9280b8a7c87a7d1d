// prism variants: how many variants each pass of each shader makes.

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "../command_preamble.h"
#include "../variants_report.h"
#include "commands.h"
#include "prism/compiler/shaderlab/parser.h"
#include "prism/compiler/surface/surface_passes.h"
#include "prism/io/read_file.h"
#include "prism/tools/variant_collector.h"
#include "prism/diagnostics/json_text.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism variants [options] FILE...

Shows the passes of each ShaderLab file and the keyword variants each pass
makes, in the format of Unity's "Compile and show code" variant overview.
A FILE of - is the shader on standard input (<stdin> in messages).

options:
  --json                       print a JSON report instead of text
  --max-variants N             refuse a pass with more than N variants (default 65536)
  --list-limit N               list at most N variants per pass in JSON (default 4096)
  --scene FILE                 list the variants this scene draws with (repeatable): the
                               snippet's "N keyword variants used in scene:" section
  --shortcuts FILE             add keyword shortcuts from FILE (repeatable; format in docs/KEYWORDS.md)
)" PRISM_SHADER_SOURCE_USAGE R"(  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

const CommandSpec kCommand{
    "variants",
    kUsage,
    {{"json"}, {"max-variants", true}, {"list-limit", true}, {"shortcuts", true, true}, {"scene", true, true}},
    OutputOption::None,
    /*missingOutput=*/"",
    /*minPositional=*/1,
    /*maxPositional=*/kAnyCount,
    /*badPositionalCount=*/"no input files",
    /*shaderSources=*/true};

}  // namespace

int runVariantsCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;

  variants::ExpansionOptions expansion;
  if (const std::optional<int> exit = readMaxVariants(command, expansion.maxVariants)) return *exit;
  size_t listLimit = 4096;
  if (auto text = parsed.value("list-limit")) {
    auto n = parseCount(*text);
    if (!n) return command.usageError("--list-limit needs a whole number, got '" + *text + "'");
    listLimit = static_cast<size_t>(*n);
  }
  const bool json = parsed.has("json");

  DiagnosticList setup;
  CompileOptions options;
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, options)) return *exit;
  // The Unity version's shortcuts, then the user's over them.
  variants::ShortcutTable shortcuts = unityProfileOf(options).shortcuts;
  for (const std::string& path : parsed.values("shortcuts")) {
    if (const std::optional<std::string> text = readSourceFile(path, setup)) shortcuts.load(*text, path, setup);
  }
  options.expansion = expansion;
  options.shortcuts = &shortcuts;
  SourceFileCache files;
  // -D/-U and the profile decide which pragmas inside #if count, as when compiling.
  const std::vector<std::pair<std::string, std::string>> macros = pragmaMacros(options);
  const IncludeContext includes{options.includes, files, true, &macros};

  // The scenes' variants, by the renderer's own selection.
  std::optional<VariantCollection> sceneUse;
  if (parsed.has("scene")) {
    std::vector<scene::Scene> scenes;
    for (const std::string& path : parsed.values("scene"))
      if (auto scene = scene::loadScene(path, setup)) scenes.push_back(std::move(*scene));
    if (!setup.hasErrors()) sceneUse = tools::collectSceneVariants(scenes, options, setup);
  }
  if (!setup.empty()) command.report(setup);
  if (setup.hasErrors()) return kExitInputErrors;

  std::vector<ShaderReport> reports;
  bool anyErrors = false;
  for (const std::string& path : parsed.positional) {
    ShaderReport& report = reports.emplace_back();
    report.file = path;
    // "-" is the shader on standard input; its #includes are found from the current folder.
    std::optional<shaderlab::Shader> shader;
    if (path == "-") {
      report.file = inputName(path);
      if (const std::optional<std::string> text = readInput(path, report.diagnostics))
        shader = shaderlab::parseShaderLab(*text, report.file, report.diagnostics);
    } else {
      shader = shaderlab::parseShaderLabFile(path, report.diagnostics);
    }
    if (shader) {
      report.shader = std::make_unique<shaderlab::Shader>(std::move(*shader));
      surface::generateSurfacePasses(*report.shader, options.includes, files, report.diagnostics);
      report.passes = expandShaderVariants(*report.shader, shortcuts, expansion, report.diagnostics, &includes);
      report.scenesGiven = sceneUse.has_value();
      if (sceneUse) report.sceneUse = sceneUse->find(report.shader->name);
    }
    report.diagnostics.sortByLocation();
    anyErrors = anyErrors || command.failed(report.diagnostics);
  }

  if (json) {
    // One shape for one file and for many.
    nlohmann::ordered_json out = jsonOutput();
    out["shaders"] = nlohmann::ordered_json::array();
    for (const ShaderReport& report : reports) out["shaders"].push_back(variantsJson(report, listLimit));
    std::cout << jsonText(out, 2) << '\n';
    return anyErrors ? kExitInputErrors : kExitSuccess;
  }

  for (size_t i = 0; i < reports.size(); ++i) {
    const ShaderReport& report = reports[i];
    command.report(report.diagnostics);
    // A report from a file with errors would be guesswork: show the errors only.
    if (report.diagnostics.hasErrors() || !report.shader) continue;
    if (reports.size() > 1) std::cout << (i > 0 ? "\n" : "") << "// Shader \"" << report.shader->name << "\" (" << report.file << ")\n";
    std::cout << formatVariantsText(report);
  }
  return anyErrors ? kExitInputErrors : kExitSuccess;
}

}  // namespace prism::cli
