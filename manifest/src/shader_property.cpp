#include "prism/manifest/shader_property.h"

namespace prism::manifest {

const char* propertyTypeName(PropertyType type) {
  switch (type) {
    case PropertyType::Color: return "Color";
    case PropertyType::Vector: return "Vector";
    case PropertyType::Float: return "Float";
    case PropertyType::Int: return "Int";
    case PropertyType::Range: return "Range";
    case PropertyType::Texture2D: return "2D";
    case PropertyType::Texture2DArray: return "2DArray";
    case PropertyType::Texture3D: return "3D";
    case PropertyType::Cube: return "Cube";
    case PropertyType::CubeArray: return "CubeArray";
    case PropertyType::Any: return "Any";
  }
  return "Float";
}

std::optional<PropertyType> propertyTypeFromName(std::string_view name) {
  for (PropertyType type : {PropertyType::Color, PropertyType::Vector, PropertyType::Float, PropertyType::Int,
                            PropertyType::Range, PropertyType::Texture2D, PropertyType::Texture2DArray,
                            PropertyType::Texture3D, PropertyType::Cube, PropertyType::CubeArray, PropertyType::Any})
    if (name == propertyTypeName(type)) return type;
  return std::nullopt;
}

bool isTexture(PropertyType type) {
  switch (type) {
    case PropertyType::Texture2D:
    case PropertyType::Texture2DArray:
    case PropertyType::Texture3D:
    case PropertyType::Cube:
    case PropertyType::CubeArray:
    case PropertyType::Any: return true;
    default: return false;
  }
}

bool ShaderProperty::hasAttribute(std::string_view attribute) const {
  for (const PropertyAttribute& a : attributes)
    if (a.name == attribute) return true;
  return false;
}

}  // namespace prism::manifest
