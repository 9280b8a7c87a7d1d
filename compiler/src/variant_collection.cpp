#include "prism/compiler/variant_collection.h"

#include <algorithm>

#include "prism/diagnostics/json_document.h"
#include "prism/compiler/source_files.h"

namespace prism {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// The collection format's values on the shared JSON-path reader.
class CollectionReader : public JsonPathReader {
 public:
  using JsonPathReader::JsonPathReader;

  std::optional<std::vector<std::string>> strings(const json& j, const std::string& path) {
    if (!j.is_array()) return error(path, "expected an array of strings"), std::nullopt;
    std::vector<std::string> out;
    for (size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_string()) return error(path + "/" + std::to_string(i), "expected a string"), std::nullopt;
      out.push_back(j[i].get<std::string>());
    }
    return out;
  }

  void variant(const json& j, const std::string& path, CollectedShader& shader) {
    if (!j.is_object()) return error(path, "expected an object");
    checkKeys(j, path, {"pass", "lightMode", "keywords"});
    CollectedVariant v;
    if (!j.contains("pass") || !j["pass"].is_number_unsigned()) return error(path + "/pass", "expected a pass index");
    v.pass = j["pass"].get<size_t>();
    if (j.contains("lightMode")) {
      if (!j["lightMode"].is_string()) return error(path + "/lightMode", "expected a string");
      v.lightMode = j["lightMode"].get<std::string>();
    }
    if (!j.contains("keywords")) return error(path + "/keywords", "missing (use [] for no keywords)");
    auto keywords = strings(j["keywords"], path + "/keywords");
    if (!keywords) return;
    v.keywords = *keywords;
    shader.variants.push_back(std::move(v));
  }

  void shader(const json& j, const std::string& path, VariantCollection& out) {
    if (!j.is_object()) return error(path, "expected an object");
    checkKeys(j, path, {"shader", "source", "materialKeywords", "allVariants", "variants"});
    if (!j.contains("shader") || !j["shader"].is_string() || j["shader"].get<std::string>().empty())
      return error(path + "/shader", "expected the shader's name");
    CollectedShader s;
    s.name = j["shader"].get<std::string>();
    if (j.contains("source")) {
      if (!j["source"].is_string()) return error(path + "/source", "expected a string");
      s.source = j["source"].get<std::string>();
    }
    if (j.contains("materialKeywords")) {
      const json& m = j["materialKeywords"];
      if (!m.is_array()) return error(path + "/materialKeywords", "expected an array of keyword lists");
      for (size_t i = 0; i < m.size(); ++i)
        if (auto keywords = strings(m[i], path + "/materialKeywords/" + std::to_string(i)))
          s.materialKeywords.push_back(*keywords);
    }
    if (j.contains("allVariants")) {
      if (!j["allVariants"].is_boolean()) return error(path + "/allVariants", "expected true or false");
      s.allVariants = j["allVariants"].get<bool>();
    }
    if (j.contains("variants")) {
      if (!j["variants"].is_array()) return error(path + "/variants", "expected an array");
      for (size_t i = 0; i < j["variants"].size(); ++i) variant(j["variants"][i], path + "/variants/" + std::to_string(i), s);
    }
    if (out.find(s.name)) return error(path + "/shader", "'" + s.name + "' is listed twice");
    out.shaders.push_back(std::move(s));
  }
};

}  // namespace

