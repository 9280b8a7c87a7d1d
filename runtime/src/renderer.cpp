#include "prism/runtime/renderer.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "prism/compiler/glslang_frontend.h"
#include "prism/runtime/gpu_resources.h"
#include "prism/scene/color_space.h"
#include "prism/scene/procedural_sky.h"
#include "prism/scene/mesh.h"
#include "prism/runtime/render_target.h"
#include "prism/runtime/uniform_writer.h"
#include "prism/scene/png.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/cube_image.h"
#include "prism/scene/sampling.h"
#include "sky_shader.h"

namespace prism::runtime {
namespace {

using scene::Mat4;
using scene::Vec3;

// Interleaved vertex: position, normal, uv, colour, tangent.
constexpr uint32_t kVertexFloats = 16;
struct AttributeSlot {
  uint32_t offset;
  VkFormat format;
};

std::optional<AttributeSlot> attributeFor(const std::string& semantic) {
  std::string s;
  for (char c : semantic) s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (s == "POSITION" || s == "POSITION0" || s == "SV_POSITION") return AttributeSlot{0, VK_FORMAT_R32G32B32_SFLOAT};
  if (s == "NORMAL" || s == "NORMAL0") return AttributeSlot{12, VK_FORMAT_R32G32B32_SFLOAT};
  if (s.rfind("TEXCOORD", 0) == 0) return AttributeSlot{24, VK_FORMAT_R32G32_SFLOAT};
  if (s == "COLOR" || s == "COLOR0") return AttributeSlot{32, VK_FORMAT_R32G32B32A32_SFLOAT};
  if (s == "TANGENT" || s == "TANGENT0") return AttributeSlot{48, VK_FORMAT_R32G32B32A32_SFLOAT};
  return std::nullopt;
}

std::vector<float> vertexData(const scene::Mesh& mesh, const Mat4* toWorld) {
  std::vector<float> out;
  out.reserve(mesh.positions.size() * kVertexFloats);
  const Mat4 normalMatrix = toWorld ? scene::transpose(scene::inverse(*toWorld)) : Mat4::identity();
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    Vec3 p = mesh.positions[i];
    Vec3 n = i < mesh.normals.size() ? mesh.normals[i] : Vec3{0, 1, 0};
    if (toWorld) {
      p = scene::transformPoint(*toWorld, p);
      n = scene::normalize(scene::transformDirection(normalMatrix, n));
    }
    const auto uv = i < mesh.uvs.size() ? mesh.uvs[i] : std::array<double, 2>{0, 0};
    const float v[kVertexFloats] = {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z),
                                    float(uv[0]), float(uv[1]), 1, 1, 1, 1, 1, 0, 0, 1};
    out.insert(out.end(), v, v + kVertexFloats);
  }
  return out;
}

VkBlendFactor blendFactor(manifest::BlendFactor factor) {
  using F = manifest::BlendFactor;
  switch (factor) {
    case F::Zero: return VK_BLEND_FACTOR_ZERO;
    case F::One: return VK_BLEND_FACTOR_ONE;
    case F::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
    case F::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
    case F::OneMinusDstColor: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
    case F::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
    case F::OneMinusSrcColor: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
    case F::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
    case F::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
    case F::SrcAlphaSaturate: return VK_BLEND_FACTOR_SRC_ALPHA_SATURATE;
    case F::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  }
  return VK_BLEND_FACTOR_ONE;  // not reached: every value is handled above
}

VkBlendOp blendOp(manifest::BlendOp op) {
  using O = manifest::BlendOp;
  switch (op) {
    case O::Add: return VK_BLEND_OP_ADD;
    case O::Sub: return VK_BLEND_OP_SUBTRACT;
    case O::RevSub: return VK_BLEND_OP_REVERSE_SUBTRACT;
    case O::Min: return VK_BLEND_OP_MIN;
    case O::Max: return VK_BLEND_OP_MAX;
    default:
      // Logical and advanced operations need device features this renderer
      // does not enable (logicOp, VK_EXT_blend_operation_advanced): they add.
      return VK_BLEND_OP_ADD;
  }
}

VkCompareOp compareOp(manifest::CompareFunction function) {
  using C = manifest::CompareFunction;
  switch (function) {
    case C::Disabled: return VK_COMPARE_OP_ALWAYS;  // ZTest Off
    case C::Never: return VK_COMPARE_OP_NEVER;
    case C::Less: return VK_COMPARE_OP_LESS;
    case C::Equal: return VK_COMPARE_OP_EQUAL;
    case C::LEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
    case C::Greater: return VK_COMPARE_OP_GREATER;
    case C::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
    case C::GEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
    case C::Always: return VK_COMPARE_OP_ALWAYS;
  }
  return VK_COMPARE_OP_LESS_OR_EQUAL;  // not reached
}

