#include "prism/runtime/shader_library.h"

#include <cstring>
#include <filesystem>
#include <functional>

#include "prism/io/read_file.h"
#include "prism/manifest/content_hash.h"
#include "prism/manifest/manifest_files.h"
#include "prism/manifest/manifest_reader.h"
#include "uniform_reads.h"
#include "prism/runtime/shader_provider.h"

namespace fs = std::filesystem;

namespace prism::runtime {

std::optional<LoadedShader> loadManifestModel(manifest::Manifest&& manifest, const std::string& where,
                                              const BlobSource& blobs, DiagnosticList& diagnostics) {
  LoadedShader shader;
  shader.name = std::move(manifest.shader);
  shader.source = std::move(manifest.source);
  shader.colorSpace = manifest.options.colorSpace;
  shader.halfPrecision = manifest.options.halfPrecision;
  shader.reversedClipDepth = manifest.options.reversedClipDepth;
  shader.properties = std::move(manifest.properties);
  shader.passes = std::move(manifest.passes);
  for (auto& [hash, blob] : manifest.blobs) {
    auto spirv = blobs(hash);
    if (!spirv) {
      diagnostics.error({where, 0, 0}, "cannot load manifest: blob " + hash + " is missing or does not match its hash");
      return std::nullopt;
    }
    std::set<std::string> reads = uniformsRead(*spirv, blob.reflection);
    shader.blobs[hash] = {std::move(*spirv), std::move(blob.reflection), std::move(reads)};
  }
  return shader;
}

const manifest::Pass* LoadedShader::passWithLightMode(const std::string& lightMode) const {
  for (const manifest::Pass& pass : passes)
    if (pass.lightMode.value_or("") == lightMode && pass.hasProgram()) return &pass;
  return nullptr;
}

std::optional<LoadedShader> loadManifest(const std::string& manifestPath, DiagnosticList& diagnostics) {
  auto text = readSourceFile(manifestPath, diagnostics);
  if (!text) return std::nullopt;
  const fs::path folder = fs::path(manifestPath).parent_path();
  const BlobLookup besideIt = [&](const std::string& hash) {
    DiagnosticList unread;  // a missing blob is reported by the loader, with its hash
    return readSourceFile((folder / manifest::blobFileName(hash)).string(), unread);
  };
  return loadManifestText(*text, manifestPath, besideIt, diagnostics);
}

std::optional<LoadedShader> loadManifestText(std::string_view manifestJson, const std::string& where,
                                             const BlobLookup& blobs, DiagnosticList& diagnostics) {
  auto parsed = manifest::parseManifest(manifestJson, where, diagnostics);
  if (!parsed) return std::nullopt;
  const BlobSource checked = [&](const std::string& hash) -> std::optional<std::vector<uint32_t>> {
    auto bytes = blobs(hash);
    if (!bytes || bytes->size() % 4 != 0 || sha256Hex(*bytes) != hash) return std::nullopt;  // trusted only by hash
    std::vector<uint32_t> words(bytes->size() / 4);
    std::memcpy(words.data(), bytes->data(), bytes->size());
    return words;
  };
  return loadManifestModel(std::move(*parsed), where, checked, diagnostics);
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

std::optional<LoadedShader> ShaderCache::load(const std::string& shaderPath, DiagnosticList& diagnostics) {
  const std::string manifestName = manifestFileName(shaderPath);
  if (load_ == Load::KeywordModelOnly) {
    if (sources_.provider) return sources_.provider->keywordModel(shaderPath, diagnostics);
    diagnostics.error({shaderPath, 0, 0}, "no keyword model for shader '" + shaderPath +
                                              "': reading one needs a shader provider that parses .shader files");
    return std::nullopt;
  }
  if (const EmbeddedShader* embedded = sources_.embedded.find(manifestName))
    return loadEmbeddedShader(*embedded, diagnostics);
  if (sources_.manifestDirectory)
    return loadManifest((fs::path(*sources_.manifestDirectory) / manifestName).string(), diagnostics);
  if (sources_.provider) return sources_.provider->compiledShader(shaderPath, colorSpace_, diagnostics);
  diagnostics.error({shaderPath, 0, 0}, "no compiled shader for '" + shaderPath + "': " + manifestName +
                                            " is not embedded and no manifest folder is given");
  return std::nullopt;
}

const LoadedShader* ShaderCache::get(const std::string& shaderPath, DiagnosticList& diagnostics) {
  if (auto it = shaders_.find(shaderPath); it != shaders_.end()) return it->second.get();
  std::optional<LoadedShader> loaded = load(shaderPath, diagnostics);
  auto& slot = shaders_[shaderPath];
  if (loaded) slot = std::make_unique<LoadedShader>(std::move(*loaded));
  return slot.get();
}

}  // namespace prism::runtime
