#include "prism/manifest/reflection_json.h"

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

}  // namespace prism
