#pragma once
// Fills a uniform buffer laid out as SPIR-V reflection says, by member name:
// values go to the member's offset, arrays by their stride, matrices in the
// order the member's RowMajor/ColMajor decoration implies. Members nobody sets
// stay zero.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "prism/manifest/reflection.h"
#include "prism/scene/math.h"

namespace prism::runtime {

class UniformWriter {
 public:
  explicit UniformWriter(const UniformBuffer& layout) : layout_(layout), bytes_(layout.size, 0) {}

  // Scalars, vectors and arrays of them, flattened (e.g. 8 x vec4 = 32 values).
  // False when the block has no such member.
  bool set(const std::string& name, const std::vector<double>& values);
  bool setMatrix(const std::string& name, const scene::Mat4& matrix);

  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<std::string> unsetMembers() const;

 private:
  const BufferMember* find(const std::string& name) const;
  const UniformBuffer& layout_;
  std::vector<uint8_t> bytes_;
  std::set<std::string> written_;
};

}  // namespace prism::runtime
