#include "prism/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "prism/scene/color_space.h"
#include "prism/reference/falloff.h"
#include "prism/reference/light_source.h"
#include "prism/reference/object_lighting.h"
#include "prism/reference/sky.h"
#include "prism/reference/standard_brdf.h"
#include "prism/scene/mesh.h"
#include "prism/scene/unity_textures.h"
#include "prism/scene/sampling.h"

namespace prism::reference {
namespace {

using scene::Mat4;
using scene::Vec3;
using scene::Vec4;

// What the standard model's vertex program passes on.
struct VertexOutput {
  Vec4 clip;
  Vec3 world, normal, vertexLight;
  double u = 0, v = 0;
};

std::optional<scene::Mesh> meshOf(const scene::Object& object, DiagnosticList& diagnostics) {
  const std::string& p = object.mesh.primitive;
  if (p == "sphere") return scene::makeSphere();
  if (p == "cube") return scene::makeCube();
  if (p == "plane") return scene::makePlane();
  if (p == "quad") return scene::makeQuad();
  return scene::loadObj(object.mesh.objFile, diagnostics);
}

// Triangles joined by shared vertices form one smooth surface (union-find).
std::vector<int32_t> smoothSurfaces(const scene::Mesh& mesh) {
  std::vector<size_t> parent(mesh.positions.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 1; k < 3; ++k) parent[root(mesh.indices[t + k])] = root(mesh.indices[t]);
  std::vector<int32_t> surface(mesh.indices.size() / 3);
  for (size_t t = 0; t < surface.size(); ++t) surface[t] = static_cast<int32_t>(root(mesh.indices[t * 3]));
  return surface;
}

bool depthPasses(DepthTest test, double incoming, double stored) {
  switch (test) {
    case DepthTest::Never: return false;
    case DepthTest::Less: return incoming < stored;
    case DepthTest::Equal: return incoming == stored;
    case DepthTest::LessEqual: return incoming <= stored;
    case DepthTest::Greater: return incoming > stored;
    case DepthTest::NotEqual: return incoming != stored;
    case DepthTest::GreaterEqual: return incoming >= stored;
    case DepthTest::Always: return true;
  }
  return true;
}

double determinant3(const Mat4& m) {
  return m.at(0, 0) * (m.at(1, 1) * m.at(2, 2) - m.at(1, 2) * m.at(2, 1)) -
         m.at(0, 1) * (m.at(1, 0) * m.at(2, 2) - m.at(1, 2) * m.at(2, 0)) +
         m.at(0, 2) * (m.at(1, 0) * m.at(2, 1) - m.at(1, 1) * m.at(2, 0));
}

Vec3 clamp0(Vec3 c) { return {std::max(0.0, c.x), std::max(0.0, c.y), std::max(0.0, c.z)}; }

class ReferenceFrame {
 public:
  ReferenceFrame(const scene::Scene& scene, const ReferenceOptions& options, const std::vector<LightSource>& lights,
                 const std::vector<int>& lightSlot)
      : scene_(scene), options_(options), lights_(lights), lightSlot_(lightSlot),
        falloff_(options.lighting.falloffLookup, options.lighting.falloffTableSize),
        gamma_(scene.colorSpace == scene::ColorSpace::Gamma) {
    const scene::Camera& camera = scene.camera;
    viewProjection_ = scene::perspective(camera.fieldOfView, double(scene.width) / scene.height, camera.nearPlane,
                                        camera.farPlane) *
                      scene::inverse(scene::trs(camera.position, camera.rotation, {1, 1, 1}));
    image_.width = scene.width;
    image_.height = scene.height;
    image_.colorSpace = scene.colorSpace;
    const size_t pixels = static_cast<size_t>(scene.width) * scene.height;
    Coverage& c = image_.coverage;
    c.width = scene.width;
    c.height = scene.height;
    c.object.assign(pixels, -1);
    c.surface.assign(pixels, -1);
    c.triangle.assign(pixels, -1);
    c.depth.assign(pixels, 1.0);
    c.runnerUpDepth.assign(pixels, 1.0);
    depth_.assign(pixels, 1.0);
    clearBackground();
  }

  void drawObject(size_t index, const scene::Mesh& mesh, const StandardMaterial& material);
  ReferenceImage take() { return std::move(image_); }

 private:
  void clearBackground();
  // Keeps the nearest depth of the surfaces other than the one seen, for depth ties.
  void noteCompetitor(size_t pixel, int32_t object, int32_t surface, double depth);
  Vec3 shade(const VertexOutput& in, const StandardMaterial& material, const ObjectLightingPlan& plan,
             const PixelLightRole* light, bool basePass) const;

