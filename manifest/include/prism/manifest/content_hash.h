#pragma once
// SHA-256, for content-addressed blobs and cache keys: a strong hash, so equal
// keys mean equal content.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace prism {

class Sha256 {
 public:
  Sha256();
  Sha256& update(const void* data, size_t size);
  Sha256& update(std::string_view text) { return update(text.data(), text.size()); }
  // Adds `text` with its length first, so consecutive fields cannot run together.
  Sha256& field(std::string_view text);
  std::array<uint8_t, 32> finish();
  std::string finishHex();

 private:
  void block(const uint8_t* p);
  uint32_t state_[8];
  uint8_t buffer_[64];
  size_t buffered_ = 0;
  uint64_t length_ = 0;
};

std::string sha256Hex(std::string_view data);

}  // namespace prism
