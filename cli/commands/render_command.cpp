// prism render: a scene through Unity's forward path on Vulkan, to a PNG.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "../command_preamble.h"
#include "commands.h"
#include "../frame_debug.h"
#include "../variants_report.h"
#include "prism/io/atomic_file.h"
#include "prism/runtime/renderer.h"
#include "prism/scene/png.h"
#include "prism/tools/compiling_shader_provider.h"
#include "prism/diagnostics/json_text.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism render [options] SCENE.scene.json|- -o OUT.png|-

Renders a scene (docs/SCENE.md) with Unity's forward path on Vulkan (lavapipe
by default): per object the ForwardBase pass with the main directional light,
vertex lights and spherical harmonics, then one ForwardAdd draw per extra pixel
light, each with the variant its light type selects. A scene read from
standard input (-) names its files relative to the current folder.

options:
  -o, --output FILE            the PNG to write (required; - writes it to standard output)
  --manifest DIR               take compiled shaders from DIR (prism compile's output);
                               without it, shaders compile on the fly
  --collection FILE            compile on the fly only the variants this collection names
                               (repeatable; as prism compile --collection)
)" PRISM_SHADER_SOURCE_USAGE PRISM_UNITY_SHADERS_USAGE R"(  --device NAME|INDEX          the Vulkan device (default: lavapipe, else the first)
  --allow-fallback             draw the closest variant where the exact one is missing (reported
                               in the statistics); without it a missing variant is an error
  --no-batching                turn dynamic batching off
  --float                      render into an RGBA32F target (the PNG is still 8-bit)
  --half                       compile on the fly with half as 16-bit floats (prism compile --half)
  --frame-debug DIR            per draw call the target after it (draw-NNNN.png), the pixels it
                               changed over the target before it (draw-NNNN.changed.png), the
                               depth buffer after it (draw-NNNN.depth.png), and draws.json:
                               state, uniforms and textures of each draw (docs/JSON.md)
  --stats                      print frame statistics
  --json                       print the statistics as JSON
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input or the render, 2 bad usage
)";

// What went on without stopping the frame: uniforms nobody sets, then the
// validation layer's performance warnings.
std::vector<std::string> warnings(const runtime::RenderResult& r) {
  std::vector<std::string> out;
  for (const runtime::PlanWarning& w : r.stats.uniformWarnings) out.push_back(w.message);
  for (const std::string& m : r.validationWarnings) out.push_back("Vulkan validation: " + m);
  return out;
}

nlohmann::ordered_json statsJson(const runtime::RenderResult& r) {
  const runtime::FrameStats& s = r.stats;
  nlohmann::ordered_json j;
  j["device"] = s.device;
  j["drawCalls"] = s.drawCalls;
  j["batches"] = s.batches;
  j["savedByBatching"] = s.savedByBatching;
  j["drawsPerLightMode"] = s.drawsPerLightMode;
  j["pipelinesBound"] = s.pipelinesBound;
  nlohmann::ordered_json used = nlohmann::ordered_json::array();
  for (const runtime::VariantUse& u : s.variantsUsed)
    used.push_back({{"shader", u.shader}, {"pass", u.pass}, {"lightMode", u.lightMode}, {"keywords", u.keywords},
                    {"draws", u.draws}});
  j["variantsUsed"] = used;
  j["lights"] = {{"pixel", s.lights.pixel}, {"vertex", s.lights.vertex}, {"sphericalHarmonics", s.lights.sphericalHarmonics}};
  nlohmann::ordered_json queues = nlohmann::ordered_json::object();
  for (const auto& [queue, n] : s.drawsPerQueue) queues[std::to_string(queue)] = n;
  j["drawsPerQueue"] = queues;
  nlohmann::ordered_json notDrawn = nlohmann::ordered_json::array();
  for (const runtime::PassesNotDrawn& p : s.passesNotDrawn)
    notDrawn.push_back({{"lightMode", p.lightMode}, {"reason", p.reason}, {"passes", p.passes}});
  j["passesNotDrawn"] = notDrawn;
  j["fallbacks"] = s.fallbacks;
  j["validationMessages"] = r.validationMessages;
  j["warnings"] = warnings(r);
  return j;
}

