#include "pipeline_key.h"

namespace prism::runtime {
namespace {

// Appends `value` in the next `width` bits of `bits`.
class BitPacker {
 public:
  BitPacker& put(uint64_t value, int width) {
    bits_ |= value << used_;
    used_ += width;
    return *this;
  }
  uint64_t bits() const { return bits_; }

 private:
  uint64_t bits_ = 0;
  int used_ = 0;
};

}  // namespace

PipelineKey::PipelineKey(const PipelineState& s, bool mirrored, const TargetShape& target) {
  BitPacker state;
  state.put(s.blend.enabled, 1)
      .put(static_cast<uint64_t>(s.blend.src), 4)
      .put(static_cast<uint64_t>(s.blend.dst), 4)
      .put(static_cast<uint64_t>(s.blend.srcAlpha), 4)
      .put(static_cast<uint64_t>(s.blend.dstAlpha), 4)
      .put(static_cast<uint64_t>(s.blend.op), 6)
      .put(static_cast<uint64_t>(s.blend.opAlpha), 6)
      .put(s.zWrite, 1)
      .put(static_cast<uint64_t>(s.zTest), 4)
      .put(static_cast<uint64_t>(s.cull), 2)
      .put(s.colorMask.bits, 4)
      .put(s.alphaToMask, 1)
      .put(mirrored, 1);
  state_ = state.bits();
  target_ = BitPacker().put(static_cast<uint64_t>(target.format), 8).put(target.width, 28).put(target.height, 28).bits();
}

}  // namespace prism::runtime
