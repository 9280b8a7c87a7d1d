#include "prism/runtime/shader_library.h"

#include <cstring>
#include <filesystem>
#include <functional>

#include "prism/compiler/content_hash.h"
#include "prism/compiler/source_files.h"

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
    shader.halfPrecision = manifest.at("options").value("halfPrecision", false);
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
  auto text = readSourceFile(manifestPath, diagnostics);
  if (!text) return std::nullopt;
  const fs::path folder = fs::path(manifestPath).parent_path();
  const BlobLookup besideIt = [&](const std::string& hash) {
    DiagnosticList unread;  // a missing blob is reported by the loader, with its hash
    return readSourceFile((folder / blobFileName(hash)).string(), unread);
  };
  return loadManifestText(*text, manifestPath, besideIt, diagnostics);
}

std::optional<LoadedShader> loadManifestText(std::string_view manifestJson, const std::string& where,
                                             const BlobLookup& blobs, DiagnosticList& diagnostics) {
  json manifest;
  try {
    manifest = json::parse(manifestJson.begin(), manifestJson.end());
  } catch (const std::exception& e) {
    diagnostics.error({where, 0, 0}, std::string("invalid manifest JSON: ") + e.what());
    return std::nullopt;
  }
  const BlobSource checked = [&](const std::string& hash) -> std::optional<std::vector<uint32_t>> {
    auto bytes = blobs(hash);
    if (!bytes || bytes->size() % 4 != 0 || sha256Hex(*bytes) != hash) return std::nullopt;  // trusted only by hash
    std::vector<uint32_t> words(bytes->size() / 4);
    std::memcpy(words.data(), bytes->data(), bytes->size());
    return words;
  };
  return fromJson(manifest, where, checked, diagnostics);
}

std::optional<LoadedShader> loadEmbeddedShader(const EmbeddedShader& shader, DiagnosticList& diagnostics) {
  const BlobLookup linkedIn = [&](const std::string& hash) -> std::optional<std::string> {
    for (size_t i = 0; i < shader.blobCount; ++i)
      if (hash == shader.blobs[i].hash)
        return std::string(reinterpret_cast<const char*>(shader.blobs[i].bytes), shader.blobs[i].size);
    return std::nullopt;
  };
  return loadManifestText({reinterpret_cast<const char*>(shader.manifestJson), shader.manifestSize}, std::string("embedded ") + shader.manifestName,
                          linkedIn, diagnostics);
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
  const std::string manifestName = manifestFileName(shaderPath);
  std::optional<LoadedShader> loaded;
  if (load_ == Load::KeywordModelOnly)
    loaded = loadKeywordModel(shaderPath, options_, diagnostics);
  else if (const EmbeddedShader* embedded = sources_.embedded.find(manifestName))
    loaded = loadEmbeddedShader(*embedded, diagnostics);
  else if (sources_.manifestDirectory)
    loaded = loadManifest((fs::path(*sources_.manifestDirectory) / manifestName).string(), diagnostics);
  else
    loaded = compileAndLoad(shaderPath, options_, diagnostics);
  auto& slot = shaders_[shaderPath];
  if (loaded) slot = std::make_unique<LoadedShader>(std::move(*loaded));
  return slot.get();
}

}  // namespace prism::runtime
