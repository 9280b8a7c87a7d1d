// The orchestrator: runs the steps of compiler/include/prism/compiler/pipeline/
// in order, stopping at the first step that reports an error.

#include "prism/compiler/compile_pipeline.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>

#include "prism/compiler/build_record.h"
#include "prism/compiler/build_stamp.h"
#include "prism/compiler/build_trace.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/assemble_manifest.h"
#include "prism/compiler/pipeline/blobs.h"
#include "prism/compiler/pipeline/emit_sources.h"
#include "prism/compiler/pipeline/link_stages.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/io/atomic_file.h"
#include "prism/manifest/manifest_writer.h"
#include "build_graph.h"
#include "stored_warnings.h"

namespace fs = std::filesystem;

namespace prism {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The AST and passes move into `out`: the passes point into the AST.
void keepSource(pipeline::ExpandedShader& expanded, CompiledShader& out) {
  out.ast = std::move(expanded.ast);
  out.passes = std::move(expanded.passes);
  out.stats.strippedVariants = expanded.strippedVariants;
}

// What the compile step did, program by program.
void countPrograms(const pipeline::CompiledPrograms& compiled, CompileStats& stats) {
  for (const pipeline::CompiledProgram& program : compiled.programs) {
    if (program.otherShard) continue;
    ++stats.shardPrograms;
    stats.compiled += program.cacheHit ? 0 : 1;
    stats.cacheHits += program.cacheHit ? 1 : 0;
    stats.remoteHits += program.remoteHit ? 1 : 0;
    stats.compileSeconds += program.cacheHit ? 0 : program.seconds;
  }
  stats.corruptCacheEntries = compiled.corruptCacheEntries;
}

std::set<std::string> buildInputs(const SourceFileCache& files, const CompileOptions& options) {
  std::set<std::string> inputs = files.filesRead();
  inputs.insert(options.keepOnlyFiles.begin(), options.keepOnlyFiles.end());
  return inputs;
}

// buildInputs as stamps and records keep them: each source as it was read, and the collections.
nlohmann::ordered_json buildInputRecordsOf(const SourceFileCache& files, const CompileOptions& options) {
  nlohmann::ordered_json records = files.readRecords();
  const std::set<std::string> collections(options.keepOnlyFiles.begin(), options.keepOnlyFiles.end());
  const nlohmann::ordered_json collectionRecords = buildInputRecords(collections);
  for (const auto& [path, record] : collectionRecords.items())
    if (!records.contains(path)) records[path] = record;
  return records;
}

}  // namespace

namespace {

// Trimmed vertex blobs (link_stages.h) are kept in the compile cache like
// programs, so that a build record can name every blob it needs.
void storeTrimmedBlobs(const pipeline::LinkedStages& linked, const CompileOptions& options,
                       std::map<std::string, std::string>& blobKeys) {
  if (!options.cacheDirectory || linked.trimmedVertexBlobs.empty()) return;
  CompileCache cache(*options.cacheDirectory);
  for (const auto& [hash, trimmed] : linked.trimmedVertexBlobs) {
    cache.store(trimmed.cacheKey, trimmed.entry);
    blobKeys.emplace(hash, trimmed.cacheKey);
  }
}

// Everything after the programs: linking, blobs, the manifest, emitted sources.
// With --shard only the statistics: the programs are in the caches.
std::optional<CompiledShader> finishShader(ShaderInFlight& prepared, const pipeline::CompiledPrograms& compiled,
                                           const CompileOptions& options, DiagnosticList& diagnostics) {
  using namespace pipeline;
  if (diagnostics.hasErrors()) return std::nullopt;
  CompiledShader out;
  out.stats.stagePrograms = prepared.jobs.size();
  out.stats.uniqueStagePrograms = prepared.deduped.programs.size();
  out.stats.preprocessed = prepared.textsPreprocessed;
  countPrograms(compiled, out.stats);
  if (options.shard) {
    keepSource(*prepared.shader, out);
    out.dependencies = buildInputs(prepared.files, options);
    out.stats.seconds = secondsSince(prepared.start);
    return out;
  }
  std::optional<LinkedStages> linked;
  {
    TraceSpan span(options.trace, "link", prepared.path);
    linked = linkStages({*prepared.shader, prepared.jobs, prepared.deduped, compiled}, options, diagnostics);
  }
  if (diagnostics.hasErrors()) return std::nullopt;

  TraceSpan span(options.trace, "manifest", prepared.path);
  const std::map<std::string, CompileCache::Entry> blobs = collectBlobs(compiled, *linked);
  keepSource(*prepared.shader, out);
  out.manifest = assembleManifest(
      {prepared.path, options, *out.ast, out.passes, prepared.shader->programs, linked->passes, blobs});

  out.extraFiles = emitSources(blobs, options.emit, {prepared.path, 0, 0}, diagnostics);
  if (diagnostics.hasErrors()) return std::nullopt;

  for (const auto& [hash, blob] : blobs) {
    out.blobs[hash] = blob.spirv;
    out.stats.bytes += blob.spirv.size() * 4;
  }
  for (size_t u = 0; u < compiled.programs.size(); ++u)
    if (compiled.programs[u].result) out.blobKeys.emplace(compiled.programs[u].hash, prepared.deduped.programs[u].key);
  storeTrimmedBlobs(*linked, options, out.blobKeys);
  for (const LinkedPass& pass : linked->passes) out.stats.variants += pass.variants.size();
  out.stats.blobs = out.blobs.size();
  out.dependencies = buildInputs(prepared.files, options);
  out.stats.seconds = secondsSince(prepared.start);
  return out;
}

unsigned threadsOf(const CompileOptions& options) { return options.jobs ? options.jobs : defaultJobCount(); }

}  // namespace

