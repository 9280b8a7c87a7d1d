#pragma once
// `prism compile`: every variant of every pass to validated SPIR-V with
// reflection and a manifest. The steps, in order:
//
//   1. parse the ShaderLab file                      (shaderlab::parseShaderLab)
//   2. expand each pass's variants, pragmas of #included files counted
//   3. per variant and stage: the defines, then preprocess  (glslang, parallel)
//   4. identical preprocessed text per stage is one program  (dedupe)
//   5. per unique program: cache, else compile, optimize, reflect, strip,
//      validate                                       (glslang, SPIRV-Tools, SPIRV-Cross; parallel)
//   6. identical SPIR-V is one blob; check stage interfaces; count descriptor layouts
//   7. optionally cross-compile each blob to GLSL / MSL / HLSL
//
// Output never depends on the number of threads.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "prism/manifest/manifest.h"
#include "prism/manifest/manifest_files.h"
#include "prism/compiler/shader_variants.h"
#include "prism/compiler/source_files.h"
#include "prism/compiler/spirv_tools.h"
#include "prism/compiler/variant_collection.h"
#include "prism/diagnostics/diagnostic.h"

namespace prism {

enum class ColorSpace { Gamma, Linear };

struct CompileOptions {
  OptimizationLevel optimize = OptimizationLevel::Performance;
  bool stripDebugInfo = false;
  ColorSpace colorSpace = ColorSpace::Gamma;  // gamma defines UNITY_COLORSPACE_GAMMA
  bool halfPrecision = false;                 // `half` as 16-bit floats (compileStage)
  std::vector<std::string> emit;              // any of "glsl", "msl", "hlsl"
  unsigned jobs = 0;                          // 0: one per core
  std::optional<std::string> cacheDirectory;  // nullopt: no cache
  IncludeResolver includes;
  variants::ExpansionOptions expansion;
  const variants::ShortcutTable* shortcuts = nullptr;  // null: the built-in table
  // A note when a pass's variants need different descriptor layouts (for
  // `prism compile`; the renderer builds layouts per variant anyway).
  bool noteDescriptorLayouts = true;
  // Compile only the variants these name (prism compile --collection,
  // --always-include); nullopt compiles every variant.
  std::optional<VariantCollection> keepOnly;
  std::vector<std::string> keepOnlyFiles;  // where `keepOnly` was read from: inputs of the build
  // Called as unique programs finish (from worker threads, one at a time).
  std::function<void(size_t done, size_t total)> progress;
};

struct CompileStats {
  size_t variants = 0;
  size_t strippedVariants = 0;     // left out by CompileOptions::keepOnly
  size_t stagePrograms = 0;        // variants x stages
  size_t uniqueStagePrograms = 0;  // after dedupe of preprocessed text
  size_t compiled = 0;
  size_t cacheHits = 0;
  size_t corruptCacheEntries = 0;
  size_t blobs = 0;
  uint64_t bytes = 0;  // of all blobs
  double seconds = 0;
  double compileSeconds = 0;  // single-thread time of the unique compiles, summed
};

struct CompiledShader {
  std::unique_ptr<shaderlab::Shader> ast;
  std::vector<PassVariants> passes;
  manifest::Manifest manifest;
  std::map<std::string, std::vector<uint32_t>> blobs;  // by hash
  std::map<std::string, std::string> extraFiles;       // "blobs/<hash>.glsl" -> text
  std::set<std::string> dependencies;                  // the .shader file and every file it includes
  CompileStats stats;
};

std::optional<CompiledShader> compileShader(const std::string& path, const CompileOptions& options,
                                            DiagnosticList& diagnostics);

// Steps 1-2 only: the manifest's passes, render state and keyword spaces,
// with variants that name no blob. What the runtime needs to choose
// variants (`prism collect`) without compiling anything.
std::optional<CompiledShader> expandShaderFile(const std::string& path, const CompileOptions& options,
                                               DiagnosticList& diagnostics);

// Writes blobs, extra files and, last, the manifest, each atomically.
bool writeCompiledShader(const CompiledShader& shader, const std::string& outputDirectory,
                         DiagnosticList& diagnostics);

struct BuildResult {
  CompileStats stats;
  bool upToDate = false;                // nothing needed doing
  std::set<std::string> dependencies;   // the .shader file and every file it includes
};

// compileShader + writeCompiledShader, skipped when the outputs in
// `outputDirectory` are already those of these inputs: with a cache, a stamp
// records the SHA-256 of every file the last build read and of the manifest it
// wrote; when all still match, the build is a no-op. (A new file that would
// shadow an include on the search path is not noticed; use --no-cache.)
std::optional<BuildResult> buildShader(const std::string& path, const CompileOptions& options,
                                       const std::string& outputDirectory, DiagnosticList& diagnostics);

}  // namespace prism
