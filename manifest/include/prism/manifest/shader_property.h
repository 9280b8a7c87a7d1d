#pragma once
// A material property a shader declares (`_MainTex ("Albedo", 2D) = "white" {}`),
// as the manifest carries it; the ShaderLab syntax tree adds its location.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace prism::manifest {

// `[Name(arg, arg)]` before a property, e.g. [Toggle(_FANCY)], [Gamma].
struct PropertyAttribute {
  std::string name;
  std::vector<std::string> arguments;  // raw text between the commas, trimmed
};

enum class PropertyType { Color, Vector, Float, Int, Range, Texture2D, Texture2DArray, Texture3D, Cube, CubeArray, Any };

const char* propertyTypeName(PropertyType type);  // as written in ShaderLab: "Color", "2D", ...
std::optional<PropertyType> propertyTypeFromName(std::string_view name);  // exact spelling
bool isTexture(PropertyType type);

struct ShaderProperty {
  std::vector<PropertyAttribute> attributes;
  std::string name;         // _MainTex
  std::string displayName;  // "Albedo"
  PropertyType type = PropertyType::Float;
  double rangeMin = 0, rangeMax = 0;  // Range(min, max)
  std::vector<double> defaultNumbers;  // one number, or four for Color / Vector
  std::string defaultTexture;          // "white", "bump", ... for textures

  bool hasAttribute(std::string_view attribute) const;
};

}  // namespace prism::manifest
