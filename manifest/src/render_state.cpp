#include "prism/manifest/render_state.h"

#include <cctype>

namespace prism::manifest {

bool sameShaderLabWord(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

template <>
const std::vector<EnumName<BlendFactor>>& enumNames() {
  using F = BlendFactor;
  static const std::vector<EnumName<F>> table = {
      {F::One, "One"},
      {F::Zero, "Zero"},
      {F::SrcColor, "SrcColor"},
      {F::SrcAlpha, "SrcAlpha"},
      {F::DstColor, "DstColor"},
      {F::DstAlpha, "DstAlpha"},
      {F::OneMinusSrcColor, "OneMinusSrcColor"},
      {F::OneMinusSrcAlpha, "OneMinusSrcAlpha"},
      {F::OneMinusDstColor, "OneMinusDstColor"},
      {F::OneMinusDstAlpha, "OneMinusDstAlpha"},
      {F::SrcAlphaSaturate, "SrcAlphaSaturate"}};
  return table;
}

template <>
const std::vector<EnumName<BlendOp>>& enumNames() {
  using O = BlendOp;
  static const std::vector<EnumName<O>> table = {
      {O::Add, "Add"},
      {O::Sub, "Sub"},
      {O::RevSub, "RevSub"},
      {O::Min, "Min"},
      {O::Max, "Max"},
      {O::LogicalClear, "LogicalClear"},
      {O::LogicalSet, "LogicalSet"},
      {O::LogicalCopy, "LogicalCopy"},
      {O::LogicalCopyInverted, "LogicalCopyInverted"},
      {O::LogicalNoop, "LogicalNoop"},
      {O::LogicalInvert, "LogicalInvert"},
      {O::LogicalAnd, "LogicalAnd"},
      {O::LogicalNand, "LogicalNand"},
      {O::LogicalOr, "LogicalOr"},
      {O::LogicalNor, "LogicalNor"},
      {O::LogicalXor, "LogicalXor"},
      {O::LogicalEquiv, "LogicalEquiv"},
      {O::LogicalAndReverse, "LogicalAndReverse"},
      {O::LogicalAndInverted, "LogicalAndInverted"},
      {O::LogicalOrReverse, "LogicalOrReverse"},
      {O::LogicalOrInverted, "LogicalOrInverted"},
      {O::Multiply, "Multiply"},
      {O::Screen, "Screen"},
      {O::Overlay, "Overlay"},
      {O::Darken, "Darken"},
      {O::Lighten, "Lighten"},
      {O::ColorDodge, "ColorDodge"},
      {O::ColorBurn, "ColorBurn"},
      {O::HardLight, "HardLight"},
      {O::SoftLight, "SoftLight"},
      {O::Difference, "Difference"},
      {O::Exclusion, "Exclusion"},
      {O::HSLHue, "HSLHue"},
      {O::HSLSaturation, "HSLSaturation"},
      {O::HSLColor, "HSLColor"},
      {O::HSLLuminosity, "HSLLuminosity"}};
  return table;
}

template <>
const std::vector<EnumName<CompareFunction>>& enumNames() {
  using C = CompareFunction;
  static const std::vector<EnumName<C>> table = {
      {C::Less, "Less"},         {C::Greater, "Greater"},   {C::LEqual, "LEqual"},
      {C::GEqual, "GEqual"},     {C::Equal, "Equal"},       {C::NotEqual, "NotEqual"},
      {C::Always, "Always"},     {C::Never, "Never"},       {C::Disabled, "Off"}};
  return table;
}

template <>
const std::vector<EnumName<CullMode>>& enumNames() {
  static const std::vector<EnumName<CullMode>> table = {
      {CullMode::Back, "Back"}, {CullMode::Front, "Front"}, {CullMode::Off, "Off"}};
  return table;
}

template <>
const std::vector<EnumName<StencilOp>>& enumNames() {
  using S = StencilOp;
  static const std::vector<EnumName<S>> table = {
      {S::Keep, "Keep"},       {S::Zero, "Zero"},         {S::Replace, "Replace"},   {S::IncrSat, "IncrSat"},
      {S::DecrSat, "DecrSat"}, {S::Invert, "Invert"},     {S::IncrWrap, "IncrWrap"}, {S::DecrWrap, "DecrWrap"}};
  return table;
}

template <>
const std::vector<EnumName<OnOff>>& enumNames() {
  static const std::vector<EnumName<OnOff>> table = {{OnOff::On, "On"}, {OnOff::Off, "Off"}};
  return table;
}

template <>
const std::vector<EnumName<TrueFalse>>& enumNames() {
  static const std::vector<EnumName<TrueFalse>> table = {
      {TrueFalse::True, "True"}, {TrueFalse::False, "False"}, {TrueFalse::True, "On"}, {TrueFalse::False, "Off"}};
  return table;
}

std::optional<ColorMask> colorMaskFromName(std::string_view name) {
  if (name == "0") return ColorMask{0};
  if (name.empty()) return std::nullopt;
  ColorMask mask{0};
  for (char c : name) {
    switch (std::toupper(static_cast<unsigned char>(c))) {
      case 'R': mask.bits |= ColorMask::kRed; break;
      case 'G': mask.bits |= ColorMask::kGreen; break;
      case 'B': mask.bits |= ColorMask::kBlue; break;
      case 'A': mask.bits |= ColorMask::kAlpha; break;
      default: return std::nullopt;
    }
  }
  return mask;
}

std::string colorMaskName(ColorMask mask) {
  if (mask.bits == 0) return "0";
  std::string name;
  if (mask.bits & ColorMask::kRed) name += 'R';
  if (mask.bits & ColorMask::kGreen) name += 'G';
  if (mask.bits & ColorMask::kBlue) name += 'B';
  if (mask.bits & ColorMask::kAlpha) name += 'A';
  return name;
}

std::optional<std::pair<const char*, StencilKeyKind>> stencilKey(std::string_view name) {
  static const std::pair<const char*, StencilKeyKind> keys[] = {
      {"Ref", StencilKeyKind::Number},          {"ReadMask", StencilKeyKind::Number},
      {"WriteMask", StencilKeyKind::Number},    {"Comp", StencilKeyKind::Compare},
      {"CompBack", StencilKeyKind::Compare},    {"CompFront", StencilKeyKind::Compare},
      {"Pass", StencilKeyKind::Operation},      {"Fail", StencilKeyKind::Operation},
      {"ZFail", StencilKeyKind::Operation},     {"PassBack", StencilKeyKind::Operation},
      {"FailBack", StencilKeyKind::Operation},  {"ZFailBack", StencilKeyKind::Operation},
      {"PassFront", StencilKeyKind::Operation}, {"FailFront", StencilKeyKind::Operation},
      {"ZFailFront", StencilKeyKind::Operation}};
  for (const auto& key : keys)
    if (sameShaderLabWord(key.first, name)) return key;
  return std::nullopt;
}

RenderState RenderState::overriddenBy(const RenderState& inner) const {
  RenderState result = *this;
  auto take = [](auto& field, const auto& innerField) {
    if (innerField) field = innerField;
  };
  take(result.blend, inner.blend);
  take(result.blendOp, inner.blendOp);
  take(result.zWrite, inner.zWrite);
  take(result.zTest, inner.zTest);
  take(result.zClip, inner.zClip);
  take(result.cull, inner.cull);
  take(result.alphaToMask, inner.alphaToMask);
  take(result.conservative, inner.conservative);
  take(result.colorMask, inner.colorMask);
  take(result.offset, inner.offset);
  take(result.stencil, inner.stencil);
  return result;
}

}  // namespace prism::manifest