  const scene::Scene& scene_;
  const ReferenceOptions& options_;
  const std::vector<LightSource>& lights_;
  const std::vector<int>& lightSlot_;  // scene light index -> index into lights_ (or -1)
  Falloff falloff_;
  bool gamma_;
  Mat4 viewProjection_;
  ReferenceImage image_;
  std::vector<double> depth_;
};

void ReferenceFrame::clearBackground() {
  const size_t pixels = static_cast<size_t>(image_.width) * image_.height;
  if (!scene_.ambient.sky) {
    const Vec4 bg = scene_.camera.background;
    const Vec3 clear = gamma_ ? Vec3{bg.x, bg.y, bg.z} : srgbToLinear(Vec3{bg.x, bg.y, bg.z});
    image_.color.assign(pixels, clear);
    return;
  }
  // The sky: the view ray through each pixel centre, from the near to the far plane.
  image_.color.resize(pixels);
  const Mat4 inverse = scene::inverse(viewProjection_);
  const SkySun sun = skySunOf(scene_);
  for (int y = 0; y < image_.height; ++y)
    for (int x = 0; x < image_.width; ++x) {
      const double nx = (x + 0.5) / image_.width * 2 - 1, ny = (y + 0.5) / image_.height * 2 - 1;
      const Vec4 nearPoint = inverse * Vec4{nx, ny, 0, 1}, farPoint = inverse * Vec4{nx, ny, 1, 1};
      const Vec3 a{nearPoint.x / nearPoint.w, nearPoint.y / nearPoint.w, nearPoint.z / nearPoint.w};
      const Vec3 b{farPoint.x / farPoint.w, farPoint.y / farPoint.w, farPoint.z / farPoint.w};
      const Vec3 radiance = skyRadianceAlong(*scene_.ambient.sky, scene::normalize(b - a), sun) * scene_.ambient.intensity;
      image_.color[static_cast<size_t>(y) * image_.width + x] = gamma_ ? linearToSrgb(radiance) : radiance;
    }
}

void ReferenceFrame::noteCompetitor(size_t p, int32_t object, int32_t surface, double depth) {
  Coverage& c = image_.coverage;
  const bool sameSurface = c.object[p] == object && c.surface[p] == surface;
  if (depth < c.depth[p]) {
    // The fragment becomes the nearest: the surface seen so far is a competitor.
    if (!sameSurface && c.object[p] >= 0) c.runnerUpDepth[p] = std::min(c.runnerUpDepth[p], c.depth[p]);
  } else if (!sameSurface) {
    c.runnerUpDepth[p] = std::min(c.runnerUpDepth[p], depth);
  }
}

Vec3 ReferenceFrame::shade(const VertexOutput& in, const StandardMaterial& material, const ObjectLightingPlan& plan,
                           const PixelLightRole* role, bool basePass) const {
  const Vec3 n = scene::normalize(in.normal);
  const Vec4 texel = scene::sampleBilinear(material.albedo, in.u, in.v, true);
  const Vec3 albedo = Vec3{texel.x, texel.y, texel.z} * material.tint;
  const MetallicSurface surface = diffuseAndSpecularFromMetallic(albedo, material.metallic, gamma_);

  BrdfInputs b;
  b.diffuse = surface.diffuse;
  b.specular = surface.specular;
  b.oneMinusReflectivity = surface.oneMinusReflectivity;
  b.smoothness = material.smoothness;
  b.normal = n;
  b.view = scene::normalize(scene_.camera.position - in.world);
  b.lightDirection = {0, 0, 1};  // no light: colour 0, any direction
  if (role) {
    const scene::Light& light = scene_.lights[role->light];
    const LightAtPoint at = lights_[lightSlot_[role->light]].at(in.world, falloff_);
    b.lightDirection = at.direction;
    b.lightColor = shaderLightColor(scene_, light, role->weight) * at.attenuation;
  }
  b.lightNdotL = std::clamp(scene::dot(n, b.lightDirection), 0.0, 1.0);
  if (basePass) b.indirectDiffuse = (plan.vertex.empty() ? Vec3{} : in.vertexLight) + clamp0(shadeSh9(plan.sh, n, gamma_));
  return brdfPbs(b, gamma_);
}

void ReferenceFrame::drawObject(size_t index, const scene::Mesh& mesh, const StandardMaterial& material) {
  const scene::Object& object = scene_.objects[index];
  const Mat4 world = object.localToWorld();
  const Mat4 normalMatrix = scene::transpose(scene::inverse(world));
  const scene::Bounds bounds = transformBounds(meshBounds(mesh), world);
  const ObjectLightingPlan plan = planObjectLighting(scene_, bounds.center, bounds.extents, options_.lighting);

  std::vector<VertexOutput> vertices(mesh.positions.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    VertexOutput& o = vertices[i];
    o.world = scene::transformPoint(world, mesh.positions[i]);
    o.clip = viewProjection_ * Vec4{o.world.x, o.world.y, o.world.z, 1};
    o.normal = scene::normalize(scene::transformDirection(normalMatrix, mesh.normals[i]));
    o.u = mesh.uvs[i][0] * material.albedoTiling[0] + material.albedoTiling[2];
    o.v = mesh.uvs[i][1] * material.albedoTiling[1] + material.albedoTiling[3];
    if (!plan.vertex.empty()) o.vertexLight = shadeFourPointLights(plan.vertex, o.world, o.normal);
  }
  const std::vector<int32_t> surfaces = smoothSurfaces(mesh);
  const bool mirrored = determinant3(world) < 0;

  auto drawPass = [&](const PassState& state, const PixelLightRole* light, bool basePass) {
    const RasterState raster{state.cull, !mirrored, options_.subpixelBits};
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      const VertexOutput* v[3] = {&vertices[mesh.indices[t]], &vertices[mesh.indices[t + 1]],
                                  &vertices[mesh.indices[t + 2]]};
      rasterizeTriangle({v[0]->clip, v[1]->clip, v[2]->clip}, image_.width, image_.height, raster,
                        [&](const Fragment& f) {
                          const size_t p = static_cast<size_t>(f.y) * image_.width + f.x;
                          if (!state.additive) noteCompetitor(p, static_cast<int32_t>(index), surfaces[t / 3], f.depth);
                          if (!depthPasses(state.zTest, f.depth, depth_[p])) return;
                          VertexOutput in;
                          const double* w = f.weights.data();
                          in.world = v[0]->world * w[0] + v[1]->world * w[1] + v[2]->world * w[2];
                          in.normal = v[0]->normal * w[0] + v[1]->normal * w[1] + v[2]->normal * w[2];
                          in.vertexLight = v[0]->vertexLight * w[0] + v[1]->vertexLight * w[1] + v[2]->vertexLight * w[2];
                          in.u = v[0]->u * w[0] + v[1]->u * w[1] + v[2]->u * w[2];
                          in.v = v[0]->v * w[0] + v[1]->v * w[1] + v[2]->v * w[2];
                          const Vec3 c = shade(in, material, plan, light, basePass);
                          if (state.zWrite) depth_[p] = f.depth;
                          image_.color[p] = state.additive ? image_.color[p] + c : c;
                          if (!state.additive) {
                            Coverage& cov = image_.coverage;
                            cov.object[p] = static_cast<int32_t>(index);
                            cov.surface[p] = surfaces[t / 3];
                            cov.triangle[p] = static_cast<int32_t>(t / 3);
                            cov.depth[p] = f.depth;
                          }
                        });
    }
  };
  drawPass(options_.basePass, plan.main ? &*plan.main : nullptr, true);
  for (const PixelLightRole& light : plan.additive) drawPass(options_.addPass, &light, false);
}

}  // namespace

