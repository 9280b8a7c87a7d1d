#include "prism/compiler/pipeline/link_stages.h"

#include <algorithm>
#include <map>
#include <set>

#include "prism/compiler/pipeline/reported_once.h"
#include "prism/compiler/reflection.h"
#include "prism/compiler/spirv_tools.h"
#include "prism/manifest/content_hash.h"

namespace prism::pipeline {
namespace {

std::string descriptorSignature(const StageReflection& r) {
  std::string s;
  for (const UniformBuffer& b : r.uniformBuffers)
    s += "u" + std::to_string(b.set) + "." + std::to_string(b.binding) + ":" + std::to_string(b.size) + ";";
  for (const TextureBinding& t : r.textures)
    s += "t" + std::to_string(t.set) + "." + std::to_string(t.binding) + ":" + t.dimension + ":" + t.name + ";";
  for (const StorageBuffer& b : r.storageBuffers)
    s += "b" + std::to_string(b.set) + "." + std::to_string(b.binding) + ":" + b.name + ";";
  for (const TextureBinding& t : r.images)
    s += "i" + std::to_string(t.set) + "." + std::to_string(t.binding) + ":" + t.dimension + ":" + t.name + ";";
  for (const TextureBinding& t : r.samplers)
    s += "s" + std::to_string(t.set) + "." + std::to_string(t.binding) + ":" + t.name + ";";
  return s;
}

std::set<uint32_t> inputLocations(const StageReflection& fragment) {
  std::set<uint32_t> locations;
  for (const StageVariable& in : fragment.inputs) locations.insert(in.location);
  return locations;
}

bool writesUnconsumed(const StageReflection& vertex, const std::set<uint32_t>& consumed) {
  return std::any_of(vertex.outputs.begin(), vertex.outputs.end(),
                     [&](const StageVariable& out) { return !consumed.count(out.location); });
}

// The vertex program without the outputs outside `consumed`, once per
// program and set of locations; its hash, or "" after an error.
class OutputTrimmer {
 public:
  OutputTrimmer(std::map<std::string, TrimmedBlob>& blobs, const SourceLocation& at, DiagnosticList& diagnostics)
      : blobs_(blobs), at_(at), diagnostics_(diagnostics) {}

  std::string trimmed(const CompiledProgram& vertex, const std::string& programKey, const std::set<uint32_t>& consumed) {
    auto [done, inserted] = hashes_.try_emplace({vertex.hash, consumed});
    if (!inserted) return done->second;
    std::optional<std::vector<uint32_t>> spirv = dropUnconsumedOutputs(vertex.result->spirv, consumed, at_, diagnostics_);
    if (!spirv || !validateSpirv(*spirv, at_, diagnostics_)) return "";
    CompileCache::Entry entry{std::move(*spirv), vertex.result->reflection, vertex.result->warnings,
                              vertex.result->sourceDigest};
    std::vector<StageVariable>& outputs = entry.reflection.outputs;
    outputs.erase(std::remove_if(outputs.begin(), outputs.end(),
                                 [&](const StageVariable& out) { return !consumed.count(out.location); }),
                  outputs.end());
    std::string key = programKey + "\nwithout the outputs outside locations";
    for (uint32_t location : consumed) key += " " + std::to_string(location);
    done->second = sha256Hex(spirvBytes(entry.spirv));
    blobs_.emplace(done->second, TrimmedBlob{std::move(entry), sha256Hex(key)});
    return done->second;
  }

 private:
  std::map<std::string, TrimmedBlob>& blobs_;
  const SourceLocation& at_;
  DiagnosticList& diagnostics_;
  std::map<std::pair<std::string, std::set<uint32_t>>, std::string> hashes_;
};

}  // namespace

LinkedStages linkStages(const LinkInputs& inputs, const CompileOptions& options, DiagnosticList& diagnostics) {
  std::map<StageKey, size_t> uniqueOf;
  for (size_t i = 0; i < inputs.jobs.size(); ++i) uniqueOf[inputs.jobs[i].key] = inputs.deduped.programOfJob[i];

  LinkedStages result;
  result.passes.resize(inputs.shader.passes.size());
  std::vector<LinkedPass>& linked = result.passes;
  for (size_t p = 0; p < inputs.shader.passes.size(); ++p) {
    if (!inputs.shader.programs[p]) continue;
    const PassVariants& pass = inputs.shader.passes[p];
    const SourceLocation& at = pass.pass->program->location;
    OutputTrimmer trimmer(result.trimmedVertexBlobs, at, diagnostics);
    std::set<std::string> layouts;
    for (size_t v = 0; v < pass.variants.variants.size(); ++v) {
      // planStageJobs made both stages of every variant of a pass with a program.
      const size_t vertexProgram = uniqueOf[{p, v, ShaderStage::Vertex}];
      const CompiledProgram& vertex = inputs.compiled.programs[vertexProgram];
      const CompiledProgram& fragment = inputs.compiled.programs[uniqueOf[{p, v, ShaderStage::Fragment}]];
      const variants::VariantKey& key = pass.variants.variants[v];
      for (const std::string& problem :
           stageInterfaceMismatches(vertex.result->reflection, fragment.result->reflection)) {
        diagnostics.error(at, problem);
        diagnostics.note(at, "in " + describePass(pass) + ", variant " + variants::describeVariant(key, pass.variants.space));
      }
      layouts.insert(descriptorSignature(vertex.result->reflection) + "|" +
                     descriptorSignature(fragment.result->reflection));
      const std::set<uint32_t> consumed = inputLocations(fragment.result->reflection);
      const std::string vertexBlob =
          writesUnconsumed(vertex.result->reflection, consumed)
              ? trimmer.trimmed(vertex, inputs.deduped.programs[vertexProgram].key, consumed)
              : vertex.hash;
      linked[p].variants.push_back({key.names(pass.variants.space), vertexBlob, fragment.hash});
    }
    linked[p].descriptorLayouts = layouts.size();
    if (layouts.size() > 1 && options.noteDescriptorLayouts)
      diagnostics.note(at, describePass(pass) + ": its variants need " + std::to_string(layouts.size()) +
                               " different descriptor layouts");
  }
  return result;
}

std::vector<LinkedPass> unlinkedPasses(const ExpandedShader& shader) {
  std::vector<LinkedPass> linked(shader.passes.size());
  for (size_t p = 0; p < shader.passes.size(); ++p) {
    if (!shader.programs[p]) continue;
    const variants::VariantSet& set = shader.passes[p].variants;
    for (const variants::VariantKey& key : set.variants) linked[p].variants.push_back({key.names(set.space), "", ""});
  }
  return linked;
}

}  // namespace prism::pipeline
