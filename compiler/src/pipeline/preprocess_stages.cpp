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

std::vector<std::optional<std::string>> preprocessStages(const PreprocessInputs& inputs, SourceFileCache& files,
                                                         DiagnosticList& diagnostics, size_t* textsPreprocessed) {
  // The expansion bound once per program (the variants' defines are keywords
  // set to 1, which change nothing it counts), before glslang sees any of them.
  std::map<size_t, bool> withinBound;
  for (const StageJob& job : inputs.jobs) {
    if (withinBound.count(job.key.pass)) continue;
    const PassProgram& program = *inputs.shader.programs[job.key.pass];
    withinBound[job.key.pass] = checkMacroExpansion(glslangCompatPreamble() + job.preamble, program.text, inputs.path,
                                                    inputs.includes, files, diagnostics);
  }
  // Jobs of one pass and stage with the same predefined macros preprocess to
  // the same text (a `_fragment` keyword changes nothing in the vertex stage):
  // each distinct set is preprocessed once.
  std::vector<size_t> groupOf(inputs.jobs.size());
  std::vector<size_t> firstOfGroup;
  std::map<std::tuple<size_t, ShaderStage, std::string_view>, size_t> groups;
  for (size_t i = 0; i < inputs.jobs.size(); ++i) {
    const StageJob& job = inputs.jobs[i];
    const auto [it, added] = groups.emplace(std::make_tuple(job.key.pass, job.key.stage, std::string_view(job.preamble)),
                                            firstOfGroup.size());
    if (added) firstOfGroup.push_back(i);
    groupOf[i] = it->second;
  }
  std::vector<std::optional<std::string>> texts(firstOfGroup.size());
  if (textsPreprocessed) {
    *textsPreprocessed = 0;
    for (size_t first : firstOfGroup) *textsPreprocessed += withinBound.at(inputs.jobs[first].key.pass) ? 1 : 0;
  }
  std::vector<DiagnosticList> problems(firstOfGroup.size());
  parallelFor(firstOfGroup.size(), inputs.threads, [&](size_t g) {
    const StageJob& job = inputs.jobs[firstOfGroup[g]];
    if (!withinBound.at(job.key.pass)) return;
    const PassProgram& program = *inputs.shader.programs[job.key.pass];
    const StageSource source{job.key.stage, program.entryPoint(job.key.stage), program.text,
                             glslangCompatPreamble() + job.preamble, inputs.path};
    texts[g] = preprocessStage(source, inputs.includes, files, problems[g]);
    if (texts[g])
      *texts[g] = blankUnityPragmas(
          privatizeAssignedUniforms(dropUnreachedOptionalDeclarations(*texts[g], source.entryPoint)));
  });
  ReportedOnce reported;
  for (size_t g = 0; g < firstOfGroup.size(); ++g) {
    const StageKey& key = inputs.jobs[firstOfGroup[g]].key;
    const PassVariants& pass = inputs.shader.passes[key.pass];
    const std::string variantText = variants::describeVariant(pass.variants.variants[key.variant], pass.variants.space);
    reported.append(problems[g], diagnostics, stageNote(pass, key.stage, variantText));
  }
  std::vector<std::optional<std::string>> preprocessed(inputs.jobs.size());
  for (size_t i = 0; i < inputs.jobs.size(); ++i)
    preprocessed[i] = firstOfGroup[groupOf[i]] == i ? std::move(texts[groupOf[i]]) : std::nullopt;
  for (size_t i = 0; i < inputs.jobs.size(); ++i)
    if (!preprocessed[i]) preprocessed[i] = preprocessed[firstOfGroup[groupOf[i]]];
  return preprocessed;
}

}  // namespace prism::pipeline
