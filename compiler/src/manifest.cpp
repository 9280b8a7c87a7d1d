#include "prism/compiler/manifest.h"

#include "prism/compiler/shaderlab_json.h"

namespace prism {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

}  // namespace

ordered_json manifestJson(const Manifest& manifest) {
  ordered_json j;
  j["format"] = "prism-manifest";
  j["formatVersion"] = 1;
  j["shader"] = manifest.shader;
  j["source"] = manifest.source;
  j["options"] = {{"optimize", manifest.options.optimize},
                  {"stripDebugInfo", manifest.options.stripDebugInfo},
                  {"colorSpace", manifest.options.colorSpace}};
  if (manifest.options.halfPrecision) j["options"]["halfPrecision"] = true;
  ordered_json properties = ordered_json::array();
  if (manifest.ast)
    for (const shaderlab::Property& p : manifest.ast->properties) properties.push_back(shaderlab::propertyJson(p));
  j["properties"] = properties;
  ordered_json passes = ordered_json::array();
  for (const ManifestPass& pass : manifest.passes) {
    const shaderlab::Pass& source = *pass.source;
    ordered_json p;
    p["index"] = pass.index;
    p["subShader"] = pass.subShader;
    p["name"] = source.name;
    const std::string* lightMode = shaderlab::findTag(source.tags, "LightMode");
    p["lightMode"] = lightMode ? ordered_json(*lightMode) : ordered_json(nullptr);
    p["tags"] = shaderlab::tagsJson(source.tags);
    p["renderState"] = shaderlab::renderStateJson(source.state);
    p["entryPoints"] = {{"vertex", pass.vertexEntry}, {"fragment", pass.fragmentEntry}};
    p["target"] = pass.target;
    ordered_json sets = ordered_json::array();
    ordered_json keywords = ordered_json::array();
    if (pass.keywordSpace) {
      const variants::VariantSet& space = *pass.keywordSpace;
      for (const variants::KeywordDeclaration& d : space.declarations) {
        ordered_json options = ordered_json::array();
        for (const std::string& o : d.options) options.push_back(o.empty() ? "_" : o);
        sets.push_back({{"pragma", d.pragma},
                        {"kind", d.kind == variants::DeclarationKind::MultiCompile ? "multi_compile" : "shader_feature"},
                        {"scope", d.scope == variants::KeywordScope::Local ? "local" : "global"},
                        {"stages", variants::stageMaskName(d.stages)},
                        {"options", options}});
      }
      for (size_t id = 0; id < space.space.size(); ++id) {
        const auto kid = static_cast<variants::KeywordId>(id);
        keywords.push_back({{"name", space.space.name(kid)}, {"stages", variants::stageMaskName(space.space.stages(kid))}});
      }
    }
    p["keywordSets"] = sets;
    p["keywords"] = keywords;
    p["descriptorLayouts"] = pass.descriptorLayouts;
    if (pass.strippedVariants) p["strippedVariants"] = *pass.strippedVariants;
    ordered_json variantList = ordered_json::array();
    for (const ManifestVariant& v : pass.variants)
      variantList.push_back({{"keywords", v.keywords}, {"vertex", v.vertexBlob}, {"fragment", v.fragmentBlob}});
    p["variants"] = variantList;
    passes.push_back(p);
  }
  j["passes"] = passes;
  ordered_json blobs = ordered_json::object();
  for (const auto& [hash, blob] : manifest.blobs) {
    blobs[hash] = {{"file", blobFileName(hash)}, {"bytes", blob.bytes}, {"reflection", reflectionJson(blob.reflection)}};
  }
  j["blobs"] = blobs;
  return j;
}

}  // namespace prism
