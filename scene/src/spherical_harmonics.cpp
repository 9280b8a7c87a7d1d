#include "prism/scene/spherical_harmonics.h"

namespace prism::scene {
namespace {

// Normalization constants of the real SH basis.
constexpr double kY0 = 0.282094791773878;   // 1 / (2 sqrt(pi))
constexpr double kY1 = 0.488602511902920;   // sqrt(3) / (2 sqrt(pi))
constexpr double kY2 = 1.092548430592079;   // sqrt(15) / (2 sqrt(pi))
constexpr double kY20 = 0.315391565252520;  // sqrt(5) / (4 sqrt(pi))
constexpr double kY22 = 0.546274215296040;  // sqrt(15) / (4 sqrt(pi))

// The clamped cosine's SH convolution per band: pi, 2pi/3, pi/4.
constexpr double kCosineBand[3] = {scene::kPi, 2 * scene::kPi / 3, scene::kPi / 4};
constexpr int kBandOf[9] = {0, 1, 1, 1, 2, 2, 2, 2, 2};

}  // namespace

std::array<double, 9> shBasis(scene::Vec3 n) {
  return {kY0,
          kY1 * n.y,
          kY1 * n.z,
          kY1 * n.x,
          kY2 * n.x * n.y,
          kY2 * n.y * n.z,
          kY20 * (3 * n.z * n.z - 1),
          kY2 * n.x * n.z,
          kY22 * (n.x * n.x - n.y * n.y)};
}

void addDirectionalLight(Sh9& sh, scene::Vec3 towardLight, scene::Vec3 color) {
  const std::array<double, 9> y = shBasis(scene::normalize(towardLight));
  for (int i = 0; i < 9; ++i) sh[i] = sh[i] + color * (y[i] * kCosineBand[kBandOf[i]]);
}

void addAmbient(Sh9& sh, scene::Vec3 color) { sh[0] = sh[0] + color / kY0; }

void addEnvironment(Sh9& sh, const std::function<scene::Vec3(scene::Vec3)>& radiance, int samples) {
  // Projection of R, times the cosine convolution, divided by pi.
  const double golden = scene::kPi * (3 - std::sqrt(5.0));
  const double weight = 4 * scene::kPi / samples;
  Sh9 projected{};
  for (int s = 0; s < samples; ++s) {
    const double z = 1 - (2 * s + 1.0) / samples;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const double phi = golden * s;
    const scene::Vec3 dir{r * std::cos(phi), r * std::sin(phi), z};
    const scene::Vec3 value = radiance(dir);
    const std::array<double, 9> y = shBasis(dir);
    for (int i = 0; i < 9; ++i) projected[i] = projected[i] + value * (y[i] * weight);
  }
  for (int i = 0; i < 9; ++i) sh[i] = sh[i] + projected[i] * (kCosineBand[kBandOf[i]] / scene::kPi);
}

scene::Vec3 evaluate(const Sh9& sh, scene::Vec3 n) {
  const std::array<double, 9> y = shBasis(n);
  scene::Vec3 out;
  for (int i = 0; i < 9; ++i) out = out + sh[i] * y[i];
  return out;
}

PackedSh packSh(const Sh9& sh) {
  PackedSh p;
  auto channel = [&](double scene::Vec3::*c, scene::Vec4& a, scene::Vec4& b) {
    a = {sh[3].*c * kY1, sh[1].*c * kY1, sh[2].*c * kY1, sh[0].*c * kY0 - sh[6].*c * kY20};
    b = {sh[4].*c * kY2, sh[5].*c * kY2, sh[6].*c * 3 * kY20, sh[7].*c * kY2};
  };
  channel(&scene::Vec3::x, p.shAr, p.shBr);
  channel(&scene::Vec3::y, p.shAg, p.shBg);
  channel(&scene::Vec3::z, p.shAb, p.shBb);
  p.shC = {sh[8].x * kY22, sh[8].y * kY22, sh[8].z * kY22, 1};
  return p;
}

}  // namespace prism::scene