VkCullModeFlags cullMode(manifest::CullMode cull) {
  switch (cull) {
    case manifest::CullMode::Off: return VK_CULL_MODE_NONE;
    case manifest::CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case manifest::CullMode::Back: return VK_CULL_MODE_BACK_BIT;
  }
  return VK_CULL_MODE_BACK_BIT;  // not reached
}

VkColorComponentFlags colorMask(manifest::ColorMask mask) {
  VkColorComponentFlags flags = 0;
  if (mask.bits & manifest::ColorMask::kRed) flags |= VK_COLOR_COMPONENT_R_BIT;
  if (mask.bits & manifest::ColorMask::kGreen) flags |= VK_COLOR_COMPONENT_G_BIT;
  if (mask.bits & manifest::ColorMask::kBlue) flags |= VK_COLOR_COMPONENT_B_BIT;
  if (mask.bits & manifest::ColorMask::kAlpha) flags |= VK_COLOR_COMPONENT_A_BIT;
  return flags;
}

// What a variant's pipeline depends on beyond its shaders, packed into one
// value: resolved render state and whether the transform mirrors.
class PipelineKey {
 public:
  PipelineKey(const PipelineState& s, bool mirrored) {
    put(s.blend.enabled, 1);
    put(static_cast<uint64_t>(s.blend.src), 4);
    put(static_cast<uint64_t>(s.blend.dst), 4);
    put(static_cast<uint64_t>(s.blend.srcAlpha), 4);
    put(static_cast<uint64_t>(s.blend.dstAlpha), 4);
    put(static_cast<uint64_t>(s.blend.op), 6);
    put(static_cast<uint64_t>(s.blend.opAlpha), 6);
    put(s.zWrite, 1);
    put(static_cast<uint64_t>(s.zTest), 4);
    put(static_cast<uint64_t>(s.cull), 2);
    put(s.colorMask.bits, 4);
    put(mirrored, 1);
  }
  bool operator==(const PipelineKey& other) const { return bits_ == other.bits_; }
  struct Hash {
    size_t operator()(const PipelineKey& key) const { return std::hash<uint64_t>()(key.bits_); }
  };

 private:
  void put(uint64_t value, int width) {
    bits_ |= value << used_;
    used_ += width;
  }
  uint64_t bits_ = 0;
  int used_ = 0;
};

// A Vulkan object destroyed with its device.
template <typename Handle, void (*Destroy)(VkDevice, Handle, const VkAllocationCallbacks*)>
struct Owned {
  VkDevice device = VK_NULL_HANDLE;
  Handle handle = VK_NULL_HANDLE;
  Owned() = default;
  Owned(VkDevice d, Handle h) : device(d), handle(h) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (handle) Destroy(device, handle, nullptr);
  }
};
using ShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using SetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using PipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = Owned<VkPipeline, vkDestroyPipeline>;
using DescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;

struct GpuTexture {
  std::unique_ptr<vk::Texture> texture;
  std::unique_ptr<vk::Sampler> sampler;
};

struct GpuMesh {
  std::unique_ptr<vk::Buffer> vertices, indices;
  uint32_t indexCount = 0;
};

// Everything one variant needs to be drawn: modules, set layouts, pipeline layout.
struct VariantPipeline {
  std::unique_ptr<ShaderModule> vertex, fragment;
  std::unique_ptr<SetLayout> sets[2];
  std::unique_ptr<PipelineLayout> layout;
  const StageReflection* reflection[2] = {nullptr, nullptr};
  std::unordered_map<PipelineKey, std::unique_ptr<Pipeline>, PipelineKey::Hash> pipelines;
};

class Frame {
 public:
  Frame(vk::Context& context, const scene::Scene& scene, const FramePlan& plan, const std::vector<scene::Mesh>& meshes,
        const RenderOptions& options, DiagnosticList& diagnostics)
      : context_(context), scene_(scene), plan_(plan), meshes_(meshes), diagnostics_(diagnostics),
        falloffTableSize_(std::max(options.falloffTableSize, 1)), falloffPrecision_(options.falloffPrecision) {}

  void prepare(vk::ColorFormat format);
  scene::Image draw(size_t drawCount);
  size_t pipelinesBound() const { return pipelinesBound_; }

 private:
  VariantPipeline& variantPipeline(const PlannedDraw& draw);
  VkPipeline pipelineFor(const PlannedDraw& draw, VariantPipeline& variant, bool mirrored);
  GpuTexture& texture(const TextureSource& source);
  GpuMesh& meshFor(const PlannedDraw& draw, size_t drawIndex);
  VkShaderModule module(const std::vector<uint32_t>& spirv);
  void createLayouts(VariantPipeline& variant);