bool sameKeywords(std::vector<std::string> a, std::vector<std::string> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

const CollectedShader* VariantCollection::find(const std::string& shaderName) const {
  for (const CollectedShader& s : shaders)
    if (s.name == shaderName) return &s;
  return nullptr;
}

CollectedShader& VariantCollection::entry(const std::string& shaderName, const std::string& source) {
  for (CollectedShader& s : shaders)
    if (s.name == shaderName) return s;
  CollectedShader& s = shaders.emplace_back();
  s.name = shaderName;
  s.source = source;
  return s;
}

void VariantCollection::addVariant(const std::string& shaderName, const std::string& source, CollectedVariant variant) {
  CollectedShader& s = entry(shaderName, source);
  for (const CollectedVariant& v : s.variants)
    if (v.pass == variant.pass && sameKeywords(v.keywords, variant.keywords)) return;
  s.variants.push_back(std::move(variant));
}

void VariantCollection::addMaterialKeywords(const std::string& shaderName, const std::string& source,
                                            std::vector<std::string> keywords) {
  CollectedShader& s = entry(shaderName, source);
  for (const std::vector<std::string>& k : s.materialKeywords)
    if (sameKeywords(k, keywords)) return;
  s.materialKeywords.push_back(std::move(keywords));
}

void VariantCollection::merge(const VariantCollection& other) {
  for (const std::string& scene : other.scenes)
    if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) scenes.push_back(scene);
  for (const CollectedShader& s : other.shaders) {
    entry(s.name, s.source).allVariants |= s.allVariants;
    for (const std::vector<std::string>& k : s.materialKeywords) addMaterialKeywords(s.name, s.source, k);
    for (const CollectedVariant& v : s.variants) addVariant(s.name, s.source, v);
  }
}

size_t VariantCollection::variantCount() const {
  size_t n = 0;
  for (const CollectedShader& s : shaders) n += s.variants.size();
  return n;
}

ordered_json collectionJson(const VariantCollection& collection) {
  ordered_json j;
  j["format"] = "prism-variant-collection";
  j["formatVersion"] = 1;
  j["scenes"] = collection.scenes;
  ordered_json shaders = ordered_json::array();
  for (const CollectedShader& s : collection.shaders) {
    ordered_json entry;
    entry["shader"] = s.name;
    entry["source"] = s.source;
    entry["materialKeywords"] = s.materialKeywords;
    if (s.allVariants) entry["allVariants"] = true;
    ordered_json variants = ordered_json::array();
    for (const CollectedVariant& v : s.variants)
      variants.push_back({{"pass", v.pass}, {"lightMode", v.lightMode}, {"keywords", v.keywords}});
    entry["variants"] = variants;
    shaders.push_back(entry);
  }
  j["shaders"] = shaders;
  return j;
}

std::optional<VariantCollection> parseCollection(const std::string& text, const std::string& path,
                                                 DiagnosticList& diagnostics) {
  const std::optional<json> root = parseJsonDocument(text, path, diagnostics);
  if (!root) return std::nullopt;
  CollectionReader r(path, diagnostics);
  if (!root->is_object()) return r.error("", "expected an object"), std::nullopt;
  r.checkKeys(*root, "", {"format", "formatVersion", "scenes", "shaders"});
  // json::value() throws when the key holds another type: compare as JSON values instead.
  if (root->find("format") == root->end() || (*root)["format"] != "prism-variant-collection" ||
      root->find("formatVersion") == root->end() || (*root)["formatVersion"] != 1)
    return r.error("/format", "not a version 1 Prism variant collection"), std::nullopt;
  VariantCollection out;
  if (root->contains("scenes"))
    if (auto scenes = r.strings((*root)["scenes"], "/scenes")) out.scenes = *scenes;
  if (!root->contains("shaders") || !(*root)["shaders"].is_array())
    return r.error("/shaders", "expected an array"), std::nullopt;
  const json& shaders = (*root)["shaders"];
  for (size_t i = 0; i < shaders.size(); ++i) r.shader(shaders[i], "/shaders/" + std::to_string(i), out);
  if (!r.ok()) return std::nullopt;
  return out;
}

std::optional<VariantCollection> readCollection(const std::string& path, DiagnosticList& diagnostics) {
  const std::optional<std::string> text = readSourceFile(path, diagnostics);
  if (!text) return std::nullopt;
  return parseCollection(*text, path, diagnostics);
}

}  // namespace prism