std::optional<ReferenceImage> renderReference(const scene::Scene& scene, const std::vector<StandardMaterial>& materials,
                                              const ReferenceOptions& options, DiagnosticList& diagnostics) {
  if (materials.size() != scene.objects.size()) {
    diagnostics.error({scene.file, 0, 0}, "the reference needs one material per object");
    return std::nullopt;
  }
  if (scene.width <= 0 || scene.height <= 0) {
    diagnostics.error({scene.file, 0, 0}, "the image is empty");
    return std::nullopt;
  }
  std::vector<LightSource> lights;
  std::vector<int> slot(scene.lights.size(), -1);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].enabled) continue;
    auto source = LightSource::create(scene.lights[i], diagnostics);
    if (!source) return std::nullopt;
    slot[i] = static_cast<int>(lights.size());
    lights.push_back(std::move(*source));
  }
  std::vector<scene::Mesh> meshes;
  for (const scene::Object& object : scene.objects) {
    auto mesh = meshOf(object, diagnostics);
    if (!mesh) return std::nullopt;
    meshes.push_back(std::move(*mesh));
  }
  // Front to back, as the forward renderer draws (only ties of depth can tell).
  std::vector<double> distance(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::Bounds b = transformBounds(meshBounds(meshes[i]), scene.objects[i].localToWorld());
    distance[i] = scene::length(b.center - scene.camera.position);
  }
  std::vector<size_t> order(scene.objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distance[a] < distance[b]; });

  ReferenceFrame frame(scene, options, lights, slot);
  for (size_t i : order) frame.drawObject(i, meshes[i], materials[i]);
  return frame.take();
}

}  // namespace prism::reference
