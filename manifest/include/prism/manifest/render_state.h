#pragma once
// Render state as typed values, from the ShaderLab parser through the manifest
// to the renderer (Filament's MaterialEnums.h is the model). Each enum's
// values are Unity's integers (UnityEngine.Rendering.BlendMode, BlendOp,
// CompareFunction, CullMode, StencilOp, ColorWriteMask), so a value bound to
// a material property (`Blend [_SrcBlend] [_DstBlend]`) is the enumerator
// with the property's number. Each enum has one table of ShaderLab names
// (render_state.cpp); the parser, the manifest and messages all use it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace prism::manifest {

enum class BlendFactor : uint8_t {
  Zero = 0, One = 1, DstColor = 2, SrcColor = 3, OneMinusDstColor = 4, SrcAlpha = 5,
  OneMinusSrcColor = 6, DstAlpha = 7, OneMinusDstAlpha = 8, SrcAlphaSaturate = 9, OneMinusSrcAlpha = 10
};

enum class BlendOp : uint8_t {
  Add, Sub, RevSub, Min, Max,
  LogicalClear, LogicalSet, LogicalCopy, LogicalCopyInverted, LogicalNoop, LogicalInvert, LogicalAnd,
  LogicalNand, LogicalOr, LogicalNor, LogicalXor, LogicalEquiv, LogicalAndReverse, LogicalAndInverted,
  LogicalOrReverse, LogicalOrInverted,
  Multiply, Screen, Overlay, Darken, Lighten, ColorDodge, ColorBurn, HardLight, SoftLight, Difference,
  Exclusion, HSLHue, HSLSaturation, HSLColor, HSLLuminosity
};

// `Disabled` is ShaderLab's `ZTest Off`: the test always passes.
enum class CompareFunction : uint8_t {
  Disabled = 0, Never = 1, Less = 2, Equal = 3, LEqual = 4, Greater = 5, NotEqual = 6, GEqual = 7, Always = 8
};

enum class CullMode : uint8_t { Off = 0, Front = 1, Back = 2 };

enum class StencilOp : uint8_t {
  Keep = 0, Zero = 1, Replace = 2, IncrSat = 3, DecrSat = 4, Invert = 5, IncrWrap = 6, DecrWrap = 7
};

// ZWrite.
enum class OnOff : uint8_t { Off = 0, On = 1 };
// ZClip, Conservative and AlphaToMask (which also take On / Off: Unity's
// documentation writes `AlphaToMask On`, its 5.4 built-in shaders `AlphaToMask True`).
enum class TrueFalse : uint8_t { False = 0, True = 1 };

// ColorWriteMask bits; 0 writes no channel. Named "0" or its channels in RGBA order.
struct ColorMask {
  static constexpr uint8_t kAlpha = 1, kBlue = 2, kGreen = 4, kRed = 8, kAll = 15;
  uint8_t bits = kAll;
  bool operator==(const ColorMask& other) const { return bits == other.bits; }
};

// A ShaderLab name of an enum value. A table may name one value twice (an
// alias); the first name is the one written.
template <typename E>
struct EnumName {
  E value;
  const char* name;
};

// The table of each enum, in the order messages list the names.
template <typename E>
const std::vector<EnumName<E>>& enumNames();

// ShaderLab's words are case-insensitive.
bool sameShaderLabWord(std::string_view a, std::string_view b);

template <typename E>
std::optional<E> enumFromName(std::string_view name) {
  for (const EnumName<E>& entry : enumNames<E>())
    if (sameShaderLabWord(entry.name, name)) return entry.value;
  return std::nullopt;
}

template <typename E>
const char* enumName(E value) {
  for (const EnumName<E>& entry : enumNames<E>())
    if (entry.value == value) return entry.name;
  return "";
}

// Unity's integer for a property-bound value: nullopt when no value has it.
template <typename E>
std::optional<E> enumFromUnityInteger(long number) {
  for (const EnumName<E>& entry : enumNames<E>())
    if (static_cast<long>(entry.value) == number) return entry.value;
  return std::nullopt;
}

// "One, Zero, SrcColor, ..." for messages.
template <typename E>
std::string enumNameList() {
  std::string list;
  for (const EnumName<E>& entry : enumNames<E>()) list += (list.empty() ? "" : ", ") + std::string(entry.name);
  return list;
}

std::optional<ColorMask> colorMaskFromName(std::string_view name);  // "0", "RGB", "a", ...
std::string colorMaskName(ColorMask mask);

// A render-state argument: a literal, or a material property (`[_SrcBlend]`)
// whose number picks the value when a material is drawn.
template <typename T>
struct StateValue {
  using Value = T;
  T value{};
  std::string property;  // without the brackets; empty for a literal

  bool fromProperty() const { return !property.empty(); }
  bool operator==(const StateValue& other) const { return value == other.value && property == other.property; }
};

struct BlendState {
  bool off = false;  // `Blend Off`
  std::optional<StateValue<int>> renderTarget;  // Blend N src dst
  StateValue<BlendFactor> src{BlendFactor::One}, dst{BlendFactor::Zero};
  std::optional<StateValue<BlendFactor>> srcAlpha, dstAlpha;
};

struct BlendOpState {
  StateValue<BlendOp> color;
  std::optional<StateValue<BlendOp>> alpha;
};

struct ColorMaskState {
  StateValue<ColorMask> mask;
  std::optional<StateValue<int>> renderTarget;
};

struct OffsetState {
  StateValue<double> factor, units;
};

// Stencil { Ref 2 Comp Always Pass Replace ... }: the entries in the order
// written, each key by its ShaderLab name.
using StencilValue = std::variant<StateValue<int>, StateValue<CompareFunction>, StateValue<StencilOp>>;
struct StencilState {
  std::vector<std::pair<std::string, StencilValue>> entries;
};

// The keys a Stencil block has, and what each takes: nullopt for a key it has not.
enum class StencilKeyKind { Number, Compare, Operation };
std::optional<std::pair<const char*, StencilKeyKind>> stencilKey(std::string_view name);

// Render state as written in a Pass, SubShader or Category. Unset fields
// inherit from the enclosing block, then take ShaderLab's defaults.
struct RenderState {
  std::optional<BlendState> blend;
  std::optional<BlendOpState> blendOp;
  std::optional<StateValue<OnOff>> zWrite;
  std::optional<StateValue<CompareFunction>> zTest;
  std::optional<StateValue<TrueFalse>> zClip, conservative, alphaToMask;
  std::optional<StateValue<CullMode>> cull;
  std::optional<ColorMaskState> colorMask;
  std::optional<OffsetState> offset;
  std::optional<StencilState> stencil;

  // Fields of `inner` win; the rest come from this state.
  RenderState overriddenBy(const RenderState& inner) const;
};

}  // namespace prism::manifest
