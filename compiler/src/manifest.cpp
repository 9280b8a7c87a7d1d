#include "prism/compiler/manifest.h"

#include "prism/compiler/shaderlab_json.h"

namespace prism {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

ordered_json blockJson(const UniformBuffer& block, bool withBinding) {
  ordered_json j;
  j["name"] = block.name;
  if (withBinding) {
    j["set"] = block.set;
    j["binding"] = block.binding;
  }
  j["size"] = block.size;
  ordered_json members = ordered_json::array();
  for (const BufferMember& m : block.members) {
    ordered_json member;
    member["name"] = m.name;
    member["type"] = m.type;
    member["offset"] = m.offset;
    member["size"] = m.size;
    member["arraySizes"] = m.arraySizes;
    member["arrayStride"] = m.arrayStride;
    member["matrixStride"] = m.matrixStride;
    member["rowMajor"] = m.rowMajor;
    members.push_back(member);
  }
  j["members"] = members;
  return j;
}

ordered_json variablesJson(const std::vector<StageVariable>& variables) {
  ordered_json list = ordered_json::array();
  for (const StageVariable& v : variables)
    list.push_back({{"name", v.name}, {"type", v.type}, {"location", v.location}, {"semantic", v.semantic}});
  return list;
}

UniformBuffer blockFromJson(const json& j) {
  UniformBuffer block;
  block.name = j.at("name").get<std::string>();
  block.set = j.value("set", 0u);
  block.binding = j.value("binding", 0u);
  block.size = j.at("size").get<uint32_t>();
  for (const json& m : j.at("members")) {
    BufferMember member;
    member.name = m.at("name").get<std::string>();
    member.type = m.at("type").get<std::string>();
    member.offset = m.at("offset").get<uint32_t>();
    member.size = m.at("size").get<uint32_t>();
    member.arraySizes = m.at("arraySizes").get<std::vector<uint32_t>>();
    member.arrayStride = m.at("arrayStride").get<uint32_t>();
    member.matrixStride = m.at("matrixStride").get<uint32_t>();
    member.rowMajor = m.at("rowMajor").get<bool>();
    block.members.push_back(std::move(member));
  }
  return block;
}

std::vector<StageVariable> variablesFromJson(const json& list) {
  std::vector<StageVariable> variables;
  for (const json& v : list)
    variables.push_back({v.at("name").get<std::string>(), v.at("type").get<std::string>(),
                         v.at("location").get<uint32_t>(), v.at("semantic").get<std::string>()});
  return variables;
}

}  // namespace

std::string blobFileName(const std::string& hash) { return "blobs/" + hash + ".spv"; }

ordered_json reflectionJson(const StageReflection& r) {
  ordered_json j;
  j["stage"] = stageName(r.stage);
  j["entryPoint"] = r.entryPoint;
  ordered_json buffers = ordered_json::array();
  for (const UniformBuffer& b : r.uniformBuffers) buffers.push_back(blockJson(b, true));
  j["uniformBuffers"] = buffers;
  ordered_json textures = ordered_json::array();
  for (const TextureBinding& t : r.textures)
    textures.push_back({{"name", t.name}, {"dimension", t.dimension}, {"set", t.set}, {"binding", t.binding}});
  j["textures"] = textures;
  j["inputs"] = variablesJson(r.inputs);
  j["outputs"] = variablesJson(r.outputs);
  j["pushConstants"] = r.pushConstants ? blockJson(*r.pushConstants, false) : ordered_json(nullptr);
  return j;
}

std::optional<StageReflection> reflectionFromJson(const json& j, std::string& error) {
  try {
    StageReflection r;
    const std::string stage = j.at("stage").get<std::string>();
    if (stage != "vertex" && stage != "fragment") throw std::runtime_error("unknown stage '" + stage + "'");
    r.stage = stage == "vertex" ? ShaderStage::Vertex : ShaderStage::Fragment;
    r.entryPoint = j.at("entryPoint").get<std::string>();
    for (const json& b : j.at("uniformBuffers")) r.uniformBuffers.push_back(blockFromJson(b));
    for (const json& t : j.at("textures"))
      r.textures.push_back({t.at("name").get<std::string>(), t.at("dimension").get<std::string>(),
                            t.at("set").get<uint32_t>(), t.at("binding").get<uint32_t>()});
    r.inputs = variablesFromJson(j.at("inputs"));
    r.outputs = variablesFromJson(j.at("outputs"));
    if (!j.at("pushConstants").is_null()) r.pushConstants = blockFromJson(j.at("pushConstants"));
    return r;
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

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
