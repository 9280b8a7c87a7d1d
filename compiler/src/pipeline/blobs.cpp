#include "prism/compiler/pipeline/blobs.h"

namespace prism::pipeline {

std::map<std::string, CompileCache::Entry> collectBlobs(const CompiledPrograms& compiled) {
  std::map<std::string, CompileCache::Entry> blobs;
  for (const CompiledProgram& program : compiled.programs)
    if (program.result) blobs.emplace(program.hash, *program.result);
  return blobs;
}

}  // namespace prism::pipeline
