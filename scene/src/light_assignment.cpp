#include "prism/scene/light_assignment.h"

#include <algorithm>

#include "prism/scene/image.h"
#include "prism/scene/unity_textures.h"

namespace prism::scene {
namespace {

// A light this many times more important than the next one takes its role
// fully; closer than that, the two modes share it.
constexpr double kFadeBand = 0.5;

double luminance(scene::Vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// The share the more important light keeps in its better mode.
double transitionWeight(double importance, double nextImportance) {
  if (nextImportance <= 0) return 1;
  return std::clamp((importance / nextImportance - 1) / kFadeBand, 0.0, 1.0);
}

}  // namespace

bool lightReaches(const scene::Light& light, scene::Vec3 center, scene::Vec3 extents) {
  if (light.type == scene::LightType::Directional) return true;
  // Distance from the light to the nearest point of the box.
  const scene::Vec3 d = light.position - center;
  const scene::Vec3 outside{std::max(0.0, std::abs(d.x) - extents.x), std::max(0.0, std::abs(d.y) - extents.y),
                           std::max(0.0, std::abs(d.z) - extents.z)};
  return scene::dot(outside, outside) < light.range * light.range;
}

double lightImportance(const scene::Light& light, scene::Vec3 point) {
  const double brightness = light.intensity * luminance(light.color);
  if (light.type == scene::LightType::Directional) return brightness;
  const scene::Vec3 d = light.position - point;
  return brightness * prism::scene::falloff(scene::dot(d, d) / (light.range * light.range));
}

const char* lightKeyword(const scene::Light& light) {
  switch (light.type) {
    case scene::LightType::Directional: return light.cookie ? "DIRECTIONAL_COOKIE" : "DIRECTIONAL";
    case scene::LightType::Point: return light.cookie ? "POINT_COOKIE" : "POINT";
    case scene::LightType::Spot: return "SPOT";
  }
  return "DIRECTIONAL";
}

ObjectLighting assignLights(const scene::Scene& scene, scene::Vec3 center, scene::Vec3 extents) {
  const size_t vertexSlots = static_cast<size_t>(std::clamp(scene.vertexLightCount, 0, 4));
  struct Candidate {
    size_t index;
    double importance;
  };
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& light = scene.lights[i];
    if (!light.enabled || light.intensity <= 0 || !lightReaches(light, center, extents)) continue;
    candidates.push_back({i, lightImportance(light, center)});
  }
  // Most important first; equal ones keep scene order.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.importance > b.importance; });
  auto light = [&](const Candidate& c) -> const scene::Light& { return scene.lights[c.index]; };

  ObjectLighting result;
  auto main = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& c) {
    return light(c).type == scene::LightType::Directional && !light(c).cookie &&
           light(c).renderMode != scene::RenderMode::NotImportant;
  });
  if (main != candidates.end()) {
    result.mainLight = WeightedLight{main->index, 1};
    candidates.erase(main);
  }

  // Pixel lights: every important one, then auto ones while slots remain.
  size_t important = 0;
  for (const Candidate& c : candidates) important += light(c).renderMode == scene::RenderMode::Important ? 1 : 0;
  size_t autoSlots = scene.pixelLightCount > static_cast<int>(important) ? scene.pixelLightCount - important : 0;
  std::vector<Candidate> rest;
  std::optional<size_t> lastAutoPixel;  // index into result.additive
  for (const Candidate& c : candidates) {
    const scene::RenderMode mode = light(c).renderMode;
    if (mode == scene::RenderMode::Important || (mode == scene::RenderMode::Auto && autoSlots > 0)) {
      if (mode == scene::RenderMode::Auto) {
        --autoSlots;
        lastAutoPixel = result.additive.size();
      }
      result.additive.push_back({c.index, 1});
    } else {
      rest.push_back(c);
    }
  }

  // The rest: point lights to the 4 vertex slots, everything else to SH. A
  // light split between two modes appears in both with complementary weights.
  auto demote = [&](size_t index, double weight) {
    const scene::Light& l = scene.lights[index];
    if (l.type == scene::LightType::Point && result.vertex.size() < vertexSlots)
      result.vertex.push_back({index, weight});
    else
      result.sphericalHarmonics.push_back({index, weight});
  };
  if (lastAutoPixel) {
    auto firstAutoRest = std::find_if(rest.begin(), rest.end(),
                                      [&](const Candidate& c) { return light(c).renderMode == scene::RenderMode::Auto; });
    if (firstAutoRest != rest.end()) {
      WeightedLight& pixel = result.additive[*lastAutoPixel];
      pixel.weight = transitionWeight(lightImportance(scene.lights[pixel.light], center), firstAutoRest->importance);
      if (pixel.weight < 1) demote(pixel.light, 1 - pixel.weight);
    }
  }
  for (size_t i = 0; i < rest.size(); ++i) {
    const bool becomesVertex = light(rest[i]).type == scene::LightType::Point && result.vertex.size() < vertexSlots;
    demote(rest[i].index, 1);
    if (!becomesVertex || result.vertex.size() != vertexSlots) continue;
    // The last vertex light shares itself with the SH, against the next point light.
    auto next = std::find_if(rest.begin() + static_cast<long>(i) + 1, rest.end(),
                             [&](const Candidate& c) { return light(c).type == scene::LightType::Point; });
    if (next == rest.end()) continue;
    WeightedLight& last = result.vertex.back();
    last.weight = transitionWeight(rest[i].importance, next->importance);
    if (last.weight < 1) result.sphericalHarmonics.push_back({last.light, 1 - last.weight});
  }
  return result;
}

}  // namespace prism::scene
