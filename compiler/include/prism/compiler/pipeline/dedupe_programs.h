#pragma once
// Step: identical preprocessed text of one stage with one entry point is one
// program, so a fragment-only keyword never recompiles the vertex stage. The
// key that decides "identical" is also the compile cache's key.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/stage_jobs.h"

namespace prism::pipeline {

struct UniqueProgram {
  size_t firstJob = 0;  // the job whose text and stage it compiles
  size_t jobCount = 0;  // jobs that share it
  std::string key;      // programKey of its text
};

struct DedupedPrograms {
  std::vector<UniqueProgram> programs;  // in order of first use: deterministic
  std::vector<size_t> programOfJob;     // per job, its index in `programs`
};

// Every job must have preprocessed (the orchestrator stops at errors first).
DedupedPrograms dedupePrograms(const ExpandedShader& shader, const std::vector<StageJob>& jobs,
                               const std::vector<std::optional<std::string>>& preprocessed,
                               const CompileOptions& options);

// SHA-256 of everything that decides a program's SPIR-V: tool versions,
// optimization and strip options, precision, stage, entry point, text.
std::string programKey(ShaderStage stage, const std::string& entryPoint, const std::string& preprocessed,
                       const CompileOptions& options);

}  // namespace prism::pipeline
