#pragma once
// A variant collection: the (shader, pass, keywords) a set of scenes draws
// with, as `prism collect` writes it and `prism compile --collection` reads it
// (format in docs/COLLECTIONS.md). Shaders are matched by their ShaderLab
// name; the source path is kept for people reading the file.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"

namespace prism {

struct CollectedVariant {
  size_t pass = 0;  // pass index in the shader, as in the manifest
  std::string lightMode;
  std::vector<std::string> keywords;  // as the manifest lists them
};

struct CollectedShader {
  std::string name;    // "Custom/My First Lighting Shader"
  std::string source;  // the .shader file, informative
  // Every material's enabled keywords: the shader_feature combinations that exist.
  std::vector<std::vector<std::string>> materialKeywords;
  // Keep every multi_compile combination (shader_feature ones as the
  // materials enable them), as Unity does for an always-included shader.
  bool allVariants = false;
  std::vector<CollectedVariant> variants;  // in order of first use
};

struct VariantCollection {
  std::vector<std::string> scenes;  // what it was collected from
  std::vector<CollectedShader> shaders;

  const CollectedShader* find(const std::string& shaderName) const;
  CollectedShader& entry(const std::string& shaderName, const std::string& source);
  // Adds without duplicates; keyword order does not matter.
  void addVariant(const std::string& shaderName, const std::string& source, CollectedVariant variant);
  void addMaterialKeywords(const std::string& shaderName, const std::string& source, std::vector<std::string> keywords);
  void merge(const VariantCollection& other);
  size_t variantCount() const;
};

bool sameKeywords(std::vector<std::string> a, std::vector<std::string> b);

nlohmann::ordered_json collectionJson(const VariantCollection& collection);
std::optional<VariantCollection> parseCollection(const std::string& text, const std::string& path,
                                                 DiagnosticList& diagnostics);
std::optional<VariantCollection> readCollection(const std::string& path, DiagnosticList& diagnostics);

}  // namespace prism
