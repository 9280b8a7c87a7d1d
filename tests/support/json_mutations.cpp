#include "json_mutations.h"

namespace prism::test {
namespace {

using nlohmann::ordered_json;

// JSON pointer escaping (RFC 6901).
std::string escaped(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

void collect(const ordered_json& j, const std::string& pointer, std::vector<JsonKey>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      out.push_back({pointer, key});
      collect(value, pointer + "/" + escaped(key), out);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) collect(j[i], pointer + "/" + std::to_string(i), out);
  }
}

ordered_json& parentOf(ordered_json& document, const JsonKey& key) {
  return key.parent.empty() ? document : document[ordered_json::json_pointer(key.parent)];
}

}  // namespace

std::vector<JsonKey> allKeys(const ordered_json& document) {
  std::vector<JsonKey> keys;
  collect(document, "", keys);
  return keys;
}

ordered_json withoutKey(const ordered_json& document, const JsonKey& key) {
  ordered_json copy = document;
  parentOf(copy, key).erase(key.key);
  return copy;
}

ordered_json retyped(const ordered_json& document, const JsonKey& key) {
  ordered_json copy = document;
  ordered_json& value = parentOf(copy, key)[key.key];
  if (value.is_string()) value = 7;
  else if (value.is_number() || value.is_boolean()) value = "seven";
  else if (value.is_null()) value = 7;
  else if (value.is_array()) value = ordered_json::object();
  else value = ordered_json::array();
  return copy;
}

}  // namespace prism::test
