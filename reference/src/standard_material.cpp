#include "prism/reference/standard_material.h"

#include "prism/scene/color_space.h"
#include "prism/scene/png.h"
#include "prism/scene/unity_textures.h"

namespace prism::reference {
namespace {

const PropertyDeclaration* find(const std::vector<PropertyDeclaration>& declared, const std::string& name) {
  for (const PropertyDeclaration& p : declared)
    if (p.name == name) return &p;
  return nullptr;
}

// The value the shader sees for a number property, or nullopt when neither the
// shader nor the material has it.
std::optional<std::vector<double>> numberValue(const scene::Scene& scene, const scene::Material& material,
                                               const std::vector<PropertyDeclaration>& declared, const std::string& name) {
  const PropertyDeclaration* p = find(declared, name);
  std::optional<std::vector<double>> value;
  if (p) value = p->numbers;
  if (auto given = material.numbers.find(name); given != material.numbers.end()) value = given->second;
  if (!value || !p || scene.colorSpace != scene::ColorSpace::Linear) return value;
  if (p->type == "Color" && !p->hdr)
    for (size_t i = 0; i < 3 && i < value->size(); ++i) (*value)[i] = scene::srgbToLinear((*value)[i]);
  if (p->gamma && value->size() == 1) (*value)[0] = scene::srgbToLinear((*value)[0]);
  return value;
}

}  // namespace

std::optional<StandardMaterial> resolveStandardMaterial(const scene::Scene& scene, const scene::Material& material,
                                                        const std::vector<PropertyDeclaration>& declared,
                                                        DiagnosticList& diagnostics) {
  StandardMaterial m;
  const bool linear = scene.colorSpace == scene::ColorSpace::Linear;
  if (auto tint = numberValue(scene, material, declared, "_Tint"); tint && tint->size() >= 3)
    m.tint = {(*tint)[0], (*tint)[1], (*tint)[2]};
  if (auto st = numberValue(scene, material, declared, "_MainTex_ST"); st && st->size() >= 4)
    m.albedoTiling = {(*st)[0], (*st)[1], (*st)[2], (*st)[3]};
  if (auto metallic = numberValue(scene, material, declared, "_Metallic"); metallic && !metallic->empty())
    m.metallic = metallic->front();
  if (auto smoothness = numberValue(scene, material, declared, "_Smoothness"); smoothness && !smoothness->empty())
    m.smoothness = smoothness->front();

  // A given name with a dot is a file, otherwise a default texture's name.
  std::string texture = "white";
  if (const PropertyDeclaration* p = find(declared, "_MainTex")) texture = p->texture.empty() ? "gray" : p->texture;
  if (auto given = material.textures.find("_MainTex"); given != material.textures.end()) texture = given->second;
  std::optional<scene::Image> image;
  const bool file = texture.find('.') != std::string::npos;
  if (file) {
    image = scene::loadPng(texture, diagnostics);
    if (!image) return std::nullopt;
    image = scene::flipRows(*image);  // Unity's uv (0, 0) is the picture's bottom-left
  } else {
    image = scene::defaultTexture(texture);
    if (!image) image = scene::defaultTexture("gray");
  }
  if (linear && texture != "bump")
    for (size_t i = 0; i < image->pixels.size(); ++i)
      if (i % 4 != 3) image->pixels[i] = static_cast<float>(scene::srgbToLinear(image->pixels[i]));
  m.albedo = std::move(*image);
  return m;
}

}  // namespace prism::reference
