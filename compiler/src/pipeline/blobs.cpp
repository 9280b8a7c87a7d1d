#include "prism/compiler/pipeline/blobs.h"

#include <set>

namespace prism::pipeline {

std::map<std::string, CompileCache::Entry> collectBlobs(const CompiledPrograms& compiled, const LinkedStages& linked) {
  std::set<std::string> used;
  for (const LinkedPass& pass : linked.passes)
    for (const LinkedVariant& variant : pass.variants) used.insert({variant.vertexBlob, variant.fragmentBlob});
  std::map<std::string, CompileCache::Entry> blobs;
  for (const CompiledProgram& program : compiled.programs)
    if (program.result && used.count(program.hash)) blobs.emplace(program.hash, *program.result);
  for (const auto& [hash, trimmed] : linked.trimmedVertexBlobs) blobs.emplace(hash, trimmed.entry);
  return blobs;
}

}  // namespace prism::pipeline
