#include "prism/compiler/pipeline/compile_programs.h"

#include <algorithm>
#include <chrono>
#include <mutex>

#include "prism/manifest/content_hash.h"
#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/reported_once.h"
#include "prism/compiler/reflection.h"
#include "prism/compiler/spirv_tools.h"

namespace prism::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

std::optional<CompileCache::Entry> compileProgram(const std::string& preprocessed, ShaderStage stage,
                                                  const std::string& entry, const SourceLocation& at,
                                                  const CompileOptions& options, SourceFileCache& files,
                                                  DiagnosticList& diagnostics) {
  auto spirv = compileStage(preprocessed, stage, entry, at.file, files, diagnostics, options.halfPrecision);
  if (!spirv || diagnostics.hasErrors()) return std::nullopt;
  auto optimized = optimizeSpirv(*spirv, options.optimize, at, diagnostics);
  if (!optimized) return std::nullopt;
  // Reflect before stripping: the HLSL semantics live in decorations the strip removes.
  auto reflection = reflectSpirv(*optimized, at, diagnostics);
  if (!reflection) return std::nullopt;
  auto stripped = stripSpirv(*optimized, options.stripDebugInfo, at, diagnostics);
  if (!stripped || !validateSpirv(*stripped, at, diagnostics)) return std::nullopt;
  return CompileCache::Entry{std::move(*stripped), std::move(*reflection)};
}

}  // namespace

std::string spirvBytes(const std::vector<uint32_t>& spirv) {
  return std::string(reinterpret_cast<const char*>(spirv.data()), spirv.size() * 4);
}

CompiledPrograms compilePrograms(const CompileProgramsInputs& inputs, const CompileOptions& options,
                                 SourceFileCache& files, DiagnosticList& diagnostics) {
  const std::vector<UniqueProgram>& unique = inputs.deduped.programs;
  CompiledPrograms out;
  out.programs.resize(unique.size());
  std::vector<DiagnosticList> problems(unique.size());
  std::optional<CompileCache> cache;
  if (options.cacheDirectory) cache.emplace(*options.cacheDirectory);
  std::mutex progressMutex;
  size_t done = 0;
  parallelFor(unique.size(), inputs.threads, [&](size_t u) {
    CompiledProgram& program = out.programs[u];
    const StageKey& job = inputs.jobs[unique[u].firstJob].key;
    const PassVariants& pass = inputs.shader.passes[job.pass];
    const Clock::time_point start = Clock::now();
    if (cache) program.result = cache->load(unique[u].key);
    program.cacheHit = program.result.has_value();
    if (program.result) {
      for (const Diagnostic& d : program.result->warnings) problems[u].add(d);
    } else {
      program.result = compileProgram(*inputs.preprocessed[unique[u].firstJob], job.stage,
                                      inputs.shader.programs[job.pass]->entryPoint(job.stage),
                                      pass.pass->program->location, options, files, problems[u]);
      if (program.result) program.result->warnings = problems[u].items();
      if (program.result && cache) cache->store(unique[u].key, *program.result);
    }
    program.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (program.result) program.hash = sha256Hex(spirvBytes(program.result->spirv));
    if (options.progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      options.progress(++done, unique.size());
    }
  });
  ReportedOnce reported;
  for (size_t u = 0; u < unique.size(); ++u) {
    const StageKey& job = inputs.jobs[unique[u].firstJob].key;
    const PassVariants& pass = inputs.shader.passes[job.pass];
    std::string variantText = variants::describeVariant(pass.variants.variants[job.variant], pass.variants.space);
    if (unique[u].jobCount > 1) variantText += " (and " + std::to_string(unique[u].jobCount - 1) + " more)";
    ShaderStage stage = job.stage;
    const auto firstError = std::find_if(problems[u].begin(), problems[u].end(),
                                         [](const Diagnostic& d) { return d.severity == Severity::Error; });
    if (firstError != problems[u].end() && inputs.preprocessed[unique[u].firstJob]) {
      const PassProgram& program = *inputs.shader.programs[job.pass];
      stage = stageHolding(*inputs.preprocessed[unique[u].firstJob], program.vertexEntry, program.fragmentEntry,
                           firstError->location)
                  .value_or(job.stage);
    }
    reported.append(problems[u], diagnostics, stageNote(pass, stage, variantText));
  }
  out.corruptCacheEntries = cache ? cache->corruptEntriesFound() : 0;
  return out;
}

}  // namespace prism::pipeline
