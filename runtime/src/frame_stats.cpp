#include "frame_stats.h"

#include <algorithm>

namespace prism::runtime {

void describeFrame(const scene::Scene& scene, const FramePlan& plan, FrameStats& stats, std::vector<DrawInfo>& draws) {
  stats.drawCalls = plan.draws.size();
  stats.batches = plan.batches;
  stats.savedByBatching = plan.savedByBatching;
  stats.lights = plan.lights;
  stats.fallbacks = plan.fallbacks;
  for (const PlannedDraw& draw : plan.draws) {
    const LoadedVariant& variant = draw.pass->variants[draw.variant];
    ++stats.drawsPerLightMode[draw.pass->lightMode];
    auto use = std::find_if(stats.variantsUsed.begin(), stats.variantsUsed.end(), [&](const VariantUse& u) {
      return u.shader == draw.loaded->name && u.pass == draw.pass->index && u.keywords == variant.keywords;
    });
    if (use == stats.variantsUsed.end()) {
      stats.variantsUsed.push_back({draw.loaded->name, draw.pass->index, draw.pass->lightMode, variant.keywords, 0});
      use = stats.variantsUsed.end() - 1;
    }
    ++use->draws;
    DrawInfo info;
    for (size_t o : draw.objects) info.objects.push_back(scene.objects[o].name);
    info.shader = draw.loaded->name;
    info.pass = draw.pass->index;
    info.lightMode = draw.pass->lightMode;
    info.keywords = variant.keywords;
    info.exactVariant = draw.exactVariant;
    info.blend = draw.state.blend.enabled ? draw.state.blend.src + " " + draw.state.blend.dst : "Off";
    info.zWrite = draw.state.zWrite;
    if (draw.light) info.light = scene.lights[draw.light->light].name;
    draws.push_back(std::move(info));
  }
}

}  // namespace prism::runtime
