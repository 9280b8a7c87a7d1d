#pragma once
// What a build of a shader may be told: optimization, colour space, precision,
// the Unity profile, tier and -D/-U, includes, threads, the cache, stripping to a collection. Every field has a
// default, so `CompileOptions{}` compiles every variant as `prism compile` does.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prism/compiler/source_files.h"
#include "prism/compiler/spirv_tools.h"
#include "prism/compiler/unity_profile.h"
#include "prism/compiler/variant_collection.h"
#include "prism/scene/color_space.h"
#include "prism/variants/expansion.h"
#include "prism/variants/shortcut_table.h"

namespace prism {

class BuildTrace;
class RemoteCache;

// `prism compile --shard K/N`: this process compiles the unique stage programs
// whose cache key falls in shard K of N (1 <= K <= N) into the caches, and
// writes no manifest.
struct ShardSelection {
  unsigned index = 1, count = 1;
};

// Whether the program with cache key `key` (SHA-256 hex) belongs to the shard.
bool inShard(const std::string& key, const ShardSelection& shard);

struct CompileOptions {
  OptimizationLevel optimize = OptimizationLevel::Performance;
  bool stripDebugInfo = false;
  scene::ColorSpace colorSpace = scene::ColorSpace::Gamma;  // gamma defines UNITY_COLORSPACE_GAMMA
  bool halfPrecision = false;                 // `half` as 16-bit floats (compileStage)
  std::vector<std::string> emit;              // any of "glsl", "glsl-gl", "msl", "hlsl"
  // OLD=NEW pairs, as compilers' -ffile-prefix-map: a path the manifest
  // records that starts with OLD starts with NEW instead (the first match
  // wins), so builds in different folders write the same bytes.
  std::vector<std::pair<std::string, std::string>> pathPrefixMap;
  unsigned jobs = 0;                          // 0: one per core
  std::optional<std::string> cacheDirectory;  // nullopt: no cache
  // A cache shared over HTTP (remote_cache.h), consulted after the local
  // cache and written after each compile; shared by every shader of a build,
  // so a problem with the server is found (and shown) once.
  std::shared_ptr<RemoteCache> remoteCache;
  std::optional<ShardSelection> shard;
  IncludeResolver includes;
  // The Unity compiler profile (null: the built-in 5.4), the graphics tier
  // (1..3) and the -D/-U edits applied after it, in order.
  const UnityProfile* unityProfile = nullptr;
  int tier = kDefaultGraphicsTier;
  std::vector<MacroEdit> macroEdits;
  variants::ExpansionOptions expansion;
  const variants::ShortcutTable* shortcuts = nullptr;  // null: the Unity profile's
  // A note when a pass's variants need different descriptor layouts (for
  // `prism compile`; the renderer builds layouts per variant anyway).
  bool noteDescriptorLayouts = true;
  // -Werror: a build with warnings writes nothing and fails, as one with errors.
  bool warningsAsErrors = false;
  // Compile only the variants these name (prism compile --collection,
  // --always-include); nullopt compiles every variant.
  std::optional<VariantCollection> keepOnly;
  std::vector<std::string> keepOnlyFiles;  // where `keepOnly` was read from: inputs of the build
  // Called as unique programs finish (from worker threads, one at a time);
  // `total` counts the programs known so far, and grows while shaders are still being prepared.
  std::function<void(size_t done, size_t total)> progress;
  // Where the build records its steps' spans (build_trace.h); null records nothing.
  BuildTrace* trace = nullptr;
};

// `path` with the first matching prefix of options.pathPrefixMap replaced.
std::string mapPathPrefix(const CompileOptions& options, const std::string& path);

// The shortcut table the options name, else the Unity profile's (the built-in
// table with the profile's shortcut: lines over it).
const variants::ShortcutTable& shortcutTableOf(const CompileOptions& options);

// The Unity profile the options name, else the built-in default (5.4).
const UnityProfile& unityProfileOf(const CompileOptions& options);

// The macros known before any variant exists, for evaluating the conditionals
// around pragmas (IncludeContext::macros): the profile's for the tier,
// UNITY_COLORSPACE_GAMMA, then the -D/-U edits. UNITY_PASS_* is added per pass.
std::vector<std::pair<std::string, std::string>> pragmaMacros(const CompileOptions& options);

// The fields of cache keys and build stamps that the profile, tier and -D/-U
// decide: "unity VERSION tier N profile HASH" and each edit as written.
std::vector<std::string> macroKeyFields(const CompileOptions& options);

}  // namespace prism