nlohmann::ordered_json drawsJson(const runtime::RenderResult& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.draws.size(); ++i) {
    const runtime::DrawInfo& d = r.draws[i];
    list.push_back({{"draw", i},
                    {"objects", d.objects},
                    {"shader", d.shader},
                    {"pass", d.pass},
                    {"lightMode", d.lightMode},
                    {"keywords", d.keywords},
                    {"exactVariant", d.exactVariant},
                    {"blend", d.blend},
                    {"blendOp", d.blendOp},
                    {"zWrite", d.zWrite ? "On" : "Off"},
                    {"zTest", d.zTest},
                    {"cull", d.cull},
                    {"colorMask", d.colorMask},
                    {"offset", d.offset},
                    {"stencil", d.stencil},
                    {"alphaToMask", d.alphaToMask ? "On" : "Off"},
                    {"queue", d.queue},
                    {"queueNumber", d.queueNumber},
                    {"light", d.light.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(d.light)},
                    {"uniforms", d.uniforms},
                    {"textures", d.textures},
                    {"image", drawImageName(i, r.draws.size())},
                    {"changedPixels", drawImageName(i, r.draws.size(), "changed")},
                    {"depth", drawImageName(i, r.draws.size(), "depth")}});
  }
  nlohmann::ordered_json out = jsonOutput();
  out["draws"] = list;
  return out;
}

void printStats(const runtime::RenderResult& r) {
  const runtime::FrameStats& s = r.stats;
  std::cout << "device: " << s.device << "\n";
  std::cout << "draw calls: " << s.drawCalls << " (batches " << s.batches << ", saved by batching " << s.savedByBatching
            << ")\n";
  for (const auto& [mode, n] : s.drawsPerLightMode) std::cout << "  " << (mode.empty() ? "<none>" : mode) << ": " << n << "\n";
  for (const auto& [queue, n] : s.drawsPerQueue) std::cout << "  queue " << queue << ": " << n << "\n";
  for (const runtime::PassesNotDrawn& p : s.passesNotDrawn)
    std::cout << "not drawn: " << p.passes << " " << (p.lightMode.empty() ? "<none>" : p.lightMode) << " pass"
              << (p.passes == 1 ? "" : "es") << " (" << p.reason << ")\n";
  std::cout << "pipelines bound: " << s.pipelinesBound << "\n";
  std::cout << "lights: " << s.lights.pixel << " pixel, " << s.lights.vertex << " vertex, " << s.lights.sphericalHarmonics
            << " SH (object-light pairs)\n";
  std::cout << "variants used:\n";
  for (const runtime::VariantUse& u : s.variantsUsed) {
    std::string keywords;
    for (const std::string& k : u.keywords) keywords += (keywords.empty() ? "" : " ") + k;
    std::cout << "  " << u.shader << " pass " << u.pass << " (" << u.lightMode << "): "
              << (keywords.empty() ? "<no keywords defined>" : keywords) << " x" << u.draws << "\n";
  }
  for (const std::string& f : s.fallbacks) std::cout << "fallback: " << f << "\n";
  for (const std::string& w : warnings(r)) std::cout << "warning: " << w << "\n";
}

