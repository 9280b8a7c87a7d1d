#include "prism/reference/vertex_lights.h"

#include <algorithm>
#include <cmath>

namespace prism::reference {

scene::Vec3 shadeFourPointLights(const std::vector<VertexLight>& lights, scene::Vec3 position, scene::Vec3 normal) {
  scene::Vec3 sum;
  for (size_t k = 0; k < lights.size() && k < 4; ++k) {
    const scene::Vec3 toLight = lights[k].position - position;
    const double squared = std::max(scene::dot(toLight, toLight), 1e-6);
    const double cosine = std::max(0.0, scene::dot(normal, toLight) / std::sqrt(squared));
    sum = sum + lights[k].color * (cosine / (1 + squared * lights[k].attenuation));
  }
  return sum;
}

}  // namespace prism::reference
