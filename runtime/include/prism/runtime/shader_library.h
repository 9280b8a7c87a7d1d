#pragma once
// Shaders as the runtime sees them: a manifest's passes, their keyword space
// for variant selection, and the SPIR-V and reflection of every blob. Loaded
// from a manifest folder, from memory (embedded in the program), or from a
// ShaderProvider that tools pass in (shader_provider.h); all go through the
// manifest's JSON (manifest_reader.h), so the paths cannot drift apart.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "prism/diagnostics/diagnostic.h"
#include "prism/manifest/reflection.h"
#include "prism/runtime/embedded_shaders.h"
#include "prism/scene/scene.h"
#include "prism/variants/expansion.h"
#include "prism/variants/selection.h"

namespace prism::runtime {

struct LoadedVariant {
  std::vector<std::string> keywords;
  std::string vertexBlob, fragmentBlob;
};

struct LoadedPass {
  size_t index = 0;
  std::string name, lightMode;
  bool hasProgram = false;  // false for fixed-function, UsePass and GrabPass passes
  nlohmann::json renderState;  // as in the manifest; property references resolved per material
  variants::VariantSet keywordSpace;  // variants in manifest order, for selectVariant
  std::vector<LoadedVariant> variants;
};

struct LoadedBlob {
  std::vector<uint32_t> spirv;
  StageReflection reflection;
};

struct LoadedShader {
  std::string name;
  std::string source;      // the .shader file
  std::string colorSpace;  // what the variants were compiled for
  bool halfPrecision = false;  // compiled with 16-bit half: needs shaderFloat16
  nlohmann::json properties;
  std::vector<LoadedPass> passes;
  std::map<std::string, LoadedBlob> blobs;

  // The pass with this LightMode in the first SubShader that has one.
  const LoadedPass* passWithLightMode(const std::string& lightMode) const;
};

// A manifest written by `prism compile`; blobs are read from beside it.
std::optional<LoadedShader> loadManifest(const std::string& manifestPath, DiagnosticList& diagnostics);

// The bytes of the blob with this hash, or nullopt when there is none.
using BlobLookup = std::function<std::optional<std::string>(const std::string& hash)>;

// A manifest's JSON text with its blobs from `blobs`; each blob must match its
// hash. `where` names the manifest in diagnostics.
std::optional<LoadedShader> loadManifestText(std::string_view manifestJson, const std::string& where,
                                             const BlobLookup& blobs, DiagnosticList& diagnostics);

// A shader embedded by `prism embed`.
std::optional<LoadedShader> loadEmbeddedShader(const EmbeddedShader& shader, DiagnosticList& diagnostics);

class ShaderProvider;

// Where compiled shaders come from, by manifest name (NAME.manifest.json for
// NAME.shader): the embedded shaders, else the manifest folder when one is
// given, else the provider. Without a provider (a game) a shader found in
// neither is an error naming it: nothing is compiled at run time.
struct ShaderSources {
  EmbeddedShaders embedded;
  std::optional<std::string> manifestDirectory;
  ShaderProvider* provider = nullptr;  // not owned; must outlive the caches that use it
};

// Shaders by source path, each loaded once: from `sources` (a provider builds
// them for `colorSpace`), or with KeywordModelOnly the provider's keyword
// model only (for planning, not drawing).
class ShaderCache {
 public:
  enum class Load { Compiled, KeywordModelOnly };
  explicit ShaderCache(ShaderSources sources, scene::ColorSpace colorSpace = scene::ColorSpace::Gamma,
                       Load load = Load::Compiled)
      : sources_(std::move(sources)), colorSpace_(colorSpace), load_(load) {}
  const LoadedShader* get(const std::string& shaderPath, DiagnosticList& diagnostics);

 private:
  std::optional<LoadedShader> load(const std::string& shaderPath, DiagnosticList& diagnostics);

  ShaderSources sources_;
  scene::ColorSpace colorSpace_;
  Load load_;
  std::map<std::string, std::unique_ptr<LoadedShader>> shaders_;
};

}  // namespace prism::runtime
