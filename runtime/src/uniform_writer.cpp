#include "prism/runtime/uniform_writer.h"

#include <cstring>

namespace prism::runtime {
namespace {

// Components per element of a GLSL-spelled type: float 1, vec3 3, ivec4 4.
unsigned componentCount(const std::string& type) {
  const char last = type.empty() ? '1' : type.back();
  if (type.find("vec") != std::string::npos && last >= '2' && last <= '4') return static_cast<unsigned>(last - '0');
  return 1;
}

bool isInteger(const std::string& type) {
  return type == "int" || type == "uint" || type.rfind("ivec", 0) == 0 || type.rfind("uvec", 0) == 0 || type == "bool";
}

}  // namespace

const BufferMember* UniformWriter::find(const std::string& name) const {
  for (const BufferMember& m : layout_.members)
    if (m.name == name) return &m;
  return nullptr;
}

bool UniformWriter::set(const std::string& name, const std::vector<double>& values) {
  const BufferMember* m = find(name);
  if (!m || m->matrixStride != 0) return false;
  const unsigned components = componentCount(m->type);
  const uint32_t elements = m->arraySizes.empty() ? 1 : m->arraySizes[0];
  const uint32_t stride = m->arrayStride ? m->arrayStride : components * 4;
  for (uint32_t e = 0; e < elements; ++e) {
    for (unsigned c = 0; c < components; ++c) {
      const size_t index = static_cast<size_t>(e) * components + c;
      if (index >= values.size()) break;
      const size_t offset = m->offset + static_cast<size_t>(e) * stride + c * 4;
      if (offset + 4 > bytes_.size()) return false;
      if (isInteger(m->type)) {
        const int32_t v = static_cast<int32_t>(values[index]);
        std::memcpy(&bytes_[offset], &v, 4);
      } else {
        const float v = static_cast<float>(values[index]);
        std::memcpy(&bytes_[offset], &v, 4);
      }
    }
  }
  written_.insert(name);
  return true;
}

bool UniformWriter::setMatrix(const std::string& name, const scene::Mat4& matrix) {
  const BufferMember* m = find(name);
  if (!m || m->matrixStride == 0) return false;
  // In SPIR-V, RowMajor stores each row of the SPIR-V matrix contiguously; for
  // HLSL sources glslang's SPIR-V matrix is the transpose of the HLSL one, so
  // RowMajor means the columns of the mathematical matrix are contiguous.
  for (int major = 0; major < 4; ++major)
    for (int minor = 0; minor < 4; ++minor) {
      const double v = m->rowMajor ? matrix.at(minor, major) : matrix.at(major, minor);
      const size_t offset = m->offset + static_cast<size_t>(major) * m->matrixStride + minor * 4;
      if (offset + 4 > bytes_.size()) return false;
      const float f = static_cast<float>(v);
      std::memcpy(&bytes_[offset], &f, 4);
    }
  written_.insert(name);
  return true;
}

std::vector<std::string> UniformWriter::unsetMembers() const {
  std::vector<std::string> names;
  for (const BufferMember& m : layout_.members)
    if (!written_.count(m.name)) names.push_back(m.name);
  return names;
}

}  // namespace prism::runtime