const CommandSpec kCommand{
    "render",
    kUsage,
    {{"manifest", true}, {"collection", true, true}, {"device", true}, {"allow-fallback"}, {"no-batching"},
     {"float"}, {"half"}, {"frame-debug", true}, {"stats"}, {"json"}},
    OutputOption::Required,
    /*missingOutput=*/"no output file: give -o OUT.png",
    /*minPositional=*/1,
    /*maxPositional=*/1,
    /*badPositionalCount=*/"give one scene file",
    /*shaderSources=*/true,
    /*unityShaders=*/true};

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  const std::string& output = *command.output;
  if (command.outputIsStdout() && (parsed.has("json") || parsed.has("stats")))
    return command.usageError("-o - writes the PNG to standard output: it cannot also take --json or --stats");

  for (const char* folder : {"frame-debug", "manifest"})
    if (const std::optional<int> exit = command.refuseDash(folder, "it names a folder"))
      return *exit;

  CompileOptions compile;
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, compile)) return *exit;
  compile.halfPrecision = parsed.has("half");
  DiagnosticList diagnostics;
  readCollectionOptions(command, compile, diagnostics);
  scene::SceneLoadOptions sceneOptions;
  const std::optional<std::string> unity = unityShadersFolder(command);
  sceneOptions.unityShaders = unity.value_or("");
  tools::CompilingShaderProvider compiler(compile);
  if (unity) compiler.setUnityShaders(*unity);
  runtime::RendererOptions setup;
  setup.shaders.manifestDirectory = parsed.value("manifest");
  setup.shaders.provider = &compiler;
  setup.device.device = parsed.value("device").value_or("");
  runtime::RenderOptions options;
  options.plan.allowFallback = parsed.has("allow-fallback");
  options.plan.dynamicBatching = !parsed.has("no-batching");
  options.floatTarget = parsed.has("float");
  const auto frameDebug = parsed.value("frame-debug");

  // A scene from standard input resolves its relative paths against the current folder.
  const std::string scenePath = inputName(parsed.positional[0]);
  std::optional<scene::Scene> scene;
  if (!diagnostics.hasErrors())
    if (const std::optional<std::string> text = readInput(parsed.positional[0], diagnostics))
      scene = scene::parseScene(*text, scenePath, diagnostics, sceneOptions);
  std::optional<runtime::RenderResult> result;
  // With --frame-debug: each draw is written as it is read back (bounded memory).
  const runtime::FrameInspector writeEachDraw = [&](runtime::FrameReplay& frame) {
    writeFrameDebugDraws(frame, *frameDebug, diagnostics);
  };
  runtime::Renderer renderer(setup);
  if (scene) result = renderer.render(*scene, options, diagnostics, frameDebug ? writeEachDraw : runtime::FrameInspector());
  if (result) {
    for (const std::string& message : result->validationMessages)
      diagnostics.error({scenePath, 0, 0}, "Vulkan validation: " + message);
    for (const runtime::PlanWarning& w : result->stats.uniformWarnings) diagnostics.warning({w.file, 0, 0}, w.message);
    for (const std::string& message : result->validationWarnings)
      diagnostics.warning({scenePath, 0, 0}, "Vulkan validation: " + message);
    std::error_code ignored;
    if (frameDebug) std::filesystem::create_directories(*frameDebug, ignored);
    if (!diagnostics.hasErrors()) {
      if (command.outputIsStdout()) {
        if (const std::optional<std::string> png = scene::encodePng(result->image, {"<stdout>", 0, 0}, diagnostics))
          writeOutput(output, *png, diagnostics);
      } else {
        scene::writePng(result->image, output, diagnostics);
      }
    }
    if (frameDebug && !diagnostics.hasErrors()) {
      writeFileAtomically(*frameDebug + "/draws.json", jsonText(drawsJson(*result), 2) + "\n", {*frameDebug, 0, 0},
                          diagnostics);
    }
  }
  command.report(diagnostics);
  const bool failed = !result || command.failed(diagnostics);
  if (parsed.has("json")) {
    // A failed render prints the same object, with its diagnostics and without statistics.
    nlohmann::ordered_json out = jsonOutput();
    out["succeeded"] = !failed;
    out["diagnostics"] = diagnosticsJson(diagnostics);
    if (!failed) out.update(statsJson(*result));
    std::cout << jsonText(out, 2) << "\n";
  }
  if (failed) return kExitInputErrors;
  if (!parsed.has("json") && parsed.has("stats")) printStats(*result);
  return kExitSuccess;
}

}  // namespace prism::cli