std::optional<CompiledShader> compileShader(const std::string& path, const CompileOptions& options,
                                            DiagnosticList& diagnostics) {
  std::optional<CompiledShader> out;
  BuildGraphSteps steps;
  steps.begin = [](size_t) { return true; };
  steps.finish = [&](size_t, ShaderInFlight& shader, const pipeline::CompiledPrograms& compiled) {
    out = finishShader(shader, compiled, options, diagnostics);
  };
  runBuildGraph({path}, {&diagnostics}, options, threadsOf(options), steps);
  return out;
}

std::optional<CompiledShader> expandShaderFile(const std::string& path, const CompileOptions& options,
                                               DiagnosticList& diagnostics) {
  using namespace pipeline;
  SourceFileCache files;
  std::optional<ExpandedShader> shader = parseAndExpand(path, options, files, diagnostics);
  if (!shader) return std::nullopt;
  const std::vector<LinkedPass> linked = unlinkedPasses(*shader);
  CompiledShader out;
  keepSource(*shader, out);
  out.manifest = assembleManifest({path, options, *out.ast, out.passes, shader->programs, linked, {}});
  out.dependencies = buildInputs(files, options);
  return out;
}

namespace {

// Blobs, extra files and, last, the manifest's text, each atomically.
bool writeOutputs(const std::map<std::string, std::vector<uint32_t>>& blobs,
                  const std::map<std::string, std::string>& extraFiles, const std::string& manifestFile,
                  const std::string& manifestText, const std::string& outputDirectory, DiagnosticList& diagnostics) {
  std::error_code error;
  fs::create_directories(fs::path(outputDirectory) / "blobs", error);
  const SourceLocation at{outputDirectory, 0, 0};
  if (error) {
    diagnostics.error(at, "cannot create output folder: " + error.message());
    return false;
  }
  auto write = [&](const std::string& relative, std::string_view content) {
    return writeFileAtomically((fs::path(outputDirectory) / relative).string(), content, at, diagnostics);
  };
  for (const auto& [hash, spirv] : blobs)
    if (!write(manifest::blobFileName(hash), pipeline::spirvBytes(spirv))) return false;
  for (const auto& [relative, text] : extraFiles)
    if (!write(relative, text)) return false;
  // The manifest goes last: once it is there, everything it names is too.
  return write(manifestFile, manifestText);
}

}  // namespace

bool writeCompiledShader(const CompiledShader& shader, const std::string& outputDirectory,
                         DiagnosticList& diagnostics) {
  return writeOutputs(shader.blobs, shader.extraFiles, manifestFileName(shader.manifest.source),
                      manifest::manifestText(shader.manifest), outputDirectory, diagnostics);
}

namespace {

// The outputs of a build whose record is current, written from the cache
// with its stamp: nullopt when the record cannot serve (the normal build
// then runs), else the result, unset after an error or when -Werror fails
// the recorded warnings.
std::optional<std::optional<BuildResult>> buildFromRecord(const std::string& recordPath, const std::string& stampPath,
                                                          const CompileOptions& options,
                                                          const std::string& outputDirectory,
                                                          DiagnosticList& diagnostics) {
  const Clock::time_point start = Clock::now();
  std::optional<RecordedBuild> recorded = recordedBuild(recordPath, CompileCache(*options.cacheDirectory));
  if (!recorded) return std::nullopt;
  CompiledShader outputs;
  outputs.blobs = std::move(recorded->blobs);
  if (!options.emit.empty()) {
    // SPIRV-Cross once more: the same blobs give the same sources.
    std::map<std::string, CompileCache::Entry> entries;
    for (const auto& [hash, spirv] : outputs.blobs) entries[hash].spirv = spirv;
    DiagnosticList emitProblems;
    outputs.extraFiles = pipeline::emitSources(entries, options.emit, {recordPath, 0, 0}, emitProblems);
    if (emitProblems.hasErrors()) return std::nullopt;
  }
  for (const Diagnostic& warning : recorded->warnings) diagnostics.add(warning);
  // -Werror fails a build with recorded warnings as it failed the build that made them.
  if (options.warningsAsErrors && !recorded->warnings.empty()) return std::optional<BuildResult>();
  if (!writeOutputs(outputs.blobs, outputs.extraFiles, recorded->manifestFile, recorded->manifestText,
                    outputDirectory, diagnostics))
    return std::optional<BuildResult>();
  writeBuildStamp(stampPath, recorded->inputs, outputDirectory,
                  writtenOutputs(outputs, recorded->manifestFile, recorded->manifestText), recorded->warnings);
  BuildResult result;
  result.fromRecord = true;
  result.stats = recorded->stats;
  result.dependencies = std::move(recorded->dependencies);
  result.stats.seconds = secondsSince(start);
  return std::optional<BuildResult>(std::move(result));
}

}  // namespace

