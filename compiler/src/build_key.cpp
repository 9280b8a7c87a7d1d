#include "build_key.h"

#include "prism/compiler/glslang_frontend.h"
#include "prism/compiler/pipeline/emit_sources.h"
#include "prism/diagnostics/json_text.h"

namespace prism {
namespace {

// Goes up whenever Prism writes something else for the same inputs and options
// (a manifest field, a change to how blobs are made) while PRISM_VERSION stays:
// a stamp or record of an older Prism then vouches for nothing. 2: build
// records, and SPIRV-Cross's version in the key.
constexpr const char* kBuildOutputsFormat = "prism build outputs 2";

}  // namespace

void addBuildKeyFields(Sha256& h, const std::string& shaderPath, const CompileOptions& options) {
  h.field(kBuildOutputsFormat).field("prism " PRISM_VERSION);
  h.field(glslangVersion()).field(spirvToolsVersion()).field(pipeline::spirvCrossVersion());
  h.field(shaderPath);
  h.field(optimizationLevelName(options.optimize)).field(options.stripDebugInfo ? "strip" : "keep");
  h.field(scene::colorSpaceName(options.colorSpace));
  if (options.halfPrecision) h.field("half");
  for (const std::string& field : macroKeyFields(options)) h.field(field);
  for (const std::string& language : options.emit) h.field("emit " + language);
  for (const auto& [from, to] : options.pathPrefixMap) h.field("prefix map " + from).field(to);
  for (const std::string& dir : options.includes.includeDirs) h.field("-I " + dir);
  h.field(options.includes.shaderlibDir).field(std::to_string(options.expansion.maxVariants));
  if (options.keepOnly) h.field("keep only").field(jsonText(collectionJson(*options.keepOnly)));
  for (const variants::Shortcut& s : shortcutTableOf(options).shortcuts()) {
    h.field(s.name);
    for (const auto& set : s.sets)
      for (const std::string& keyword : set) h.field(keyword);
  }
}

}  // namespace prism
