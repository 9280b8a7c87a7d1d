#pragma once
// The variant manifest: for one shader, its passes with render state and
// keyword space, and per variant the content-addressed blob of each stage.
// Blobs carry their reflection. The JSON form is deterministic: identical
// inputs give byte-identical files.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/compiler/reflection.h"
#include "prism/manifest/manifest_files.h"
#include "prism/manifest/reflection_json.h"
#include "prism/compiler/shaderlab/ast.h"
#include "prism/diagnostics/diagnostic.h"
#include "prism/variants/expansion.h"

namespace prism {

struct ManifestBlob {
  std::string hash;  // SHA-256 of the SPIR-V bytes; the file is blobs/<hash>.spv
  uint64_t bytes = 0;
  StageReflection reflection;
};

struct ManifestVariant {
  std::vector<std::string> keywords;
  std::string vertexBlob, fragmentBlob;  // hashes
};

struct ManifestPass {
  size_t index = 0;
  size_t subShader = 0;
  const shaderlab::Pass* source = nullptr;  // name, tags, state; valid while the AST lives
  std::string vertexEntry, fragmentEntry, target;
  const variants::VariantSet* keywordSpace = nullptr;
  std::vector<ManifestVariant> variants;
  size_t descriptorLayouts = 0;  // distinct descriptor layouts among the variants
  std::optional<size_t> strippedVariants;  // set when built from a variant collection
};

struct ManifestOptions {
  std::string optimize;
  bool stripDebugInfo = false;
  std::string colorSpace;
  bool halfPrecision = false;  // written only when set
};

struct Manifest {
  std::string shader;
  std::string source;
  const shaderlab::Shader* ast = nullptr;
  ManifestOptions options;
  std::vector<ManifestPass> passes;
  std::map<std::string, ManifestBlob> blobs;  // by hash
};

nlohmann::ordered_json manifestJson(const Manifest& manifest);

}  // namespace prism
