#include "prism/compiler/pipeline/preprocess_stages.h"

#include <map>
#include <string_view>
#include <tuple>

#include "prism/compiler/macro_expansion_bound.h"
#include "prism/compiler/optional_declarations.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/glslang_compat.h"
#include "prism/compiler/pipeline/reported_once.h"

namespace prism::pipeline {

StagePreprocessing::StagePreprocessing(const PreprocessInputs& inputs, SourceFileCache& files,
                                       DiagnosticList& diagnostics)
    : inputs_(inputs), files_(files) {
  // The expansion bound once per program (the variants' defines are keywords
  // set to 1, which change nothing it counts), before glslang sees any of them.
  for (const StageJob& job : inputs.jobs) {
    if (withinBound_.count(job.key.pass)) continue;
    const PassProgram& program = *inputs.shader.programs[job.key.pass];
    withinBound_[job.key.pass] = checkMacroExpansion(glslangCompatPreamble() + job.preamble, program.text,
                                                     inputs.path, inputs.includes, files, diagnostics);
  }
  // Jobs of one pass and stage with the same predefined macros preprocess to
  // the same text (a `_fragment` keyword changes nothing in the vertex stage):
  // each distinct set is preprocessed once.
  groupOf_.resize(inputs.jobs.size());
  std::map<std::tuple<size_t, ShaderStage, std::string_view>, size_t> groups;
  for (size_t i = 0; i < inputs.jobs.size(); ++i) {
    const StageJob& job = inputs.jobs[i];
    const auto [it, added] = groups.emplace(std::make_tuple(job.key.pass, job.key.stage, std::string_view(job.preamble)),
                                            firstOfGroup_.size());
    if (added) firstOfGroup_.push_back(i);
    groupOf_[i] = it->second;
  }
  texts_.resize(firstOfGroup_.size());
  problems_.resize(firstOfGroup_.size());
}

size_t StagePreprocessing::textsPreprocessed() const {
  size_t count = 0;
  for (size_t first : firstOfGroup_) count += withinBound_.at(inputs_.jobs[first].key.pass) ? 1 : 0;
  return count;
}

void StagePreprocessing::run(size_t group) {
  const StageJob& job = inputs_.jobs[firstOfGroup_[group]];
  if (!withinBound_.at(job.key.pass)) return;
  const PassProgram& program = *inputs_.shader.programs[job.key.pass];
  const StageSource source{job.key.stage, program.entryPoint(job.key.stage), program.text,
                           glslangCompatPreamble() + job.preamble, inputs_.path};
  std::optional<std::string>& text = texts_[group];
  text = preprocessStage(source, inputs_.includes, files_, problems_[group]);
  if (text)
    *text = blankUnityPragmas(privatizeAssignedUniforms(dropUnreachedOptionalDeclarations(*text, source.entryPoint)));
}

std::vector<std::optional<std::string>> StagePreprocessing::finish(DiagnosticList& diagnostics) {
  ReportedOnce reported;
  for (size_t g = 0; g < firstOfGroup_.size(); ++g) {
    const StageKey& key = inputs_.jobs[firstOfGroup_[g]].key;
    const PassVariants& pass = inputs_.shader.passes[key.pass];
    const std::string variantText = variants::describeVariant(pass.variants.variants[key.variant], pass.variants.space);
    reported.append(problems_[g], diagnostics, stageNote(pass, key.stage, variantText));
  }
  std::vector<std::optional<std::string>> preprocessed(inputs_.jobs.size());
  for (size_t i = 0; i < inputs_.jobs.size(); ++i)
    if (firstOfGroup_[groupOf_[i]] == i) preprocessed[i] = std::move(texts_[groupOf_[i]]);
  for (size_t i = 0; i < inputs_.jobs.size(); ++i)
    if (!preprocessed[i]) preprocessed[i] = preprocessed[firstOfGroup_[groupOf_[i]]];
  return preprocessed;
}

std::vector<std::optional<std::string>> preprocessStages(const PreprocessInputs& inputs, SourceFileCache& files,
                                                         DiagnosticList& diagnostics, size_t* textsPreprocessed) {
  StagePreprocessing step(inputs, files, diagnostics);
  if (textsPreprocessed) *textsPreprocessed = step.textsPreprocessed();
  parallelFor(step.groupCount(), inputs.threads, [&](size_t g) { step.run(g); });
  return step.finish(diagnostics);
}

}  // namespace prism::pipeline
