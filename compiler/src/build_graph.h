#pragma once
// The steps of every shader of a build on one pool of threads (task_pool.h),
// each step as soon as its inputs are ready: a shader's preprocessing as soon
// as it is parsed, its programs as soon as it is deduplicated, its finish as
// soon as its programs are compiled. No step waits for an unrelated shader,
// so the threads stay busy from the first parse to the last write.
//
// A program that several shaders share is compiled once. What a shader
// reports and counts never depends on timing: a shared program counts as
// compiled in the first shader (in the order given) that has it, and a
// shader is finished only once every shader before it is deduplicated, so
// that the first one is known.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/compile_options.h"
#include "prism/compiler/pipeline/compile_programs.h"
#include "prism/compiler/pipeline/dedupe_programs.h"
#include "prism/compiler/pipeline/parse_and_expand.h"
#include "prism/compiler/pipeline/preprocess_stages.h"
#include "prism/compiler/pipeline/stage_jobs.h"
#include "prism/compiler/source_files.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

// One shader on its way through the steps; its inputs refer into it.
struct ShaderInFlight {
  std::string path;
  DiagnosticList* diagnostics = nullptr;
  std::chrono::steady_clock::time_point start;
  SourceFileCache files;
  std::optional<pipeline::ExpandedShader> shader;
  std::vector<pipeline::StageJob> jobs;
  std::optional<pipeline::PreprocessInputs> preprocessInputs;
  std::optional<pipeline::StagePreprocessing> preprocessing;
  std::atomic<size_t> groupsLeft{0};
  std::vector<std::optional<std::string>> preprocessed;  // only each unique program's first job's text is kept
  size_t textsPreprocessed = 0;
  pipeline::DedupedPrograms deduped;
  std::optional<pipeline::CompileProgramsInputs> inputs;
};

struct BuildGraphSteps {
  // First, for shader i: whether it needs building at all (false: it is up to
  // date, or was written from its build record, or failed; its ShaderBuild says which).
  std::function<bool(size_t i)> begin;
  // Last, for a shader whose programs all compiled without error: link, write.
  std::function<void(size_t i, ShaderInFlight& shader, const pipeline::CompiledPrograms& programs)> finish;
};

// Runs the steps for every path on `threads` threads; shader i's problems go
// to *diagnostics[i]. Returns when all are done.
void runBuildGraph(const std::vector<std::string>& paths, const std::vector<DiagnosticList*>& diagnostics,
                   const CompileOptions& options, unsigned threads, const BuildGraphSteps& steps);

}  // namespace prism