  vk::Context& context_;
  const scene::Scene& scene_;
  const FramePlan& plan_;
  const std::vector<scene::Mesh>& meshes_;
  DiagnosticList& diagnostics_;
  int falloffTableSize_;
  scene::TexelPrecision falloffPrecision_;
  std::unique_ptr<vk::RenderTarget> target_;
  std::map<std::string, VariantPipeline> variants_;
  std::map<std::string, GpuTexture> textures_;
  std::map<size_t, GpuMesh> objectMeshes_, batchMeshes_;
  std::unique_ptr<DescriptorPool> pool_;
  std::unique_ptr<Owned<VkPipelineCache, vkDestroyPipelineCache>> pipelineCache_;
  std::unique_ptr<vk::Buffer> uniforms_;
  struct Bound {
    VariantPipeline* variant = nullptr;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkDescriptorSet sets[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
    GpuMesh* mesh = nullptr;
  };
  std::vector<Bound> bound_;
  size_t pipelinesBound_ = 0;

  // The procedural sky, drawn first behind everything.
  void prepareSky();
  struct Sky {
    VariantPipeline program;
    std::unique_ptr<Pipeline> pipeline;
    std::unique_ptr<vk::Buffer> uniforms;
    VkDescriptorSet sets[2] = {VK_NULL_HANDLE, VK_NULL_HANDLE};
    StageReflection reflection[2];
  };
  std::unique_ptr<Sky> sky_;
};

// The sky's two stages, compiled once per process with the same pipeline as shaders.
StageReflection compileSkyStage(ShaderStage stage, std::vector<uint32_t>& spirv) {
  DiagnosticList diagnostics;
  SourceFileCache files;
  const std::string entry = stage == ShaderStage::Vertex ? "SkyVertex" : "SkyFragment";
  IncludeResolver resolver;
  auto text = preprocessStage({stage, entry, kSkyShader, "", "prism-sky.hlsl"}, resolver, files, diagnostics);
  std::optional<std::vector<uint32_t>> words;
  if (text) words = compileStage(*text, stage, entry, "prism-sky.hlsl", files, diagnostics);
  if (words) words = optimizeSpirv(*words, OptimizationLevel::Performance, {}, diagnostics);
  std::optional<StageReflection> reflection;
  if (words) reflection = reflectSpirv(*words, {}, diagnostics);
  if (words) words = stripSpirv(*words, false, {}, diagnostics);
  if (!words || !reflection || diagnostics.hasErrors()) {
    std::string why;
    for (const Diagnostic& d : diagnostics) why += formatDiagnostic(d) + "; ";
    throw vk::Error("the sky shader does not compile: " + why);
  }
  spirv = *words;
  return *reflection;
}

VariantPipeline& Frame::variantPipeline(const PlannedDraw& draw) {
  const manifest::Variant& v = draw.pass->variants[draw.variant];
  const std::string key = v.vertexBlob + v.fragmentBlob;
  auto it = variants_.find(key);
  if (it != variants_.end()) return it->second;
  VariantPipeline& p = variants_[key];
  const VkDevice device = context_.device();
  const LoadedBlob& vertex = draw.loaded->blobs.at(v.vertexBlob);
  const LoadedBlob& fragment = draw.loaded->blobs.at(v.fragmentBlob);
  p.reflection[0] = &vertex.reflection;
  p.reflection[1] = &fragment.reflection;
  p.vertex = std::make_unique<ShaderModule>(device, module(vertex.spirv));
  p.fragment = std::make_unique<ShaderModule>(device, module(fragment.spirv));
  createLayouts(p);
  return p;
}

// Descriptor set layouts (set 0: vertex stage, set 1: fragment stage) and
// the pipeline layout, from the two stages' reflection.
void Frame::createLayouts(VariantPipeline& p) {
  const VkDevice device = context_.device();
  VkDescriptorSetLayout handles[2];
  for (int stage = 0; stage < 2; ++stage) {
    const StageReflection& r = *p.reflection[stage];
    const VkShaderStageFlags flags = stage == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT;
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (const UniformBuffer& b : r.uniformBuffers)
      bindings.push_back({b.binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, flags, nullptr});
    for (const TextureBinding& t : r.textures)
      bindings.push_back({t.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, flags, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = static_cast<uint32_t>(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
    p.sets[stage] = std::make_unique<SetLayout>(device, layout);
    handles[stage] = layout;
  }
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 2;
  info.pSetLayouts = handles;
  VkPipelineLayout layout;
  VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  p.layout = std::make_unique<PipelineLayout>(device, layout);
}

VkShaderModule Frame::module(const std::vector<uint32_t>& spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size() * 4;
  info.pCode = spirv.data();
  VkShaderModule m;
  VK_CHECK(vkCreateShaderModule(context_.device(), &info, nullptr, &m));
  return m;
}

VkPipeline Frame::pipelineFor(const PlannedDraw& draw, VariantPipeline& variant, bool mirrored) {
  const PipelineState& s = draw.state;
  const PipelineKey key(s, mirrored);
  if (auto it = variant.pipelines.find(key); it != variant.pipelines.end()) return it->second->handle;

  const StageReflection& vertex = *variant.reflection[0];
  std::vector<VkVertexInputAttributeDescription> attributes;
  for (const StageVariable& input : vertex.inputs) {
    auto slot = attributeFor(input.semantic);
    if (!slot) throw vk::Error("vertex input '" + input.name + "' has semantic '" + input.semantic +
                               "', which Prism's meshes do not provide (POSITION, NORMAL, TEXCOORDn, COLOR, TANGENT)");
    attributes.push_back({input.location, 0, slot->format, slot->offset});
  }
  const VkVertexInputBindingDescription binding{0, kVertexFloats * 4, VK_VERTEX_INPUT_RATE_VERTEX};
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = attributes.empty() ? 0 : 1;  // a full-screen pass reads no vertices
  vertexInput.pVertexBindingDescriptions = &binding;
  vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
  vertexInput.pVertexAttributeDescriptions = attributes.data();

  const std::string vertexEntry = vertex.entryPoint, fragmentEntry = variant.reflection[1]->entryPoint;
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = variant.vertex->handle;
  stages[0].pName = vertexEntry.c_str();
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = variant.fragment->handle;
  stages[1].pName = fragmentEntry.c_str();

  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  const VkViewport viewport = target_->viewport();
  const VkRect2D scissor = target_->scissor();
  VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewportState.viewportCount = 1;
  viewportState.pViewports = &viewport;
  viewportState.scissorCount = 1;
  viewportState.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = cullMode(s.cull);
  // Meshes wind clockwise seen from outside (mesh.h); a mirroring transform flips that.
  raster.frontFace = mirrored ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
  raster.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = s.zWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = compareOp(s.zTest);
  VkPipelineColorBlendAttachmentState attachment{};
  attachment.blendEnable = s.blend.enabled ? VK_TRUE : VK_FALSE;
  attachment.srcColorBlendFactor = blendFactor(s.blend.src);
  attachment.dstColorBlendFactor = blendFactor(s.blend.dst);
  attachment.colorBlendOp = blendOp(s.blend.op);
  attachment.srcAlphaBlendFactor = blendFactor(s.blend.srcAlpha);
  attachment.dstAlphaBlendFactor = blendFactor(s.blend.dstAlpha);
  attachment.alphaBlendOp = blendOp(s.blend.opAlpha);
  attachment.colorWriteMask = colorMask(s.colorMask);
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &attachment;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewportState;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.layout = variant.layout->handle;
  info.renderPass = target_->renderPass();
  VkPipeline pipeline;
  VK_CHECK(vkCreateGraphicsPipelines(context_.device(), pipelineCache_->handle, 1, &info, nullptr, &pipeline));
  auto& slot = variant.pipelines[key];
  slot = std::make_unique<Pipeline>(context_.device(), pipeline);
  return pipeline;
}

scene::Image toLinear(scene::Image image) {
  for (size_t i = 0; i < image.pixels.size(); ++i)
    if (i % 4 != 3) image.pixels[i] = static_cast<float>(scene::srgbToLinear(image.pixels[i]));
  return image;
}

GpuTexture& Frame::texture(const TextureSource& source) {
  const std::string key = std::to_string(static_cast<int>(source.kind)) + ":" + source.name + ":" +
                          std::to_string(source.light) + (source.repeat ? "r" : "c");
  if (auto it = textures_.find(key); it != textures_.end()) return it->second;
  const bool linearScene = scene_.colorSpace == scene::ColorSpace::Linear;
  std::vector<scene::Image> layers;
  DiagnosticList& d = diagnostics_;
  auto fail = [&](const std::string& why) -> GpuTexture& { throw vk::Error(why); };
  switch (source.kind) {
    case TextureSource::Kind::Default: {
      auto image = scene::defaultTexture(source.name);
      if (!image) return fail("unknown default texture '" + source.name + "'");
      // Colour defaults are sRGB values, like textures imported as colour.
      layers.push_back(linearScene && source.name != "bump" ? toLinear(*image) : *image);
      break;
    }
    case TextureSource::Kind::File: {
      auto image = scene::loadPng(source.name, d);
      if (!image) return fail("cannot load texture '" + source.name + "'");
      // Unity's uv (0, 0) is the bottom-left of the picture; Vulkan's v = 0 is its first row.
      layers.push_back(scene::flipRows(linearScene ? toLinear(*image) : *image));
      break;
    }
    case TextureSource::Kind::Falloff:
      layers.push_back(scene::withPrecision(scene::falloffTable(falloffTableSize_), falloffPrecision_));
      break;
    case TextureSource::Kind::DefaultSpotCookie: layers.push_back(scene::defaultSpotCookie()); break;
    case TextureSource::Kind::LightCookie2D: {
      auto image = scene::loadPng(source.name, d);
      if (!image) return fail("cannot load cookie '" + source.name + "'");
      layers.push_back(scene::flipRows(*image));
      break;
    }
    case TextureSource::Kind::LightCookieCube: {
      const scene::Cookie& cookie = *scene_.lights[source.light].cookie;
      std::optional<scene::CubeImage> cube;
      if (cookie.cross) {
        cube = scene::loadCubeCross(cookie.image, d);
      } else {
        std::array<std::string, 6> faces;
        for (size_t i = 0; i < 6 && i < cookie.faces.size(); ++i) faces[i] = cookie.faces[i];
        cube = scene::loadCubeFaces(faces, d);
      }
      if (!cube) return fail("cannot load the cube cookie of light '" + scene_.lights[source.light].name + "'");
      for (const scene::Image& face : cube->faces) layers.push_back(face);
      break;
    }
  }
  const scene::Image& first = layers.front();
  std::vector<float> texels;
  for (const scene::Image& layer : layers) texels.insert(texels.end(), layer.pixels.begin(), layer.pixels.end());
  GpuTexture& gpu = textures_[key];
  gpu.texture = std::make_unique<vk::Texture>(context_, first.width, first.height, VK_FORMAT_R32G32B32A32_SFLOAT,
                                              layers.size() == 6 ? vk::TextureType::Cube : vk::TextureType::Texture2D);
  gpu.texture->upload(texels.data(), texels.size() * sizeof(float));
  gpu.sampler = std::make_unique<vk::Sampler>(context_, vk::Filter::Linear,
                                              source.repeat ? vk::AddressMode::Repeat : vk::AddressMode::ClampToEdge);
  return gpu;
}

GpuMesh& Frame::meshFor(const PlannedDraw& draw, size_t drawIndex) {
  const bool batched = draw.objects.size() > 1;
  auto& cache = batched ? batchMeshes_ : objectMeshes_;
  const size_t key = batched ? drawIndex : draw.objects[0];
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  for (size_t object : draw.objects) {
    const scene::Mesh& mesh = meshes_[object];
    const Mat4 world = scene_.objects[object].localToWorld();
    const uint32_t base = static_cast<uint32_t>(vertices.size() / kVertexFloats);
    const std::vector<float> v = vertexData(mesh, batched ? &world : nullptr);
    vertices.insert(vertices.end(), v.begin(), v.end());
    for (uint32_t i : mesh.indices) indices.push_back(base + i);
  }
  GpuMesh& gpu = cache[key];
  gpu.vertices = std::make_unique<vk::Buffer>(context_, vertices.size() * 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                              vk::MemoryKind::HostVisible);
  gpu.vertices->upload(vertices.data(), vertices.size() * 4);
  gpu.indices = std::make_unique<vk::Buffer>(context_, indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                             vk::MemoryKind::HostVisible);
  gpu.indices->upload(indices.data(), indices.size() * 4);
  gpu.indexCount = static_cast<uint32_t>(indices.size());
  return gpu;
}

void Frame::prepare(vk::ColorFormat format) {
  target_ = std::make_unique<vk::RenderTarget>(context_, scene_.width, scene_.height, format);
  const VkDevice device = context_.device();
  // Pipelines are also kept per variant and state; the driver's cache shares work between them.
  VkPipelineCacheCreateInfo cacheInfo{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  VkPipelineCache cache;
  VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
  pipelineCache_ = std::make_unique<Owned<VkPipelineCache, vkDestroyPipelineCache>>(device, cache);
  // One pool and one uniform buffer for the whole frame.
  const uint32_t draws = static_cast<uint32_t>(std::max<size_t>(plan_.draws.size(), 1));
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4 * draws + 2},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 32 * draws}};
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = 2 * draws + 2;  // and the sky's
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VkDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
  pool_ = std::make_unique<DescriptorPool>(device, pool);
  if (scene_.ambient.sky) prepareSky();

  const VkDeviceSize alignment = std::max<VkDeviceSize>(context_.properties().limits.minUniformBufferOffsetAlignment, 16);
  auto aligned = [&](VkDeviceSize n) { return (n + alignment - 1) / alignment * alignment; };
  struct Pending {
    VkDeviceSize offset;
    std::vector<uint8_t> bytes;
  };
  std::vector<Pending> uniformData;
  VkDeviceSize total = 0;
  std::vector<std::vector<std::pair<uint32_t, VkDeviceSize>>> bufferOffsets(plan_.draws.size() * 2);

  for (size_t i = 0; i < plan_.draws.size(); ++i) {
    const PlannedDraw& draw = plan_.draws[i];
    Bound b;
    b.variant = &variantPipeline(draw);
    const bool mirrored = draw.objects.size() == 1 && [&] {
      const Mat4 m = scene_.objects[draw.objects[0]].localToWorld();
      const double det = m.at(0, 0) * (m.at(1, 1) * m.at(2, 2) - m.at(1, 2) * m.at(2, 1)) -
                         m.at(0, 1) * (m.at(1, 0) * m.at(2, 2) - m.at(1, 2) * m.at(2, 0)) +
                         m.at(0, 2) * (m.at(1, 0) * m.at(2, 1) - m.at(1, 1) * m.at(2, 0));
      return det < 0;
    }();
    b.pipeline = pipelineFor(draw, *b.variant, mirrored);
    b.mesh = &meshFor(draw, i);
    VkDescriptorSetLayout layouts[2] = {b.variant->sets[0]->handle, b.variant->sets[1]->handle};
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 2;
    alloc.pSetLayouts = layouts;
    VK_CHECK(vkAllocateDescriptorSets(device, &alloc, b.sets));
    for (int stage = 0; stage < 2; ++stage) {
      for (const UniformBuffer& block : b.variant->reflection[stage]->uniformBuffers) {
        UniformWriter writer(block);
        for (const auto& [name, value] : draw.values) writer.set(name, value);
        for (const auto& [name, matrix] : draw.matrices) writer.setMatrix(name, matrix);
        bufferOffsets[i * 2 + stage].push_back({block.binding, total});
        uniformData.push_back({total, writer.bytes()});
        total += aligned(std::max<VkDeviceSize>(block.size, 16));
      }
    }
    bound_.push_back(b);
  }
  uniforms_ = std::make_unique<vk::Buffer>(context_, std::max<VkDeviceSize>(total, 16), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                           vk::MemoryKind::HostVisible);
  for (const Pending& p : uniformData) uniforms_->upload(p.bytes.data(), p.bytes.size(), p.offset);

  for (size_t i = 0; i < plan_.draws.size(); ++i) {
    const PlannedDraw& draw = plan_.draws[i];
    Bound& b = bound_[i];
    std::vector<VkWriteDescriptorSet> writes;
    std::vector<std::unique_ptr<VkDescriptorBufferInfo>> bufferInfos;
    std::vector<std::unique_ptr<VkDescriptorImageInfo>> imageInfos;
    for (int stage = 0; stage < 2; ++stage) {
      const StageReflection& r = *b.variant->reflection[stage];
      size_t blockIndex = 0;
      for (const UniformBuffer& block : r.uniformBuffers) {
        auto info = std::make_unique<VkDescriptorBufferInfo>(VkDescriptorBufferInfo{
            uniforms_->handle(), bufferOffsets[i * 2 + stage][blockIndex++].second, std::max<VkDeviceSize>(block.size, 16)});
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = b.sets[stage];
        w.dstBinding = block.binding;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w.pBufferInfo = info.get();
        writes.push_back(w);
        bufferInfos.push_back(std::move(info));
      }
      for (const TextureBinding& t : r.textures) {
        auto source = draw.textures.find(t.name);
        TextureSource fallback;
        fallback.name = t.dimension == "Cube" ? "white" : "gray";
        if (source == draw.textures.end() && t.dimension == "Cube")
          throw vk::Error("no cube texture for '" + t.name + "'");
        GpuTexture& gpu = texture(source != draw.textures.end() ? source->second : fallback);
        auto info = std::make_unique<VkDescriptorImageInfo>(
            VkDescriptorImageInfo{gpu.sampler->handle(), gpu.texture->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = b.sets[stage];
        w.dstBinding = t.binding;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = info.get();
        writes.push_back(w);
        imageInfos.push_back(std::move(info));
      }
    }
    vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  }
}

void Frame::prepareSky() {
  sky_ = std::make_unique<Sky>();
  Sky& sky = *sky_;
  const VkDevice device = context_.device();
  std::vector<uint32_t> vertexSpirv, fragmentSpirv;
  sky.reflection[0] = compileSkyStage(ShaderStage::Vertex, vertexSpirv);
  sky.reflection[1] = compileSkyStage(ShaderStage::Fragment, fragmentSpirv);
  VariantPipeline& p = sky.program;
  p.reflection[0] = &sky.reflection[0];
  p.reflection[1] = &sky.reflection[1];
  p.vertex = std::make_unique<ShaderModule>(device, module(vertexSpirv));
  p.fragment = std::make_unique<ShaderModule>(device, module(fragmentSpirv));
  createLayouts(p);
  VkDescriptorSetLayout handles[2] = {p.sets[0]->handle, p.sets[1]->handle};

  // Uniforms: only the fragment stage reads any.
  const scene::ProceduralSky& s = *scene_.ambient.sky;
  Vec3 sunDirection, sunColor;
  skySun(scene_, sunDirection, sunColor);
  const bool gammaOutput = scene_.colorSpace == scene::ColorSpace::Gamma;
  std::vector<uint8_t> bytes;
  VkDeviceSize size = 16;
  for (const UniformBuffer& block : sky.reflection[1].uniformBuffers) {
    UniformWriter writer(block);
    writer.setMatrix("_InverseViewProjection", scene::inverse(plan_.projection * plan_.view));
    auto linear = [&](Vec3 c) { return std::vector<double>{c.x, c.y, c.z}; };
    writer.set("_SkyZenith", linear(s.zenith));
    writer.set("_SkyHorizon", linear(s.horizon));
    writer.set("_SkyGround", linear(s.ground));
    writer.set("_SunDirection", linear(sunDirection));
    writer.set("_SunColor", linear(sunColor));
    writer.set("_SunSize", {s.sunSize});
    writer.set("_SunIntensity", {s.sunIntensity});
    writer.set("_Exposure", {s.exposure * scene_.ambient.intensity});
    writer.set("_GammaOutput", {gammaOutput ? 1.0 : 0.0});
    bytes = writer.bytes();
    size = std::max<VkDeviceSize>(block.size, 16);
  }
  sky.uniforms = std::make_unique<vk::Buffer>(context_, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryKind::HostVisible);
  if (!bytes.empty()) sky.uniforms->upload(bytes.data(), bytes.size());
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_->handle;
  alloc.descriptorSetCount = 2;
  alloc.pSetLayouts = handles;
  VK_CHECK(vkAllocateDescriptorSets(device, &alloc, sky.sets));
  for (const UniformBuffer& block : sky.reflection[1].uniformBuffers) {
    VkDescriptorBufferInfo info{sky.uniforms->handle(), 0, size};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = sky.sets[1];
    w.dstBinding = block.binding;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w.pBufferInfo = &info;
    vkUpdateDescriptorSets(device, 1, &w, 0, nullptr);
  }

  // No vertex input, no depth test or write: the sky lies behind everything.
  PlannedDraw background;
  background.state.zWrite = false;
  background.state.zTest = manifest::CompareFunction::Always;
  background.state.cull = manifest::CullMode::Off;
  pipelineFor(background, p, false);
  sky.pipeline = std::move(p.pipelines.begin()->second);
  p.pipelines.clear();
}

scene::Image Frame::draw(size_t drawCount) {
  const scene::Vec4 bg = scene_.camera.background;
  const bool linearTarget = scene_.colorSpace == scene::ColorSpace::Linear;
  const std::array<float, 4> clear = {
      float(linearTarget ? scene::srgbToLinear(bg.x) : bg.x), float(linearTarget ? scene::srgbToLinear(bg.y) : bg.y),
      float(linearTarget ? scene::srgbToLinear(bg.z) : bg.z), float(bg.w)};
  pipelinesBound_ = 0;
  context_.submitAndWait([&](VkCommandBuffer cmd) {
    target_->begin(cmd, clear);
    if (sky_) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, sky_->pipeline->handle);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, sky_->program.layout->handle, 0, 2, sky_->sets, 0,
                              nullptr);
      vkCmdDraw(cmd, 3, 1, 0, 0);
    }
    VkPipeline current = VK_NULL_HANDLE;
    for (size_t i = 0; i < drawCount && i < bound_.size(); ++i) {
      const Bound& b = bound_[i];
      if (b.pipeline != current) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.pipeline);
        current = b.pipeline;
        ++pipelinesBound_;
      }
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.variant->layout->handle, 0, 2, b.sets, 0, nullptr);
      const VkDeviceSize offset = 0;
      const VkBuffer vertexBuffer = b.mesh->vertices->handle();
      vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
      vkCmdBindIndexBuffer(cmd, b.mesh->indices->handle(), 0, VK_INDEX_TYPE_UINT32);
      vkCmdDrawIndexed(cmd, b.mesh->indexCount, 1, 0, 0, 0);
    }
    target_->end(cmd);
  });
  const vk::Pixels pixels = target_->readback();
  scene::Image image;
  image.width = static_cast<int>(pixels.width);
  image.height = static_cast<int>(pixels.height);
  if (!pixels.rgba32f.empty()) {
    image.pixels = pixels.rgba32f;
  } else {
    image.pixels.resize(pixels.rgba8.size());
    for (size_t i = 0; i < pixels.rgba8.size(); ++i) image.pixels[i] = pixels.rgba8[i] / 255.0f;
  }
  return image;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::optional<RenderResult> renderScene(const scene::Scene& scene, const RenderOptions& options,
                                        DiagnosticList& diagnostics) {
  std::optional<SceneMeshes> sceneMeshes = loadSceneMeshes(scene, diagnostics);
  if (!sceneMeshes) return std::nullopt;
  const std::vector<scene::Mesh>& meshes = sceneMeshes->meshes;
  CompileOptions compile = options.compile;
  compile.colorSpace = scene.colorSpace == scene::ColorSpace::Linear ? ColorSpace::Linear : ColorSpace::Gamma;
  compile.noteDescriptorLayouts = false;
  ShaderCache shaders({options.embeddedShaders, options.manifestDirectory}, compile);
  auto plan = planFrame(scene, sceneMeshes->infos, shaders, options.plan, diagnostics);
  if (!plan) return std::nullopt;
  for (const PlannedDraw& draw : plan->draws) {
    const std::string wanted = compile.colorSpace == ColorSpace::Linear ? "linear" : "gamma";
    if (draw.loaded->colorSpace != wanted) {
      diagnostics.error({scene.file, 0, 0}, "shader '" + draw.loaded->name + "' was compiled for " +
                                                draw.loaded->colorSpace + " space but the scene is " + wanted);
      return std::nullopt;
    }
  }

  auto context = vk::Context::create(options.device, diagnostics);
  if (!context) return std::nullopt;
  for (const PlannedDraw& draw : plan->draws)
    if (draw.loaded->halfPrecision && !context->float16Shaders()) {
      diagnostics.error({scene.file, 0, 0}, "shader '" + draw.loaded->name + "' was compiled with --half but device '" +
                                                context->deviceName() + "' has no shaderFloat16");
      return std::nullopt;
    }
  RenderResult result;
  const bool ok = vk::guarded(diagnostics, [&] {
    Frame frame(*context, scene, *plan, meshes, options, diagnostics);
    const vk::ColorFormat format = options.floatTarget ? vk::ColorFormat::Rgba32Float
                                   : scene.colorSpace == scene::ColorSpace::Linear ? vk::ColorFormat::Rgba8Srgb
                                                                                    : vk::ColorFormat::Rgba8Unorm;
    frame.prepare(format);
    if (options.frameDebug)
      for (size_t k = 1; k <= plan->draws.size(); ++k) result.afterEachDraw.push_back(frame.draw(k));
    result.image = frame.draw(plan->draws.size());
    for (int i = 0; i < options.timedFrames; ++i) {
      const auto start = std::chrono::steady_clock::now();
      frame.draw(plan->draws.size());
      result.frameSeconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    result.stats.pipelinesBound = frame.pipelinesBound();
  });
  result.validationMessages = context->validationMessages();
  if (!ok) return std::nullopt;

  FrameStats& stats = result.stats;
  stats.device = context->deviceName();
  stats.drawCalls = plan->draws.size();
  stats.batches = plan->batches;
  stats.savedByBatching = plan->savedByBatching;
  stats.lights = plan->lights;
  stats.fallbacks = plan->fallbacks;
  for (const PlannedDraw& draw : plan->draws) {
    const manifest::Variant& variant = draw.pass->variants[draw.variant];
    const std::string lightMode = draw.pass->lightMode.value_or("");
    ++stats.drawsPerLightMode[lightMode];
    auto use = std::find_if(stats.variantsUsed.begin(), stats.variantsUsed.end(), [&](const VariantUse& u) {
      return u.shader == draw.loaded->name && u.pass == draw.pass->index && u.keywords == variant.keywords;
    });
    if (use == stats.variantsUsed.end()) {
      stats.variantsUsed.push_back({draw.loaded->name, draw.pass->index, lightMode, variant.keywords, 0});
      use = stats.variantsUsed.end() - 1;
    }
    ++use->draws;
    DrawInfo info;
    for (size_t o : draw.objects) info.objects.push_back(scene.objects[o].name);
    info.shader = draw.loaded->name;
    info.pass = draw.pass->index;
    info.lightMode = lightMode;
    info.keywords = variant.keywords;
    info.exactVariant = draw.exactVariant;
    info.blend = draw.state.blend.enabled ? std::string(manifest::enumName(draw.state.blend.src)) + " " +
                                                manifest::enumName(draw.state.blend.dst)
                                          : "Off";
    info.zWrite = draw.state.zWrite;
    if (draw.light) info.light = scene.lights[draw.light->light].name;
    result.draws.push_back(std::move(info));
  }
  (void)joined;
  return result;
}

}  // namespace prism::runtime
