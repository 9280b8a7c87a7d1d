#pragma once
// Step: each unique program once, in parallel: from the cache, else glslang,
// SPIRV-Tools optimization, SPIRV-Cross reflection, stripping and spirv-val.
// Problems are reported once, with the first variant that hit them.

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
  bool cacheHit = false;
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
  unsigned threads = 1;
};

CompiledPrograms compilePrograms(const CompileProgramsInputs& inputs, const CompileOptions& options,
                                 SourceFileCache& files, DiagnosticList& diagnostics);

// The SPIR-V words as bytes, as they are hashed and written.
std::string spirvBytes(const std::vector<uint32_t>& spirv);

}  // namespace prism::pipeline
