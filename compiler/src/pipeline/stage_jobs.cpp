#include "prism/compiler/pipeline/stage_jobs.h"

#include "prism/compiler/pipeline/unity_defines.h"

namespace prism::pipeline {
namespace {

const ShaderStage kStages[] = {ShaderStage::Vertex, ShaderStage::Fragment};

StageDefineInputs defineInputs(const PassVariants& pass, const PassProgram& program, const variants::VariantKey& key,
                               ShaderStage stage, const CompileOptions& options) {
  StageDefineInputs inputs;
  inputs.stage = stage;
  inputs.target = program.target;
  inputs.colorSpace = options.colorSpace;
  inputs.halfPrecision = options.halfPrecision;
  inputs.profile = &unityProfileOf(options);
  inputs.tier = options.tier;
  inputs.edits = options.macroEdits;
  const variants::VariantSet& set = pass.variants;
  const variants::StageMask mask =
      stage == ShaderStage::Vertex ? variants::StageMask::Vertex : variants::StageMask::Fragment;
  inputs.keywords = key.forStage(set.space, mask).names(set.space);
  return inputs;
}

}  // namespace

std::vector<StageJob> planStageJobs(const ExpandedShader& shader, const CompileOptions& options) {
  std::vector<StageJob> jobs;
  for (size_t p = 0; p < shader.passes.size(); ++p) {
    if (!shader.programs[p]) continue;
    const PassVariants& pass = shader.passes[p];
    for (size_t v = 0; v < pass.variants.variants.size(); ++v)
      for (ShaderStage stage : kStages) {
        const StageDefineInputs inputs = defineInputs(pass, *shader.programs[p], pass.variants.variants[v], stage, options);
        jobs.push_back({{p, v, stage}, definePreamble(unityPredefinedMacros(inputs))});
      }
  }
  return jobs;
}

}  // namespace prism::pipeline
