#pragma once
// The point/spot distance falloff of docs/SHADERLIB.md ("The falloff table"),
// either exactly or as the GPU reads it from the runtime's table:
// 1024 × 1 R32F texels T[i] = float(f((i + ½)/N)), T[N − 1] = 0, sampled
// with linear filtering and clamp-to-edge at u = t.

#include <vector>

namespace prism::reference {

// f(t) = 1/(1 + 25t) up to t = 0.64, then faded by (1 − t)/0.36 to 0 at t = 1.
double exactFalloff(double t);

class Falloff {
 public:
  // lookup = false: f itself; true: the table of `tableSize` texels.
  explicit Falloff(bool lookup, int tableSize = 1024);
  double operator()(double t) const;  // t = d² / range²
  bool lookup() const { return !table_.empty(); }

 private:
  std::vector<double> table_;
};

}  // namespace prism::reference
