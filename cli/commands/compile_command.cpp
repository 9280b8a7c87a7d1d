// prism compile: every variant of every pass to validated SPIR-V, reflection
// and a manifest.

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <thread>

#include "../command_preamble.h"
#include "../progress_line.h"
#include "commands.h"
#include "prism/io/atomic_file.h"
#include "prism/compiler/compile_cache.h"
#include "prism/compiler/compile_pipeline.h"
#include "prism/compiler/depfile.h"
#include "prism/compiler/build_trace.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/emit_sources.h"
#include "prism/compiler/remote_cache.h"
#include "prism/diagnostics/json_text.h"

namespace prism::cli {
namespace {

const char* const kUsage = R"(usage: prism compile [options] FILE... -o DIR

Compiles every keyword variant of every pass of each ShaderLab file to SPIR-V
(glslang, SPIRV-Tools, SPIRV-Cross) and writes DIR/NAME.manifest.json and the
content-addressed blobs DIR/blobs/HASH.spv.

options:
  -o, --output DIR             output folder (required)
)" PRISM_SHADER_SOURCE_USAGE R"(  -j, --jobs N                 compile on N threads (default: one per core)
  -O0, -Os, -O                 optimize for nothing, size or performance (the default)
  --optimize LEVEL             the same as none, size or performance
  --strip-debug                remove debug names from the SPIR-V (reflection is kept in the manifest)
  --color-space SPACE          gamma (default; defines UNITY_COLORSPACE_GAMMA) or linear
  --half                       compile half and fixed as 16-bit floats (the device needs shaderFloat16);
                               by default they are 32-bit, as on desktop GPUs
  --emit LANGS                 also write SPIRV-Cross sources beside each blob, named by stage
                               (blobs/HASH.frag.glsl): glsl (or glsl-vk: Vulkan GLSL 450),
                               glsl-gl (OpenGL GLSL 450), msl, hlsl; comma-separated
  --path-prefix-map OLD=NEW    record a source path starting with OLD as starting with NEW in
                               the manifest, as -ffile-prefix-map (repeatable; first match wins)
  --cache DIR                  compile cache folder (default $XDG_CACHE_HOME/prism or ~/.cache/prism)
  --no-cache                   compile everything, read and write no cache
  --remote-cache URL           also use a shared cache on a server speaking Bazel's HTTP cache
                               protocol (bazel-remote, nginx with WebDAV; docs/REMOTE_CACHE.md);
                               default $PRISM_REMOTE_CACHE. $PRISM_REMOTE_CACHE_HEADER adds a
                               header ("Authorization: Bearer TOKEN") to every request
  --remote-cache-upload on|off off: only read from the remote cache (default on)
  --remote-timeout SECONDS     give up a remote request after this long (default 10)
  --shard K/N                  compile only shard K of N (1 <= K <= N) of the unique stage programs
                               into the caches, and write no manifest; a run without --shard then
                               assembles the manifests from the caches
  --max-variants N             refuse a pass with more than N variants (default 65536)
  --collection FILE            compile only the variants this collection (prism collect) names;
                               the others are stripped (repeatable: the union)
  --always-include FILE        a collection whose variants are kept as well (repeatable)
  --depfile FILE               write a Make-format dependency file: the manifest depends on
                               every file the build read (one input file only)
  --json                       print statistics as JSON
  --trace FILE                 write where the build's time went, each step of each shader and
                               program on its thread, as a Chrome trace (chrome://tracing, Perfetto)
  --diagnostics-format FORMAT  text (default) or json, for messages on stderr
  -h, --help                   show this help

exit status: 0 success, 1 errors in the input, 2 bad usage
)";

// --remote-cache, its upload switch and timeout, and $PRISM_REMOTE_CACHE(_HEADER).
std::optional<int> readRemoteCacheOptions(const CommandArguments& command, CompileOptions& options) {
  const ParsedArguments& parsed = command.parsed;
  std::optional<std::string> url = parsed.value("remote-cache");
  if (!url)
    if (const char* fromEnvironment = std::getenv("PRISM_REMOTE_CACHE"); fromEnvironment && *fromEnvironment)
      url = fromEnvironment;
  if (!url) {
    for (const char* option : {"remote-cache-upload", "remote-timeout"})
      if (parsed.has(option)) return command.usageError(std::string("--") + option + " needs --remote-cache");
    return std::nullopt;
  }
  if (const std::string problem = remoteCacheUrlProblem(*url); !problem.empty())
    return command.usageError("--remote-cache: " + problem);
  RemoteCacheOptions remote;
  remote.url = *url;
  if (auto text = parsed.value("remote-cache-upload")) {
    if (*text != "on" && *text != "off") return command.usageError("--remote-cache-upload is on or off, got '" + *text + "'");
    remote.upload = *text == "on";
  }
  if (auto text = parsed.value("remote-timeout")) {
    char* end = nullptr;
    const double seconds = std::strtod(text->c_str(), &end);
    if (text->empty() || *end || !(seconds > 0 && seconds <= 3600))
      return command.usageError("--remote-timeout needs seconds from 0 to 3600, got '" + *text + "'");
    remote.timeoutSeconds = seconds;
  }
  if (const char* header = std::getenv("PRISM_REMOTE_CACHE_HEADER"); header && *header) {
    if (!std::strchr(header, ':') || std::strpbrk(header, "\r\n"))
      return command.usageError("PRISM_REMOTE_CACHE_HEADER is one 'Name: value' line");
    remote.headers.push_back(header);
  }
  options.remoteCache = std::make_shared<RemoteCache>(std::move(remote));
  return std::nullopt;
}

// --shard K/N.
std::optional<int> readShard(const CommandArguments& command, CompileOptions& options) {
  const auto text = command.parsed.value("shard");
  if (!text) return std::nullopt;
  const size_t slash = text->find('/');
  const auto index = slash == std::string::npos ? std::nullopt : parseCount(text->substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : parseCount(text->substr(slash + 1));
  if (!index || !count || *index < 1 || *index > *count || *count > 65536)
    return command.usageError("--shard takes K/N with 1 <= K <= N <= 65536, got '" + *text + "'");
  if (!options.cacheDirectory && !options.remoteCache)
    return command.usageError("--shard writes only into the caches: it needs --cache or --remote-cache");
  if (command.parsed.has("depfile")) return command.usageError("--shard writes no manifest, so no --depfile");
  options.shard = ShardSelection{static_cast<unsigned>(*index), static_cast<unsigned>(*count)};
  return std::nullopt;
}

// The remote cache's statistics for --json, and its first problem as one warning.
nlohmann::ordered_json remoteCacheJson(const RemoteCache& remote) {
  const RemoteCacheStats s = remote.stats();
  return {{"url", remote.options().url},   {"upload", remote.options().upload},
          {"hits", s.hits},                {"misses", s.misses},
          {"uploads", s.uploads},          {"errors", s.errors},
          {"bytesDownloaded", s.bytesDownloaded}, {"bytesUploaded", s.bytesUploaded}};
}

const CommandSpec kCommand{
    "compile",
    kUsage,
    {{"j", true}, {"jobs", true}, {"O", true, false, true}, {"optimize", true},
     {"strip-debug"}, {"color-space", true}, {"half"}, {"emit", true}, {"path-prefix-map", true, true}, {"cache", true}, {"no-cache"},
     {"remote-cache", true}, {"remote-cache-upload", true}, {"remote-timeout", true}, {"shard", true},
     {"max-variants", true}, {"collection", true, true}, {"always-include", true, true},
     {"depfile", true}, {"json"}, {"trace", true}},
    OutputOption::Required,
    /*missingOutput=*/"no output folder: give -o DIR",
    /*minPositional=*/1,
    /*maxPositional=*/kAnyCount,
    /*badPositionalCount=*/"no input files",
    /*shaderSources=*/true,
    /*unityShaders=*/false,
    /*noStandardOutput=*/"compile writes a folder (a manifest and its blobs)",
    /*noStandardInput=*/"compile names each manifest after its shader file"};

}  // namespace

int runCompileCommand(const std::vector<std::string>& args) {
  const CommandStart commandLine = startCommand(kCommand, args);
  if (commandLine.exitNow) return *commandLine.exitNow;
  const CommandArguments& command = commandLine.arguments;
  const ParsedArguments& parsed = command.parsed;
  auto usageError = [&](const std::string& message) { return command.usageError(message); };
  const std::string& output = *command.output;
  if (const std::optional<int> exit = command.refuseDash("depfile", "compile prints its summary on standard output"))
    return *exit;
  if (const std::optional<int> exit = command.refuseDash("cache", "it names a folder")) return *exit;
  if (const std::optional<int> exit = command.refuseDash("trace", "compile prints its summary on standard output"))
    return *exit;
  const auto depfile = parsed.value("depfile");
  if (depfile && parsed.positional.size() != 1) return usageError("--depfile takes one input file");

  CompileOptions options;
  UnityProfileTable profiles;
  if (const std::optional<int> exit = readShaderSourceOptions(command, profiles, options)) return *exit;
  if (auto text = parsed.value("j") ? parsed.value("j") : parsed.value("jobs")) {
    auto n = parseCount(*text);
    if (!n || *n == 0 || *n > 1024) return usageError("--jobs needs a whole number from 1 to 1024, got '" + *text + "'");
    options.jobs = static_cast<unsigned>(*n);
  }
  if (auto text = parsed.value("O") ? parsed.value("O") : parsed.value("optimize")) {
    auto level = parseOptimizationLevel(*text);
    if (!level) return usageError("--optimize is none, size or performance, got '" + *text + "'");
    options.optimize = *level;
  }
  options.stripDebugInfo = parsed.has("strip-debug");
  options.halfPrecision = parsed.has("half");
  if (auto text = parsed.value("color-space")) {
    const std::optional<scene::ColorSpace> space = scene::parseColorSpace(*text);
    if (!space) return usageError("--color-space is gamma or linear, got '" + *text + "'");
    options.colorSpace = *space;
  }
  if (auto text = parsed.value("emit")) {
    size_t start = 0;
    for (;;) {
      const size_t comma = text->find(',', start);
      const std::string language = text->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!pipeline::isEmitLanguage(language))
        return usageError("--emit takes glsl, glsl-vk, glsl-gl, msl and hlsl, got '" + language + "'");
      options.emit.push_back(language);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  for (const std::string& pair : parsed.values("path-prefix-map")) {
    const size_t equals = pair.find('=');
    if (equals == std::string::npos || equals == 0)
      return usageError("--path-prefix-map takes OLD=NEW with OLD not empty, got '" + pair + "'");
    options.pathPrefixMap.emplace_back(pair.substr(0, equals), pair.substr(equals + 1));
  }
  if (parsed.has("no-cache") && parsed.has("cache")) return usageError("--cache and --no-cache contradict");
  if (!parsed.has("no-cache")) options.cacheDirectory = parsed.value("cache").value_or(CompileCache::defaultDirectory());
  if (const std::optional<int> exit = readRemoteCacheOptions(command, options)) return *exit;
  if (const std::optional<int> exit = readShard(command, options)) return *exit;
  if (const std::optional<int> exit = readMaxVariants(command, options.expansion.maxVariants)) return *exit;
  const bool json = parsed.has("json");

  DiagnosticList setup;
  for (const char* option : {"collection", "always-include"})
    for (const std::string& path : parsed.values(option)) {
      auto collection = readCollection(path, setup);
      if (!collection) continue;
      if (!options.keepOnly) options.keepOnly.emplace();
      options.keepOnly->merge(*collection);
      options.keepOnlyFiles.push_back(path);
    }
  // Manifests are named by the shader's file name: a/X.shader and b/X.shader
  // would silently overwrite each other's X.manifest.json.
  std::map<std::string, std::string> writerOf;
  for (const std::string& path : parsed.positional) {
    const auto [first, inserted] = writerOf.emplace(manifestFileName(path), path);
    if (!inserted && first->second != path)
      setup.error({path, 0, 0}, "writes the same " + output + "/" + first->first + " as " + first->second +
                                    "; compile them into different output folders");
  }
  if (setup.hasErrors()) {
    command.report(setup);
    return kExitInputErrors;
  }

  options.noteDescriptorLayouts = command.verbose;
  options.warningsAsErrors = command.warningsAsErrors;
  // One line for the whole job: "shader 3/8, programs 90/1536, ETA 12s".
  const unsigned threads = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  ProgressLine progress(!json && !command.quiet && isatty(STDERR_FILENO), "programs", threads);
  options.progress = [&](size_t done, size_t total) { progress.update(done, total); };

  bool anyErrors = false;
  bool remoteProblemShown = false;
  // The remote cache's first problem, once for the whole build.
  auto reportRemoteProblem = [&] {
    if (!options.remoteCache || remoteProblemShown) return;
    const std::string problem = options.remoteCache->firstProblem();
    if (problem.empty()) return;
    remoteProblemShown = true;
    DiagnosticList warning;
    warning.warning({options.remoteCache->options().url, 0, 0},
                    "remote cache: " + problem + " (compiling locally what it cannot give)");
    command.reportEnvironmentWarnings(warning);
  };
  nlohmann::ordered_json stats = nlohmann::ordered_json::array();
  // The programs of all shaders are one job: one count covers them.
  const size_t shaderCount = parsed.positional.size();
  progress.setPrefix(std::to_string(shaderCount) + (shaderCount == 1 ? " shader, " : " shaders, "));
  std::optional<BuildTrace> trace;
  if (parsed.has("trace")) options.trace = &trace.emplace();
  std::vector<ShaderBuild> builds = buildShaders(parsed.positional, options, output);
  progress.erase();
  if (trace) {
    const std::string path = *parsed.value("trace");
    DiagnosticList problem;
    if (!writeFileAtomically(path, jsonText(trace->chromeTrace()) + "\n", {path, 0, 0}, problem)) {
      command.report(problem);
      anyErrors = true;
    }
  }
  for (ShaderBuild& build : builds) {
    const std::string& path = build.path;
    DiagnosticList& diagnostics = build.diagnostics;
    const std::optional<BuildResult>& built = build.result;
    const std::string manifest = output + "/" + manifestFileName(path);
    if (built && depfile)
      writeFileAtomically(*depfile, makeDepfile(manifest, built->dependencies), {*depfile, 0, 0}, diagnostics);
    diagnostics.sortByLocation();
    reportRemoteProblem();
    command.report(diagnostics);
    if (!built || command.failed(diagnostics)) {
      anyErrors = true;
      continue;
    }
    const CompileStats& s = built->stats;
    nlohmann::ordered_json entry{{"file", path}};
    if (!options.shard) entry["manifest"] = manifest;
    entry["upToDate"] = built->upToDate;
    entry["fromRecord"] = built->fromRecord;
    entry["variants"] = s.variants;
    entry["strippedVariants"] = s.strippedVariants;
    entry["stagePrograms"] = s.stagePrograms;
    entry["uniqueStagePrograms"] = s.uniqueStagePrograms;
    entry["preprocessed"] = s.preprocessed;
    if (options.shard) entry["shardPrograms"] = s.shardPrograms;
    entry["compiled"] = s.compiled;
    entry["cacheHits"] = s.cacheHits;
    entry["remoteHits"] = s.remoteHits;
    entry["corruptCacheEntries"] = s.corruptCacheEntries;
    entry["blobs"] = s.blobs;
    entry["bytes"] = s.bytes;
    entry["seconds"] = s.seconds;
    entry["compileSeconds"] = s.compileSeconds;
    stats.push_back(std::move(entry));
    if (json || command.quiet) continue;
    if (built->upToDate) {
      std::cout << path << ": up to date -> " << manifest << "\n";
    } else if (built->fromRecord) {
      std::cout << path << ": " << counted(s.variants, "variant") << ", " << counted(s.blobs, "blob") << ", " << s.bytes
                << " bytes, from the cache's build record -> " << manifest << "\n";
    } else if (options.shard) {
      std::cout << path << ": shard " << options.shard->index << "/" << options.shard->count << ": "
                << s.shardPrograms << " of " << s.uniqueStagePrograms << " unique stage programs (" << s.compiled
                << " compiled, " << s.cacheHits << " from cache) -> the caches\n";
    } else {
      std::cout << path << ": " << counted(s.variants, "variant");
      if (options.keepOnly) std::cout << " (" << s.strippedVariants << " stripped)";
      std::cout << ", " << counted(s.uniqueStagePrograms, "unique stage program") << " ("
                << s.compiled << " compiled, " << s.cacheHits << " from cache";
      if (options.remoteCache) std::cout << ", " << s.remoteHits << " of them remote";
      std::cout << "), " << counted(s.blobs, "blob") << ", " << s.bytes << " bytes -> " << manifest << "\n";
    }
    std::cout.flush();
  }
  reportRemoteProblem();
  if (json) {
    // One shape for one file and for many; a file with errors has no entry.
    nlohmann::ordered_json out = jsonOutput();
    out["shaders"] = stats;
    if (options.shard) out["shard"] = {{"index", options.shard->index}, {"count", options.shard->count}};
    if (options.remoteCache) out["remoteCache"] = remoteCacheJson(*options.remoteCache);
    std::cout << jsonText(out, 2) << '\n';
  } else if (options.remoteCache && !command.quiet) {
    const RemoteCacheStats r = options.remoteCache->stats();
    std::cout << "remote cache " << options.remoteCache->options().url << ": " << r.hits << " hits, " << r.misses
              << " misses, " << r.uploads << " uploads, " << r.errors << " errors\n";
  }
  return anyErrors ? kExitInputErrors : kExitSuccess;
}

}  // namespace prism::cli
