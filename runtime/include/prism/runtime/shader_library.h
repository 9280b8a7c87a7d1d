#pragma once
// Shaders as the runtime sees them: a manifest's passes, their keyword space
// for variant selection, and the SPIR-V and reflection of every blob. Loaded
// from a manifest folder, from memory (embedded in the program), or compiled
// on the fly from a .shader file; all become the one typed manifest model
// (prism/manifest), so the paths cannot drift apart.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prism/compiler/compile_pipeline.h"
#include "prism/diagnostics/diagnostic.h"
#include "prism/manifest/manifest.h"
#include "prism/runtime/embedded_shaders.h"
#include "prism/variants/expansion.h"
#include "prism/variants/selection.h"

namespace prism::runtime {

struct LoadedBlob {
  std::vector<uint32_t> spirv;
  StageReflection reflection;
};

struct LoadedShader {
  std::string name;
  std::string source;      // the .shader file
  std::string colorSpace;  // what the variants were compiled for
  bool halfPrecision = false;  // compiled with 16-bit half: needs shaderFloat16
  std::vector<manifest::ShaderProperty> properties;
  // Render state with property references resolved per material; keyword
  // spaces with variants in manifest order, for selectVariant.
  std::vector<manifest::Pass> passes;
  std::map<std::string, LoadedBlob> blobs;

  // The pass with this LightMode in the first SubShader that has one.
  const manifest::Pass* passWithLightMode(const std::string& lightMode) const;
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

// Compiles `shaderPath` in memory (no files written).
std::optional<LoadedShader> compileAndLoad(const std::string& shaderPath, const CompileOptions& options,
                                           DiagnosticList& diagnostics);

// Parses and expands `shaderPath` without compiling: passes and keyword
// spaces for choosing variants, no blobs (variants name none).
std::optional<LoadedShader> loadKeywordModel(const std::string& shaderPath, const CompileOptions& options,
                                             DiagnosticList& diagnostics);

// Where compiled shaders come from, tried in this order by manifest name
// (NAME.manifest.json for NAME.shader); a shader found in neither is compiled
// on the fly.
struct ShaderSources {
  EmbeddedShaders embedded;
  std::optional<std::string> manifestDirectory;
};

// Shaders by source path, each loaded once: from `sources`, or with
// KeywordModelOnly only parsed and expanded (for planning, not drawing).
class ShaderCache {
 public:
  enum class Load { Compiled, KeywordModelOnly };
  ShaderCache(ShaderSources sources, CompileOptions options, Load load = Load::Compiled)
      : sources_(std::move(sources)), options_(std::move(options)), load_(load) {}
  const LoadedShader* get(const std::string& shaderPath, DiagnosticList& diagnostics);

 private:
  ShaderSources sources_;
  CompileOptions options_;
  Load load_;
  std::map<std::string, std::unique_ptr<LoadedShader>> shaders_;
};

}  // namespace prism::runtime
