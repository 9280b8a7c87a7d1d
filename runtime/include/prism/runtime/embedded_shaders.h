#pragma once
// Compiled shaders linked into a program as constant data: for each, the
// manifest's JSON text and the bytes of every blob it names. `prism embed`
// (and prism_add_shaders(... EMBED) in CMake) writes a C++ source defining
// them; shader_library.h loads them. Plain data, so generated code needs
// nothing but this header.

#include <cstddef>
#include <string_view>

namespace prism::runtime {

struct EmbeddedBlob {
  const char* hash;  // SHA-256 of the bytes, as the manifest names the blob
  const unsigned char* bytes;
  std::size_t size;
};

struct EmbeddedShader {
  const char* manifestName;  // "My Shader.manifest.json", the name prism compile gives it
  const unsigned char* manifestJson;  // UTF-8, not terminated
  std::size_t manifestSize;
  const EmbeddedBlob* blobs;
  std::size_t blobCount;
};

struct EmbeddedShaders {
  const EmbeddedShader* shaders = nullptr;
  std::size_t count = 0;

  // The shader whose manifest has this name, or null.
  const EmbeddedShader* find(std::string_view manifestName) const {
    for (std::size_t i = 0; i < count; ++i)
      if (manifestName == shaders[i].manifestName) return &shaders[i];
    return nullptr;
  }
};

}  // namespace prism::runtime
