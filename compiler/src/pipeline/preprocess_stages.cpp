#include "prism/compiler/pipeline/preprocess_stages.h"

#include "prism/compiler/optional_declarations.h"
#include "prism/compiler/parallel.h"
#include "prism/compiler/pipeline/glslang_compat.h"
#include "prism/compiler/pipeline/reported_once.h"

namespace prism::pipeline {

std::vector<std::optional<std::string>> preprocessStages(const PreprocessInputs& inputs, SourceFileCache& files,
                                                         DiagnosticList& diagnostics) {
  std::vector<std::optional<std::string>> preprocessed(inputs.jobs.size());
  std::vector<DiagnosticList> problems(inputs.jobs.size());
  parallelFor(inputs.jobs.size(), inputs.threads, [&](size_t i) {
    const StageJob& job = inputs.jobs[i];
    const PassProgram& program = *inputs.shader.programs[job.key.pass];
    const StageSource source{job.key.stage, program.entryPoint(job.key.stage), program.text,
                             glslangCompatPreamble() + job.preamble, inputs.path};
    preprocessed[i] = preprocessStage(source, inputs.includes, files, problems[i]);
    if (preprocessed[i])
      *preprocessed[i] = privatizeAssignedUniforms(dropUnreachedOptionalDeclarations(*preprocessed[i], source.entryPoint));
  });
  ReportedOnce reported;
  for (size_t i = 0; i < inputs.jobs.size(); ++i) {
    const StageKey& key = inputs.jobs[i].key;
    const PassVariants& pass = inputs.shader.passes[key.pass];
    const std::string variantText = variants::describeVariant(pass.variants.variants[key.variant], pass.variants.space);
    reported.append(problems[i], diagnostics, stageNote(pass, key.stage, variantText));
  }
  return preprocessed;
}

}  // namespace prism::pipeline
