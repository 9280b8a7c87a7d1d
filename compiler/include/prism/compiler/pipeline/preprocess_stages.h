#pragma once
// Step: preprocess every stage job with glslang (includes resolved, #if on
// the job's defines), in parallel, with what glslang 12.0 lacks supplied
// (glslang_compat.h); jobs of one pass and stage with the same defines share
// one preprocessing. Each program is first held to the macro expansion bound
// (macro_expansion_bound.h); the jobs of one past it are not run. Problems are
// reported once, in job order.

#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/stage_jobs.h"
#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism::pipeline {

struct PreprocessInputs {
  const ExpandedShader& shader;
  const std::vector<StageJob>& jobs;
  const std::string& path;  // the .shader file, for messages
  const IncludeResolver& includes;
  unsigned threads = 1;
};

// Per job, its preprocessed text; nullopt where preprocessing failed.
// `textsPreprocessed`, when given, gets how many texts glslang preprocessed.
std::vector<std::optional<std::string>> preprocessStages(const PreprocessInputs& inputs, SourceFileCache& files,
                                                         DiagnosticList& diagnostics,
                                                         size_t* textsPreprocessed = nullptr);

}  // namespace prism::pipeline
