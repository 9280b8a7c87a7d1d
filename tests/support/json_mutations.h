#pragma once
// Every key of a JSON document, and the document with one key deleted or its
// value replaced by one of another type: inputs for reader robustness tests.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace prism::test {

struct JsonKey {
  std::string parent;  // JSON pointer of the object that holds the key ("" for the root)
  std::string key;
  std::string path() const { return parent + "/" + key; }
};

// Depth first, in document order.
std::vector<JsonKey> allKeys(const nlohmann::ordered_json& document);

nlohmann::ordered_json withoutKey(const nlohmann::ordered_json& document, const JsonKey& key);
// The value as another type: string -> number, number or boolean -> string,
// null -> number, array -> object, object -> array.
nlohmann::ordered_json retyped(const nlohmann::ordered_json& document, const JsonKey& key);

}  // namespace prism::test
