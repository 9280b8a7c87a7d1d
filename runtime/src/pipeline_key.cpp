#include "pipeline_key.h"

namespace prism::runtime {

std::string pipelineKey(const PipelineState& s, bool mirrored, const TargetShape& target) {
  return std::to_string(s.blend.enabled) + s.blend.src + s.blend.dst + s.blend.srcAlpha + s.blend.dstAlpha +
         s.blend.op + s.blend.opAlpha + (s.zWrite ? "w" : "-") + s.zTest + s.cull + s.colorMask +
         (mirrored ? "m" : "") + "@" + std::to_string(target.format) + ":" + std::to_string(target.width) + "x" +
         std::to_string(target.height);
}

}  // namespace prism::runtime
