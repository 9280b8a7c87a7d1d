// libFuzzer target: any bytes through the manifest reader must give a
// manifest or diagnostics, never a crash, a hang, an escaped exception or a
// sanitizer report. What it reads must write back and read again the same.
// Build with -DPRISM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; run scripts/fuzz.sh.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "prism/manifest/manifest_reader.h"
#include "prism/manifest/manifest_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  prism::DiagnosticList diagnostics;
  if (auto manifest = prism::manifest::parseManifest(text, "fuzz.manifest.json", diagnostics)) {
    const std::string written = prism::manifest::manifestText(*manifest);
    prism::DiagnosticList again;
    auto reread = prism::manifest::parseManifest(written, "written.manifest.json", again);
    if (!reread || prism::manifest::manifestText(*reread) != written) std::abort();
  }
  return 0;
}
