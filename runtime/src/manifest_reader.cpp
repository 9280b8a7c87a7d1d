#include "manifest_reader.h"

#include "prism/manifest/reflection_json.h"

namespace prism::runtime {
namespace {

using nlohmann::json;

variants::StageMask stagesFromName(const std::string& name) {
  if (name == "vertex") return variants::StageMask::Vertex;
  if (name == "fragment") return variants::StageMask::Fragment;
  if (name == "none") return variants::StageMask::None;
  return variants::StageMask::All;
}

// Rebuilds the keyword space and variant keys so the keyword model's
// selection works on a loaded manifest exactly as on a compiled one.
void readKeywordSpace(const json& pass, LoadedPass& out) {
  for (const json& set : pass.at("keywordSets")) {
    variants::KeywordDeclaration& d = out.keywordSpace.declarations.emplace_back();
    d.kind = set.at("kind") == "shader_feature" ? variants::DeclarationKind::ShaderFeature
                                                : variants::DeclarationKind::MultiCompile;
    d.stages = stagesFromName(set.at("stages").get<std::string>());
    d.pragma = set.at("pragma").get<std::string>();
    for (const json& option : set.at("options"))
      d.options.push_back(variants::isNoKeyword(option.get<std::string>()) ? "" : option.get<std::string>());
  }
  for (const json& k : pass.at("keywords"))
    out.keywordSpace.space.add(k.at("name").get<std::string>(), stagesFromName(k.at("stages").get<std::string>()));
  for (const json& v : pass.at("variants")) {
    LoadedVariant variant;
    variant.keywords = v.at("keywords").get<std::vector<std::string>>();
    variant.vertexBlob = v.at("vertex").get<std::string>();
    variant.fragmentBlob = v.at("fragment").get<std::string>();
    variants::VariantKey key;
    for (const std::string& k : variant.keywords)
      if (auto id = out.keywordSpace.space.find(k)) key.enable(*id);
    out.keywordSpace.variants.push_back(key);
    out.variants.push_back(std::move(variant));
  }
}

}  // namespace

std::optional<LoadedShader> readManifestJson(const json& manifest, const std::string& where, const BlobSource& blobs,
                                     DiagnosticList& diagnostics) {
  try {
    if (manifest.at("format") != "prism-manifest" || manifest.at("formatVersion") != 1)
      throw std::runtime_error("not a version 1 Prism manifest");
    LoadedShader shader;
    shader.name = manifest.at("shader").get<std::string>();
    shader.source = manifest.at("source").get<std::string>();
    shader.colorSpace = manifest.at("options").at("colorSpace").get<std::string>();
    shader.halfPrecision = manifest.at("options").value("halfPrecision", false);
    shader.properties = manifest.at("properties");
    for (const json& p : manifest.at("passes")) {
      LoadedPass pass;
      pass.index = p.at("index").get<size_t>();
      pass.name = p.at("name").get<std::string>();
      pass.lightMode = p.at("lightMode").is_null() ? "" : p.at("lightMode").get<std::string>();
      pass.renderState = p.at("renderState");
      pass.hasProgram = !p.at("entryPoints").at("vertex").get<std::string>().empty();
      if (p.contains("variants")) readKeywordSpace(p, pass);
      shader.passes.push_back(std::move(pass));
    }
    for (const auto& [hash, blob] : manifest.at("blobs").items()) {
      std::string error;
      auto reflection = reflectionFromJson(blob.at("reflection"), error);
      if (!reflection) throw std::runtime_error("blob " + hash + ": " + error);
      auto spirv = blobs(hash);
      if (!spirv) throw std::runtime_error("blob " + hash + " is missing or does not match its hash");
      shader.blobs[hash] = {std::move(*spirv), std::move(*reflection)};
    }
    return shader;
  } catch (const std::exception& e) {
    diagnostics.error({where, 0, 0}, std::string("cannot load manifest: ") + e.what());
    return std::nullopt;
  }
}

}  // namespace prism::runtime
