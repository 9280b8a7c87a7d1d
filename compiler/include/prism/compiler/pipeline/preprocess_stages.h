#pragma once
// Step: preprocess every stage job with glslang (includes resolved, #if on
// the job's defines), in parallel, with what glslang 12.0 lacks supplied
// (glslang_compat.h); jobs of one pass and stage with the same defines share
// one preprocessing. Each program is first held to the macro expansion bound
// (macro_expansion_bound.h); the jobs of one past it are not run. Problems are
// reported once, in job order.

#include <map>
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

// The step in pieces, for a pool that runs them beside other work: the
// constructor holds each program to the bound and groups the jobs, run(g)
// preprocesses group g (from any thread, groups in any order), and finish()
// gathers the texts and reports the problems in job order.
class StagePreprocessing {
 public:
  StagePreprocessing(const PreprocessInputs& inputs, SourceFileCache& files, DiagnosticList& diagnostics);
  size_t groupCount() const { return firstOfGroup_.size(); }
  void run(size_t group);
  // Per job, its preprocessed text; nullopt where preprocessing failed.
  std::vector<std::optional<std::string>> finish(DiagnosticList& diagnostics);
  // How many texts glslang preprocessed.
  size_t textsPreprocessed() const;

 private:
  const PreprocessInputs& inputs_;
  SourceFileCache& files_;
  std::map<size_t, bool> withinBound_;  // by pass
  std::vector<size_t> groupOf_, firstOfGroup_;
  std::vector<std::optional<std::string>> texts_;
  std::vector<DiagnosticList> problems_;
};

// The whole step on inputs.threads threads.
// `textsPreprocessed`, when given, gets how many texts glslang preprocessed.
std::vector<std::optional<std::string>> preprocessStages(const PreprocessInputs& inputs, SourceFileCache& files,
                                                         DiagnosticList& diagnostics,
                                                         size_t* textsPreprocessed = nullptr);

}  // namespace prism::pipeline
