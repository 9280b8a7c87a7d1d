#include "prism/compiler/pipeline/glslang_compat.h"

#include <algorithm>
#include <map>
#include <set>
#include <string_view>
#include <vector>

namespace prism::pipeline {
namespace {

constexpr std::string_view kPrivateSuffix = "_prism_private";

// A token of preprocessed HLSL: enough of the language to tell declarations,
// function bodies and assignments apart.
struct Token {
  size_t begin = 0, end = 0;
  bool identifier = false;
};

bool isIdentifierStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifierChar(char c) { return isIdentifierStart(c) || isDigit(c); }

std::vector<Token> tokenize(const std::string& s) {
  static constexpr std::string_view kLongPunctuation[] = {"<<=", ">>=", "==", "!=", "<=", ">=", "+=", "-=",
                                                          "*=",  "/=",  "%=", "&=", "|=", "^=", "++", "--",
                                                          "::",  "&&",  "||", "<<", ">>", "->"};
  // Every second character of those: most punctuation is followed by none of them.
  static constexpr std::string_view kSecondCharacters = "<>=+-:&|";
  std::vector<Token> tokens;
  tokens.reserve(s.size() / 4);
  size_t i = 0;
  bool lineStart = true;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      lineStart = true;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (lineStart && c == '#') {  // #line, #pragma: not code
      while (i < s.size() && s[i] != '\n') i += (s[i] == '\\' && i + 1 < s.size()) ? 2 : 1;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      const size_t close = s.find("*/", i + 2);
      i = close == std::string::npos ? s.size() : close + 2;
    } else {
      lineStart = false;
      Token token{i, i + 1, false};
      if (c == '"') {
        size_t j = i + 1;
        while (j < s.size() && s[j] != '"' && s[j] != '\n') j += s[j] == '\\' ? 2 : 1;
        token.end = std::min(j + 1, s.size());
      } else if (isIdentifierStart(c)) {
        size_t j = i;
        while (j < s.size() && isIdentifierChar(s[j])) ++j;
        token = {i, j, true};
      } else if (isDigit(c) || (c == '.' && i + 1 < s.size() && isDigit(s[i + 1]))) {
        size_t j = i;
        while (j < s.size() && (isIdentifierChar(s[j]) || s[j] == '.' ||
                                ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
          ++j;
        token.end = j;
      } else if (i + 1 < s.size() && kSecondCharacters.find(s[i + 1]) != std::string_view::npos) {
        const std::string_view rest = std::string_view(s).substr(i, 3);
        for (const std::string_view p : kLongPunctuation)
          if (rest.substr(0, p.size()) == p) {
            token.end = i + p.size();
            break;
          }
      }
      tokens.push_back(token);
      i = token.end;
    }
  }
  return tokens;
}

// A top-level declaration of a uniform global, as the rewrite needs it.
struct UniformGlobal {
  std::string type, arraySuffix;  // `float4`, `[4]`
  size_t statementEnd = 0;        // the offset just after its `;`
};

// Scalar, vector and matrix types: the globals whose writes fxc's
// backwards-compatible mode allows. Resources and structs are left alone.
bool isNumericType(std::string_view type) {
  static const std::set<std::string_view> kScalars = {"float",      "half",       "double",   "int",
                                                      "uint",       "bool",       "dword",    "min16float",
                                                      "min10float", "min16int",   "min12int", "min16uint"};
  auto dimension = [](char c) { return c >= '1' && c <= '4'; };
  // `float`, `float4`, `float4x4`: the shape is at most three characters long.
  for (size_t shape = 0; shape <= 3 && shape < type.size(); ++shape) {
    const std::string_view suffix = type.substr(type.size() - shape);
    const bool shaped = shape == 0 || (shape == 1 && dimension(suffix[0])) ||
                        (shape == 3 && dimension(suffix[0]) && suffix[1] == 'x' && dimension(suffix[2]));
    if (shaped && kScalars.count(type.substr(0, type.size() - shape))) return true;
  }
  return false;
}

class Scan {
 public:
  explicit Scan(const std::string& text) : text_(text), tokens_(tokenize(text)) {}

  std::string rewrite() {
    readTopLevel();
    const std::set<std::string, std::less<>> written = writtenUniforms();
    if (written.empty()) return text_;
    // Edits by offset: renames inside bodies, copies after declarations.
    std::map<size_t, std::pair<size_t, std::string>> edits;
    for (const auto& [first, last] : bodies_)
      for (size_t t = first; t <= last; ++t)
        if (isUse(t) && written.count(word(t))) edits[tokens_[t].begin] = {tokens_[t].end - tokens_[t].begin, copyName(word(t))};
    for (const std::string& name : written) {
      const UniformGlobal& global = globals_.at(name);
      edits[global.statementEnd].second += " static " + global.type + " " + copyName(name) + global.arraySuffix + " = " +
                                           name + ";";
    }
    std::string out;
    size_t at = 0;
    for (const auto& [offset, edit] : edits) {
      out.append(text_, at, offset - at);
      out += edit.second;
      at = offset + edit.first;
    }
    out.append(text_, at, std::string::npos);
    return out;
  }

 private:
  std::string_view word(size_t t) const {
    return std::string_view(text_).substr(tokens_[t].begin, tokens_[t].end - tokens_[t].begin);
  }
  bool is(size_t t, std::string_view what) const { return t < tokens_.size() && word(t) == what; }
  static std::string copyName(std::string_view name) { return std::string(name) + std::string(kPrivateSuffix); }

  // The token after the one that closes the bracket at `t`.
  size_t skipBalanced(size_t t) const {
    int depth = 0;
    for (; t < tokens_.size(); ++t) {
      if (is(t, "(") || is(t, "[") || is(t, "{")) ++depth;
      if (is(t, ")") || is(t, "]") || is(t, "}")) --depth;
      if (depth <= 0) return t + 1;
    }
    return t;
  }

  // Top-level statements: function definitions give their bodies (from the
  // parameter list's `(` to the closing `}`), `;`-terminated declarations
  // their uniform globals. Struct, cbuffer and namespace blocks are skipped.
  void readTopLevel() {
    size_t t = 0;
    while (t < tokens_.size()) {
      const size_t start = t;
      size_t paren = std::string::npos;
      bool initializer = false, semantic = false;  // after `=`, after `:` (`: register(c0)` is no parameter list)
      while (t < tokens_.size() && !is(t, ";") && !(is(t, "{") && !initializer)) {
        if (is(t, "=")) initializer = true;
        if (is(t, ":")) semantic = true;
        if (is(t, "(") && paren == std::string::npos && !initializer && !semantic) paren = t;
        t = (is(t, "(") || is(t, "[") || is(t, "{")) ? skipBalanced(t) : t + 1;
      }
      if (t >= tokens_.size()) return;
      if (is(t, "{")) {
        const size_t close = skipBalanced(t) - 1;
        if (paren != std::string::npos && !is(start, "struct") && !is(start, "cbuffer") && !is(start, "tbuffer"))
          bodies_.push_back({paren, close});
        t = close + 1;
        continue;
      }
      if (paren == std::string::npos) readDeclaration(start, t);
      ++t;
    }
  }

  // `[qualifiers] type name[N] [: register] [= value], name2 ... ;` from `first` to the `;` at `end`.
  void readDeclaration(size_t first, size_t end) {
    static const std::set<std::string_view> kNotUniform = {"static", "const", "groupshared", "typedef", "struct"};
    static const std::set<std::string_view> kQualifiers = {"uniform",      "extern",  "volatile", "row_major",
                                                      "column_major", "precise", "shared",   "snorm",
                                                      "unorm"};
    size_t t = first;
    for (; t < end && tokens_[t].identifier && !isNumericType(word(t)); ++t) {
      if (kNotUniform.count(word(t))) return;
      if (!kQualifiers.count(word(t))) return;  // a resource, struct or unknown type
    }
    if (t >= end || !isNumericType(word(t))) return;
    const std::string type(word(t++));
    while (t < end && tokens_[t].identifier) {
      const std::string name(word(t++));
      const size_t arrayStart = t;
      while (t < end && is(t, "[")) t = skipBalanced(t);
      UniformGlobal global{type, "", tokens_[end].end};
      if (t > arrayStart) global.arraySuffix = text_.substr(tokens_[arrayStart].begin, tokens_[t - 1].end - tokens_[arrayStart].begin);
      globals_[name] = global;
      while (t < end && !is(t, ",")) t = (is(t, "(") || is(t, "[") || is(t, "{")) ? skipBalanced(t) : t + 1;
      if (t < end) ++t;  // the comma
    }
  }

  // An identifier that names a variable rather than a member.
  bool isUse(size_t t) const {
    return tokens_[t].identifier && !(t > 0 && (is(t - 1, ".") || is(t - 1, "->") || is(t - 1, "::")));
  }

  // The globals some function body assigns to, increments or decrements,
  // whole or through a swizzle, member or index.
  std::set<std::string, std::less<>> writtenUniforms() const {
    static const std::set<std::string_view> kAssignments = {"=",  "+=", "-=", "*=",  "/=",  "%=", "&=",
                                                       "|=", "^=", "<<=", ">>=", "++", "--"};
    std::set<std::string, std::less<>> names;
    for (const auto& [first, last] : bodies_)
      for (size_t t = first; t <= last; ++t) {
        if (!isUse(t) || !globals_.count(word(t))) continue;
        bool written = t > 0 && (is(t - 1, "++") || is(t - 1, "--"));
        size_t after = t + 1;
        while (after <= last) {
          if (is(after, ".") && after + 1 <= last && tokens_[after + 1].identifier) after += 2;
          else if (is(after, "[")) after = skipBalanced(after);
          else break;
        }
        if (after <= last && kAssignments.count(word(after))) written = true;
        if (written) names.emplace(word(t));
      }
    // A name the program already uses for the copy would clash: leave that global as glslang sees it.
    for (auto it = names.begin(); it != names.end();) {
      const std::string copy = copyName(*it);
      const bool taken = std::any_of(tokens_.begin(), tokens_.end(), [&](const Token& token) {
        return text_.compare(token.begin, token.end - token.begin, copy) == 0;
      });
      it = taken ? names.erase(it) : std::next(it);
    }
    return names;
  }

  const std::string& text_;
  std::vector<Token> tokens_;
  std::vector<std::pair<size_t, size_t>> bodies_;  // first and last token
  std::map<std::string, UniformGlobal, std::less<>> globals_;
};

}  // namespace

const std::string& glslangCompatPreamble() {
  static const std::string preamble = [] {
    std::string text;
    for (const char* type : {"float", "half", "double", "int", "uint", "bool", "min16float", "min10float", "min16int",
                             "min12int", "min16uint"})
      text += "#define " + std::string(type) + "1 " + type + "\n";
    return text;
  }();
  return preamble;
}

std::string privatizeAssignedUniforms(const std::string& preprocessed) { return Scan(preprocessed).rewrite(); }

std::string blankUnityPragmas(const std::string& preprocessed) {
  // The names as glslang writes them, glued to their first argument.
  static constexpr std::string_view consumed[] = {"multi_compile", "shader_feature", "skip_variants", "vertex",
                                                  "fragment", "target", "only_renderers", "exclude_renderers",
                                                  "require", "hardware_tier_variants", "surface"};
  const std::string_view text(preprocessed);
  std::string out;
  out.reserve(text.size());
  size_t copied = 0;  // text before this offset is in `out`
  for (size_t hash = text.find("#pragma"); hash != std::string_view::npos; hash = text.find("#pragma", hash + 1)) {
    const size_t lineStart = text.find_last_of('\n', hash) + 1;  // npos + 1 == 0 on the first line
    if (text.substr(lineStart, hash - lineStart).find_first_not_of(" \t") != std::string_view::npos) continue;
    const size_t lineEnd = std::min(text.find('\n', hash), text.size());
    const std::string_view line = text.substr(hash, lineEnd - hash);
    const size_t name = line.find_first_not_of(" \t", 7);
    if (name == std::string_view::npos) continue;
    const std::string_view rest = line.substr(name);
    const bool blank = std::any_of(std::begin(consumed), std::end(consumed),
                                   [&](std::string_view pragma) { return rest.substr(0, pragma.size()) == pragma; });
    if (!blank) continue;
    out.append(text.substr(copied, lineStart - copied));
    copied = lineEnd;
  }
  out.append(text.substr(copied));
  return out;
}

std::string uniformOfPrivateCopy(const std::string& identifier) {
  std::string text = identifier;
  for (size_t at; (at = text.find(kPrivateSuffix)) != std::string::npos;) text.erase(at, kPrivateSuffix.size());
  return text;
}

}  // namespace prism::pipeline
