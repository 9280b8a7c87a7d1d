#pragma once
// The one vertex layout the renderer draws with: interleaved position, normal,
// uv, colour and tangent, and how a vertex stage's inputs map onto it by
// HLSL semantic.

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "prism/manifest/reflection.h"
#include "prism/scene/math.h"
#include "prism/scene/mesh.h"

namespace prism::runtime {

constexpr uint32_t kVertexFloats = 16;

// The mesh's vertices in this layout; with `toWorld`, transformed (batching).
std::vector<float> vertexData(const scene::Mesh& mesh, const scene::Mat4* toWorld);

// One attribute per input of the vertex stage; throws vk::Error for a
// semantic the meshes do not provide.
std::vector<VkVertexInputAttributeDescription> vertexAttributes(const StageReflection& vertex);

}  // namespace prism::runtime