std::vector<ShaderBuild> buildShaders(const std::vector<std::string>& paths, const CompileOptions& options,
                                      const std::string& outputDirectory) {
  // Every shader keeps its own diagnostics, so the outcome does not depend on the order.
  std::vector<ShaderBuild> builds(paths.size());
  std::vector<DiagnosticList*> diagnosticsOf;
  for (ShaderBuild& build : builds) diagnosticsOf.push_back(&build.diagnostics);
  std::vector<std::string> stampPaths(paths.size()), recordPaths(paths.size());
  BuildGraphSteps steps;
  steps.begin = [&](size_t i) {
    const Clock::time_point start = Clock::now();
    builds[i].path = paths[i];
    if (!options.cacheDirectory || options.shard) return true;
    TraceSpan span(options.trace, "up-to-date check", paths[i]);
    stampPaths[i] = buildStampPath(*options.cacheDirectory, paths[i], options, outputDirectory);
    if (auto stamped = upToDateBuild(stampPaths[i], outputDirectory)) {
      for (Diagnostic& warning : stamped->warnings) builds[i].diagnostics.add(std::move(warning));
      // -Werror fails an up-to-date build with warnings as it failed the build that made it.
      if (options.warningsAsErrors && !stamped->warnings.empty()) return false;
      BuildResult result;
      result.upToDate = true;
      result.dependencies = std::move(stamped->dependencies);
      result.stats.seconds = secondsSince(start);
      builds[i].result = std::move(result);
      return false;
    }
    recordPaths[i] = buildRecordPath(*options.cacheDirectory, paths[i], options);
    if (auto fromRecord =
            buildFromRecord(recordPaths[i], stampPaths[i], options, outputDirectory, builds[i].diagnostics)) {
      builds[i].result = std::move(*fromRecord);
      return false;
    }
    return true;
  };
  steps.finish = [&](size_t i, ShaderInFlight& prepared, const pipeline::CompiledPrograms& compiled) {
    DiagnosticList& diagnostics = builds[i].diagnostics;
    auto shader = finishShader(prepared, compiled, options, diagnostics);
    const nlohmann::ordered_json inputs =
        stampPaths[i].empty() ? nlohmann::ordered_json() : buildInputRecordsOf(prepared.files, options);
    const std::vector<Diagnostic> warnings = warningsSince(diagnostics, 0);
    // -Werror: a build with warnings fails as one with errors does, before it writes anything.
    if (!shader || (options.warningsAsErrors && !warnings.empty())) return;
    if (!options.shard) {
      TraceSpan span(options.trace, "write", paths[i]);
      const std::string manifestFile = manifestFileName(shader->manifest.source);
      const std::string manifestText = manifest::manifestText(shader->manifest);
      if (!writeOutputs(shader->blobs, shader->extraFiles, manifestFile, manifestText, outputDirectory, diagnostics))
        return;
      if (!stampPaths[i].empty()) {
        // The files read, as they were read: the stamp of this folder and the record for any other.
        writeBuildStamp(stampPaths[i], inputs, outputDirectory, writtenOutputs(*shader, manifestFile, manifestText),
                        warnings);
        writeBuildRecord(recordPaths[i], inputs, *shader, manifestFile, manifestText, warnings);
      }
    }
    BuildResult result;
    result.stats = shader->stats;
    result.dependencies = shader->dependencies;
    builds[i].result = std::move(result);
  };
  runBuildGraph(paths, diagnosticsOf, options, threadsOf(options), steps);
  return builds;
}

std::optional<BuildResult> buildShader(const std::string& path, const CompileOptions& options,
                                       const std::string& outputDirectory, DiagnosticList& diagnostics) {
  std::vector<ShaderBuild> builds = buildShaders({path}, options, outputDirectory);
  diagnostics.append(builds[0].diagnostics);
  return std::move(builds[0].result);
}

}  // namespace prism
