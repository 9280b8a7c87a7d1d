// prism validate: every variant rendered on the GPU against the CPU reference.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <thread>

#include "../command_preamble.h"
#include "../progress_line.h"
#include "../variants_report.h"
#include "commands.h"
#include "prism/diagnostics/json_text.h"
#include "prism/io/atomic_file.h"
#include "prism/validation/report_format.h"
#include "prism/validation/validation.h"
#include "prism/scene/png.h"

namespace prism::cli {
namespace {

namespace fs = std::filesystem;

const char* const kUsage = R"(usage: prism validate [options] SHADER|MANIFEST|MANIFEST_DIR
       prism validate [options] [MANIFEST_DIR] --scene SCENE.scene.json...

Renders every variant on the GPU (into a float target) and with the CPU
reference renderer, and compares them off the silhouettes (docs/VALIDATION.md).
For each variant a small scene is built that makes the forward renderer draw
it; with --scene the given scenes are rendered instead. Shaders a reference
model covers (the shader library's standard model, Unity's Standard shader,
the built-in unlit and legacy vertex-lit shaders, surface shaders lit by
Lambert or BlinnPhong; docs/VALIDATION.md says how
--model auto picks) must match it; others get render checks: finite values, no
Vulkan validation message, objects on screen, the golden image
(SCENE.scene.json.expected.png) where one is beside a scene.

options:
  -o, --output DIR             write report.md, report.html and per case GPU,
                               reference and diff PNGs into DIR
  --scene FILE                 validate this scene instead of built scenes (repeatable)
  --model NAME                 the reference model: auto (default), standard,
                               unity-standard, unity-standard-specular, unlit,
                               vertex-lit, lambert, blinn-phong, or none
                               (render checks only)
  --threshold STEPS            max error on non-edge pixels, in 1/255 output steps (default 1)
  --size WxH                   image size of the built scenes (default 128x128)
  --color-space gamma|linear|both   for a .shader input (default both)
  --collection FILE            compile only the variants this collection names (repeatable; as
                               prism compile --collection): for shaders too large to compile whole
)" PRISM_SHADER_SOURCE_USAGE PRISM_UNITY_SHADERS_USAGE R"(  --device NAME|INDEX          the Vulkan device (default: lavapipe, else the first)
  --json                       print the report as JSON on stdout
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 every case passed, 1 a case failed or the input has errors, 2 bad usage
)";

// The report as JSON with the run's diagnostics, in one shape also when the
// input had errors: then no case, and "passed" false.
void printJson(const validation::ValidationReport* report, double thresholdSteps, const CommandArguments& command,
               const DiagnosticList& diagnostics) {
  validation::ValidationReport none;
  none.thresholdSteps = thresholdSteps;
  nlohmann::ordered_json out = nlohmann::ordered_json::parse(validation::reportJson(report ? *report : none));
  if (!report || command.failed(diagnostics)) out["passed"] = false;
  out["diagnostics"] = diagnosticsJson(command.withWarningOptions(diagnostics));
  std::cout << jsonText(out, 2) << '\n';
}

bool writeImage(const scene::Image& image, const std::string& path, DiagnosticList& diagnostics) {
  return scene::isValidImage(image) && scene::writePng(image, path, diagnostics);
}

const CommandSpec kCommand{
    "validate",
    kUsage,
    {{"scene", true, true}, {"collection", true, true}, {"model", true}, {"threshold", true}, {"size", true}, {"color-space", true},
     {"device", true}, {"json"}},
    OutputOption::Optional,
    /*missingOutput=*/"",
    /*minPositional=*/0,
    /*maxPositional=*/1,
    /*badPositionalCount=*/"give one shader, manifest or manifest folder",
    /*shaderSources=*/true,
    /*unityShaders=*/true,
    /*noStandardOutput=*/"validate writes a folder (report.md, report.html and the pictures)",
    /*noStandardInput=*/"validate needs a .shader file, a manifest or a folder of manifests"};

}  // namespace

int runValidateCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  auto usage = [&](const std::string& message) { return command.usageError(message); };
  validation::ValidationOptions options;
  options.scenes = parsed.values("scene");
  if (const std::optional<int> exit = command.refuseDash("scene", "validate names its cases and finds golden images by the scene's file"))
    return *exit;
  if (parsed.positional.empty() && options.scenes.empty()) return usage("give a shader, a manifest folder or --scene");
  if (auto model = parsed.value("model")) {
    if (auto m = validation::lightingModelFromName(*model)) options.model = *m;
    else
      return usage("--model is auto, standard, unity-standard, unity-standard-specular, unlit, vertex-lit, lambert, blinn-phong or none, got '" +
                   *model + "'");
  }
  if (auto threshold = parsed.value("threshold")) {
    char* end = nullptr;
    options.thresholdSteps = std::strtod(threshold->c_str(), &end);
    if (threshold->empty() || *end || !(options.thresholdSteps >= 0)) return usage("--threshold takes a number >= 0");
  }
  if (auto size = parsed.value("size")) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 8 || h < 8 || w > 4096 || h > 4096)
      return usage("--size is WxH, 8 to 4096 each, got '" + *size + "'");
    options.width = w;
    options.height = h;
  }
  if (auto space = parsed.value("color-space")) {
    if (const std::optional<scene::ColorSpace> one = scene::parseColorSpace(*space)) options.colorSpaces = {*one};
    else if (*space != "both") return usage("--color-space is gamma, linear or both, got '" + *space + "'");
  }
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, options.compile)) return *exit;
  options.device.device = parsed.value("device").value_or("");
  options.unityShaders = unityShadersFolder(command);
  const std::optional<std::string>& output = command.output;

  // Compiled manifests and generated textures: inside the report folder, or a private temporary one.
  std::error_code ignored;
  const bool temporary = !output;
  options.workDirectory = output ? (fs::path(*output) / "work").string()
                                 : (fs::temp_directory_path() / ("prism-validate-" + std::to_string(::getpid()))).string();
  fs::create_directories(options.workDirectory, ignored);

  // One line: the programs of the shader's compile (once per colour space), then the cases.
  const bool showProgress = !parsed.has("json") && !command.quiet && isatty(STDERR_FILENO);
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  ProgressLine compiling(showProgress, "programs", threads);
  compiling.setPrefix("compiling, ");
  options.compile.progress = [&](size_t done, size_t total) { compiling.update(done, total); };
  ProgressLine progress(showProgress, "cases");
  options.progress = [&](size_t done, size_t total) { progress.update(done, total); };
  DiagnosticList diagnostics;
  readCollectionOptions(command, options.compile, diagnostics);
  if (diagnostics.hasErrors()) {
    command.report(diagnostics);
    if (parsed.has("json")) printJson(nullptr, options.thresholdSteps, command, diagnostics);
    return kExitInputErrors;
  }
  const auto report = validation::validate(parsed.positional.empty() ? "" : parsed.positional[0], options, diagnostics);
  if (report && output) {
    for (const validation::ValidationCase& c : report->cases) {
      writeImage(c.gpu, (fs::path(*output) / validation::imageFile(c, "gpu")).string(), diagnostics);
      writeImage(c.reference, (fs::path(*output) / validation::imageFile(c, "reference")).string(), diagnostics);
      writeImage(c.heatMap, (fs::path(*output) / validation::imageFile(c, "diff")).string(), diagnostics);
    }
    const SourceLocation at{*output, 0, 0};
    if (writeFileAtomically((fs::path(*output) / "report.md").string(), validation::reportMarkdown(*report), at,
                            diagnostics))
      writeFileAtomically((fs::path(*output) / "report.html").string(), validation::reportHtml(*report), at,
                          diagnostics);
  }
  if (temporary) fs::remove_all(options.workDirectory, ignored);
  compiling.erase();
  progress.erase();
  command.report(diagnostics);
  if (parsed.has("json")) printJson(report ? &*report : nullptr, options.thresholdSteps, command, diagnostics);
  if (!report || command.failed(diagnostics)) return kExitInputErrors;
  if (!parsed.has("json")) {
    for (const validation::ValidationCase& c : report->cases) {
      std::cout << validation::caseLine(c) << '\n';
      for (const std::string& f : c.failures) std::cout << "     " << f << '\n';
      for (const std::string& w : c.warnings) std::cout << "     warning: " << w << '\n';
    }
    std::cout << (report->passed() ? "validation passed" : "validation FAILED") << '\n';
  }
  return report->passed() ? kExitSuccess : kExitInputErrors;
}

}  // namespace prism::cli
