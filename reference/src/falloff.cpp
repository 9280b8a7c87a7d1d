#include "prism/reference/falloff.h"
#include "prism/scene/unity_textures.h"

#include <algorithm>
#include <cmath>

namespace prism::reference {

double exactFalloff(double t) {
  if (t >= 1) return 0;
  const double inverseSquare = 1 / (1 + 25 * std::max(t, 0.0));
  return t <= 0.64 ? inverseSquare : inverseSquare * (1 - t) / 0.36;
}

Falloff::Falloff(bool lookup, int tableSize) {
  if (!lookup) return;
  table_.resize(static_cast<size_t>(std::max(tableSize, 1)));
  const int n = static_cast<int>(table_.size());
  // Texels are 32-bit floats on the GPU.
  for (int i = 0; i < n; ++i) table_[i] = i == n - 1 ? 0.0 : static_cast<double>(static_cast<float>(exactFalloff((i + 0.5) / n)));
}

double Falloff::operator()(double t) const {
  if (table_.empty()) return exactFalloff(t);
  if (!std::isfinite(t)) return 0;
  const int n = static_cast<int>(table_.size());
  const double s = t * n - 0.5;
  const double i0 = std::floor(s);
  const double alpha = s - i0;
  auto texel = [&](double i) { return table_[static_cast<size_t>(std::clamp(i, 0.0, double(n - 1)))]; };
  return (1 - alpha) * texel(i0) + alpha * texel(i0 + 1);
}

}  // namespace prism::reference
