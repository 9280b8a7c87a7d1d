#include "prism/compiler/pipeline/compile_programs.h"

#include <algorithm>
#include <chrono>

#include "prism/compiler/build_trace.h"
#include "prism/manifest/content_hash.h"
#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/reported_once.h"
#include "prism/compiler/reflection.h"
#include "prism/compiler/remote_cache.h"
#include "prism/compiler/spirv_tools.h"

namespace prism::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

std::optional<CompileCache::Entry> compileProgram(const std::string& preprocessed, ShaderStage stage,
                                                  const std::string& entry, const SourceLocation& at,
                                                  const CompileOptions& options, SourceFileCache& files,
                                                  DiagnosticList& diagnostics) {
  BuildTrace* trace = options.trace;
  std::optional<std::vector<uint32_t>> spirv;
  {
    TraceSpan span(trace, "glslang");
    spirv = compileStage(preprocessed, stage, entry, at.file, files, diagnostics, options.halfPrecision);
  }
  if (!spirv || diagnostics.hasErrors()) return std::nullopt;
  std::optional<std::vector<uint32_t>> optimized;
  {
    TraceSpan span(trace, "optimize");
    optimized = optimizeSpirv(*spirv, options.optimize, at, diagnostics);
  }
  if (!optimized) return std::nullopt;
  // Reflect before stripping: the HLSL semantics live in decorations the strip removes.
  std::optional<StageReflection> reflection;
  {
    TraceSpan span(trace, "reflect");
    reflection = reflectSpirv(*optimized, at, diagnostics);
  }
  if (!reflection) return std::nullopt;
  TraceSpan span(trace, "strip and validate");
  auto stripped = stripSpirv(*optimized, options.stripDebugInfo, at, diagnostics);
  if (!stripped || !validateSpirv(*stripped, at, diagnostics)) return std::nullopt;
  return CompileCache::Entry{std::move(*stripped), std::move(*reflection)};
}

}  // namespace

std::string spirvBytes(const std::vector<uint32_t>& spirv) {
  return std::string(reinterpret_cast<const char*>(spirv.data()), spirv.size() * 4);
}

CompiledProgram obtainProgram(const CompileProgramsInputs& inputs, size_t uniqueIndex, const CompileOptions& options,
                              CompileCache* cache, SourceFileCache& files, DiagnosticList& problems) {
  const UniqueProgram& unique = inputs.deduped.programs[uniqueIndex];
  const StageKey& job = inputs.jobs[unique.firstJob].key;
  const PassVariants& pass = inputs.shader.passes[job.pass];
  const Clock::time_point start = Clock::now();
  const std::string& key = unique.key;
  CompiledProgram program;
  program.otherShard = options.shard && !inShard(key, *options.shard);
  if (program.otherShard) return program;
  const std::string& text = *inputs.preprocessed[unique.firstJob];
  const std::string digest = sourceDigest(text);
  // A cached program with warnings is used only for the very text it was
  // compiled from: its warnings name lines that an edit may have moved.
  auto usable = [&](std::optional<CompileCache::Entry> entry) {
    if (entry && !entry->warnings.empty() && entry->sourceDigest != digest) entry.reset();
    return entry;
  };
  if (cache) program.result = usable(cache->load(key, &program.corruptEntry));
  if (!program.result && options.remoteCache) {
    program.result = usable(options.remoteCache->load(key));
    program.remoteHit = program.result.has_value();
    if (program.result && cache) cache->store(key, *program.result);
  }
  program.cacheHit = program.result.has_value();
  if (program.result) {
    for (const Diagnostic& d : program.result->warnings) problems.add(d);
  } else {
    program.result = compileProgram(text, job.stage, inputs.shader.programs[job.pass]->entryPoint(job.stage),
                                    pass.pass->program->location, options, files, problems);
    if (program.result) {
      program.result->warnings = problems.items();
      program.result->sourceDigest = digest;
    }
    if (program.result && cache) cache->store(key, *program.result);
    if (program.result && options.remoteCache) options.remoteCache->store(key, *program.result);
  }
  program.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (program.result) program.hash = sha256Hex(spirvBytes(program.result->spirv));
  return program;
}

void reportProgramProblems(const CompileProgramsInputs& inputs, std::vector<DiagnosticList>& problems,
                           DiagnosticList& diagnostics) {
  const std::vector<UniqueProgram>& unique = inputs.deduped.programs;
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
}

CompiledPrograms compilePrograms(const CompileProgramsInputs& inputs, const CompileOptions& options,
                                 SourceFileCache& files, DiagnosticList& diagnostics) {
  std::optional<CompileCache> cache;
  if (options.cacheDirectory) cache.emplace(*options.cacheDirectory);
  const size_t count = inputs.deduped.programs.size();
  CompiledPrograms out;
  out.programs.resize(count);
  std::vector<DiagnosticList> problems(count);
  parallelFor(count, inputs.threads, [&](size_t u) {
    out.programs[u] = obtainProgram(inputs, u, options, cache ? &*cache : nullptr, files, problems[u]);
  });
  for (const CompiledProgram& program : out.programs) out.corruptCacheEntries += program.corruptEntry ? 1 : 0;
  reportProgramProblems(inputs, problems, diagnostics);
  return out;
}

}  // namespace prism::pipeline
