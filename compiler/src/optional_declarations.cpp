#include "prism/compiler/optional_declarations.h"

#include <string_view>
#include <unordered_set>
#include <vector>

namespace prism {
namespace {

constexpr std::string_view kBegin = "prism_optional_begin";
constexpr std::string_view kEnd = "prism_optional_end";

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool identStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool identChar(char c) { return identStart(c) || isDigit(c); }

// One top-level declaration or function definition: [begin, end).
struct Item {
  size_t begin = 0;
  size_t end = 0;
  bool optional = false;
  std::string_view name;                    // what it declares (optional items only)
  std::vector<std::string_view> referenced; // every identifier in it
};

struct Scan {
  std::vector<Item> items;
  std::vector<std::pair<size_t, size_t>> markers;  // the marker lines, to blank
  bool ok = true;
};

// The identifier before the first top-level `(`, `[`, `:`, `=`, `;` or `{`:
// the name of `float4 _Time;`, `float4 unity_LightColor[8];`, `float f(...)`.
std::string_view declaredName(std::string_view text) {
  std::string_view last;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '(' || c == '[' || c == ':' || c == '=' || c == ';' || c == '{') break;
    if (identStart(c)) {
      size_t j = i;
      while (j < text.size() && identChar(text[j])) ++j;
      last = text.substr(i, j - i);
      i = j;
    } else {
      ++i;
    }
  }
  return last;
}

// Every identifier in `text`, or its first `most`.
std::vector<std::string_view> identifiers(std::string_view text, size_t most = std::string_view::npos) {
  std::vector<std::string_view> out;
  for (size_t i = 0; i < text.size() && out.size() < most;) {
    if (identStart(text[i])) {
      size_t j = i;
      while (j < text.size() && identChar(text[j])) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    } else if (isDigit(text[i])) {
      while (i < text.size() && (identChar(text[i]) || text[i] == '.')) ++i;  // 1e-6, 0x1F, 2.0h
    } else {
      ++i;
    }
  }
  return out;
}

// A function definition has a `(` before its first `{`; struct and cbuffer
// bodies (even `cbuffer X : register(b0) {`) do not end an item at their `}`.
bool isFunction(std::string_view text) {
  const std::vector<std::string_view> first = identifiers(text, 1);
  if (!first.empty() && (first[0] == "struct" || first[0] == "cbuffer" || first[0] == "tbuffer")) return false;
  const size_t brace = text.find('{');
  const size_t paren = text.find('(');
  return paren != std::string_view::npos && paren < brace;
}

Scan scan(const std::string& text) {
  Scan s;
  bool inRegion = false;
  int depth = 0;
  size_t itemBegin = std::string::npos;  // first code character of the current item
  bool itemOptional = false;
  auto finish = [&](size_t end) {
    Item item;
    item.begin = itemBegin;
    item.end = end;
    item.optional = itemOptional;
    const std::string_view body(text.data() + item.begin, item.end - item.begin);
    if (item.optional) item.name = declaredName(body);
    item.referenced = identifiers(body);
    s.items.push_back(std::move(item));
    itemBegin = std::string::npos;
  };
  bool lineStart = true;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      lineStart = true;
      continue;
    }
    if (lineStart && (c == ' ' || c == '\t' || c == '\r')) continue;
    if (lineStart && c == '#') {  // a directive: #line, #pragma, #extension
      const size_t eol = std::min(text.find('\n', i), text.size());
      const std::string_view line(text.data() + i, eol - i);
      if (line.find("pragma") != std::string_view::npos) {
        const bool begin = line.find(kBegin) != std::string_view::npos;
        const bool end = line.find(kEnd) != std::string_view::npos;
        if (begin || end) {
          if (depth != 0 || itemBegin != std::string::npos || begin == inRegion) s.ok = false;
          inRegion = begin;
          s.markers.emplace_back(i, eol);
        }
      }
      i = eol - 1;
      continue;
    }
    lineStart = false;
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (itemBegin == std::string::npos) {
      itemBegin = i;
      itemOptional = inRegion;
    }
    if (c == '{') {
      ++depth;
    } else if (c == '}') {
      if (--depth < 0) s.ok = false;
      if (depth == 0 && isFunction(std::string_view(text.data() + itemBegin, i + 1 - itemBegin))) finish(i + 1);
    } else if (c == ';' && depth == 0) {
      finish(i + 1);
    }
  }
  if (depth != 0 || inRegion) s.ok = false;
  if (itemBegin != std::string::npos) finish(text.size());
  return s;
}

// Spaces over [begin, end), keeping newlines and whole `#` lines.
void blank(std::string& text, size_t begin, size_t end) {
  bool lineStart = false;
  for (size_t i = begin; i < end; ++i) {
    if (text[i] == '\n') {
      lineStart = true;
      continue;
    }
    if (lineStart && text[i] == '#') {
      while (i < end && text[i] != '\n') ++i;
      --i;
      continue;
    }
    if (text[i] != ' ' && text[i] != '\t') lineStart = false;
    text[i] = ' ';
  }
}

}  // namespace

std::string dropUnreachedOptionalDeclarations(const std::string& preprocessed, const std::string& entryPoint) {
  if (preprocessed.find(kBegin) == std::string::npos) return preprocessed;
  const Scan s = scan(preprocessed);
  if (!s.ok) return preprocessed;

  std::unordered_set<std::string_view> reached = {entryPoint};
  std::vector<bool> kept(s.items.size(), false);
  for (size_t i = 0; i < s.items.size(); ++i) {
    if (s.items[i].optional) continue;
    kept[i] = true;
    reached.insert(s.items[i].referenced.begin(), s.items[i].referenced.end());
  }
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t i = 0; i < s.items.size(); ++i) {
      if (kept[i] || !reached.count(s.items[i].name)) continue;
      kept[i] = true;
      grew = true;
      reached.insert(s.items[i].referenced.begin(), s.items[i].referenced.end());
    }
  }

  std::string out = preprocessed;
  for (size_t i = 0; i < s.items.size(); ++i)
    if (!kept[i]) blank(out, s.items[i].begin, s.items[i].end);
  for (const auto& [begin, end] : s.markers) blank(out, begin, end);
  return out;
}

}  // namespace prism
