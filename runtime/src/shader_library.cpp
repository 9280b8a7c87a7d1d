#include "prism/runtime/shader_library.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "prism/compiler/content_hash.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace prism::runtime {
namespace {

using BlobSource = std::function<std::optional<std::vector<uint32_t>>(const std::string& hash)>;

variants::StageMask stagesFromName(const std::string& name) {
  if (name == "vertex") return variants::StageMask::Vertex;
  if (name == "fragment") return variants::StageMask::Fragment;
  if (name == "none") return variants::StageMask::None;
  return variants::StageMask::All;
}

// Rebuilds the keyword space and variant keys so the keyword model's
// selection works on a loaded manifest exactly as on a compiled one.
void readKeywordSpace(const json& pass, LoadedPass& out) {
  for (const json& set : pass.at("keywordSets")) {
    variants::KeywordDeclaration& d = out.keywordSpace.declarations.emplace_back();
    d.kind = set.at("kind") == "shader_feature" ? variants::DeclarationKind::ShaderFeature
                                                : variants::DeclarationKind::MultiCompile;
    d.stages = stagesFromName(set.at("stages").get<std::string>());
    d.pragma = set.at("pragma").get<std::string>();
    for (const json& option : set.at("options"))
      d.options.push_back(variants::isNoKeyword(option.get<std::string>()) ? "" : option.get<std::string>());
  }
  for (const json& k : pass.at("keywords"))
    out.keywordSpace.space.add(k.at("name").get<std::string>(), stagesFromName(k.at("stages").get<std::string>()));
  for (const json& v : pass.at("variants")) {
    LoadedVariant variant;
    variant.keywords = v.at("keywords").get<std::vector<std::string>>();
    variant.vertexBlob = v.at("vertex").get<std::string>();
    variant.fragmentBlob = v.at("fragment").get<std::string>();
    variants::VariantKey key;
    for (const std::string& k : variant.keywords)
      if (auto id = out.keywordSpace.space.find(k)) key.enable(*id);
    out.keywordSpace.variants.push_back(key);
    out.variants.push_back(std::move(variant));
  }
}

std::optional<LoadedShader> fromJson(const json& manifest, const std::string& where, const BlobSource& blobs,
                                     DiagnosticList& diagnostics) {
  try {
    if (manifest.at("format") != "prism-manifest" || manifest.at("formatVersion") != 1)
      throw std::runtime_error("not a version 1 Prism manifest");
    LoadedShader shader;
    shader.name = manifest.at("shader").get<std::string>();
    shader.source = manifest.at("source").get<std::string>();
    shader.colorSpace = manifest.at("options").at("colorSpace").get<std::string>();
    shader.properties = manifest.at("properties");
    for (const json& p : manifest.at("passes")) {
      LoadedPass pass;
      pass.index = p.at("index").get<size_t>();
      pass.name = p.at("name").get<std::string>();
      pass.lightMode = p.at("lightMode").is_null() ? "" : p.at("lightMode").get<std::string>();
      pass.renderState = p.at("renderState");
      pass.hasProgram = !p.at("entryPoints").at("vertex").get<std::string>().empty();
      if (p.contains("variants")) readKeywordSpace(p, pass);
      shader.passes.push_back(std::move(pass));
    }
    for (const auto& [hash, blob] : manifest.at("blobs").items()) {
      std::string error;
      auto reflection = reflectionFromJson(blob.at("reflection"), error);
      if (!reflection) throw std::runtime_error("blob " + hash + ": " + error);
      auto spirv = blobs(hash);
      if (!spirv) throw std::runtime_error("blob " + hash + " is missing or does not match its hash");
      shader.blobs[hash] = {std::move(*spirv), std::move(*reflection)};
    }
    return shader;
  } catch (const std::exception& e) {
    diagnostics.error({where, 0, 0}, std::string("cannot load manifest: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace

const LoadedPass* LoadedShader::passWithLightMode(const std::string& lightMode) const {
  for (const LoadedPass& pass : passes)
    if (pass.lightMode == lightMode && pass.hasProgram) return &pass;
  return nullptr;
}

std::optional<LoadedShader> loadManifest(const std::string& manifestPath, DiagnosticList& diagnostics) {
  std::ifstream in(manifestPath);
  if (!in) {
    diagnostics.error({manifestPath, 0, 0}, "cannot open manifest");
    return std::nullopt;
  }
  json manifest;
  try {
    manifest = json::parse(in);
  } catch (const std::exception& e) {
    diagnostics.error({manifestPath, 0, 0}, std::string("invalid manifest JSON: ") + e.what());
    return std::nullopt;
  }
  const fs::path folder = fs::path(manifestPath).parent_path();
  const BlobSource readBlob = [&](const std::string& hash) -> std::optional<std::vector<uint32_t>> {
    std::ifstream file(folder / blobFileName(hash), std::ios::binary);
    if (!file) return std::nullopt;
    std::ostringstream bytes;
    bytes << file.rdbuf();
    const std::string data = bytes.str();
    if (data.size() % 4 != 0 || sha256Hex(data) != hash) return std::nullopt;  // blobs are trusted only by hash
    std::vector<uint32_t> words(data.size() / 4);
    std::memcpy(words.data(), data.data(), data.size());
    return words;
  };
  return fromJson(manifest, manifestPath, readBlob, diagnostics);
}

std::optional<LoadedShader> compileAndLoad(const std::string& shaderPath, const CompileOptions& options,
                                           DiagnosticList& diagnostics) {
  auto compiled = compileShader(shaderPath, options, diagnostics);
  if (!compiled) return std::nullopt;
  const BlobSource memory = [&](const std::string& hash) -> std::optional<std::vector<uint32_t>> {
    auto it = compiled->blobs.find(hash);
    if (it == compiled->blobs.end()) return std::nullopt;
    return it->second;
  };
  return fromJson(json::parse(manifestJson(compiled->manifest).dump()), shaderPath, memory, diagnostics);
}

std::optional<LoadedShader> loadKeywordModel(const std::string& shaderPath, const CompileOptions& options,
                                             DiagnosticList& diagnostics) {
  auto expanded = expandShaderFile(shaderPath, options, diagnostics);
  if (!expanded) return std::nullopt;
  const BlobSource none = [](const std::string&) -> std::optional<std::vector<uint32_t>> { return std::nullopt; };
  return fromJson(json::parse(manifestJson(expanded->manifest).dump()), shaderPath, none, diagnostics);
}

const LoadedShader* ShaderCache::get(const std::string& shaderPath, DiagnosticList& diagnostics) {
  if (auto it = shaders_.find(shaderPath); it != shaders_.end()) return it->second.get();
  std::optional<LoadedShader> loaded =
      load_ == Load::KeywordModelOnly ? loadKeywordModel(shaderPath, options_, diagnostics)
      : manifestDirectory_
          ? loadManifest((fs::path(*manifestDirectory_) / manifestFileName(shaderPath)).string(), diagnostics)
          : compileAndLoad(shaderPath, options_, diagnostics);
  auto& slot = shaders_[shaderPath];
  if (loaded) slot = std::make_unique<LoadedShader>(std::move(*loaded));
  return slot.get();
}

}  // namespace prism::runtime
