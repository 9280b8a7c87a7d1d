#pragma once
// What a build of a shader may be told: optimization, colour space, precision,
// includes, threads, the cache, stripping to a collection. Every field has a
// default, so `CompileOptions{}` compiles every variant as `prism compile` does.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/source_files.h"
#include "prism/compiler/spirv_tools.h"
#include "prism/compiler/variant_collection.h"
#include "prism/scene/color_space.h"
#include "prism/variants/expansion.h"
#include "prism/variants/shortcut_table.h"

namespace prism {

struct CompileOptions {
  OptimizationLevel optimize = OptimizationLevel::Performance;
  bool stripDebugInfo = false;
  scene::ColorSpace colorSpace = scene::ColorSpace::Gamma;  // gamma defines UNITY_COLORSPACE_GAMMA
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

// The shortcut table the options name, else the built-in one.
const variants::ShortcutTable& shortcutTableOf(const CompileOptions& options);

}  // namespace prism
