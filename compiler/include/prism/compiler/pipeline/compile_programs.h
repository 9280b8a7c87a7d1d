#pragma once
// Step: each unique program once: from the local cache, else the remote
// cache (kept locally), else glslang, SPIRV-Tools optimization, SPIRV-Cross
// reflection, stripping and spirv-val. Problems are reported once, with the
// first variant that hit them.

#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_cache.h"
#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/dedupe_programs.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/stage_jobs.h"
#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

struct CompiledProgram {
  std::optional<CompileCache::Entry> result;  // nullopt when it failed
  std::string hash;                           // SHA-256 of the SPIR-V bytes: the blob's name
  double seconds = 0;
  bool cacheHit = false;   // from the local or the remote cache
  bool remoteHit = false;  // from the remote cache
  bool otherShard = false; // --shard: left to another process, not compiled here
  bool corruptEntry = false;  // the local cache's entry failed its check (and was recompiled)
};

struct CompiledPrograms {
  std::vector<CompiledProgram> programs;  // by index of DedupedPrograms::programs
  size_t corruptCacheEntries = 0;
};

struct CompileProgramsInputs {
  const ExpandedShader& shader;
  const std::vector<StageJob>& jobs;
  const std::vector<std::optional<std::string>>& preprocessed;
  const DedupedPrograms& deduped;
  unsigned threads = 1;  // for compilePrograms
};

// The whole step for one shader: every unique program on inputs.threads
// threads, its problems reported. A build of many shaders runs obtainProgram
// on its own pool instead (build_graph.h).
CompiledPrograms compilePrograms(const CompileProgramsInputs& inputs, const CompileOptions& options,
                                 SourceFileCache& files, DiagnosticList& diagnostics);

// Unique program `unique` of a shader (an index of inputs.deduped.programs):
// from the local cache, else the remote cache, else compiled; a compiled
// program goes to both caches. `problems` gets its warnings and errors.
// Programs are independent: a build runs them on many threads at once.
CompiledProgram obtainProgram(const CompileProgramsInputs& inputs, size_t unique, const CompileOptions& options,
                              CompileCache* cache, SourceFileCache& files, DiagnosticList& problems);

// Each program's problems (by unique program) into `diagnostics`, once, with
// a note naming the stage, pass and first variant that hit them.
void reportProgramProblems(const CompileProgramsInputs& inputs, std::vector<DiagnosticList>& problems,
                           DiagnosticList& diagnostics);

// The SPIR-V words as bytes, as they are hashed and written.
std::string spirvBytes(const std::vector<uint32_t>& spirv);

}  // namespace prism::pipeline
