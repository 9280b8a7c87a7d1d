#include "prism/compiler/shaderlab/pragma_scanner.h"

#include <algorithm>
#include <string_view>
#include <utility>

namespace prism::shaderlab {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Replaces comments with spaces, keeping newlines so positions stay put.
std::string blankComments(std::string_view text) {
  std::string out(text);
  size_t i = 0;
  while (i < out.size()) {
    if (out[i] == '"') {  // a string literal, e.g. an #include path with "//"
      ++i;
      while (i < out.size() && out[i] != '"' && out[i] != '\n') ++i;
      if (i < out.size() && out[i] == '"') ++i;
    } else if (out.compare(i, 2, "//") == 0) {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out.compare(i, 2, "/*") == 0) {
      const size_t close = out.find("*/", i + 2);
      const size_t end = close == std::string::npos ? out.size() : close + 2;
      for (; i < end; ++i)
        if (out[i] != '\n') out[i] = ' ';
    } else {
      ++i;
    }
  }
  return out;
}

// The program text with `\` line continuations removed (the preprocessor's
// first step, before comments), and the file position of every character.
struct SplicedText {
  std::string text;
  std::vector<std::pair<int, int>> where;  // line, column
};

SplicedText splice(std::string_view text, const SourceLocation& start) {
  SplicedText out;
  int line = start.line;
  int column = start.column;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\') {  // a continuation when only blanks follow on this line
      size_t j = i + 1;
      while (j < text.size() && isBlank(text[j])) ++j;
      if (j >= text.size() || text[j] == '\n') {
        i = j;
        ++line;
        column = 1;
        continue;
      }
    }
    out.text += c;
    out.where.emplace_back(line, column);
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return out;
}

}  // namespace

std::vector<Directive> scanDirectives(const SourceChunk& chunk) {
  std::vector<Directive> directives;
  const SplicedText spliced = splice(chunk.text, chunk.start);
  const std::string t = blankComments(spliced.text);
  auto at = [&](size_t index) {
    return SourceLocation{chunk.start.file, spliced.where[index].first, spliced.where[index].second};
  };
  size_t i = 0;
  auto skipBlanks = [&] {
    while (i < t.size() && isBlank(t[i])) ++i;
  };
  auto readWord = [&](size_t& wordStart) {
    skipBlanks();
    wordStart = i;
    while (i < t.size() && !isBlank(t[i]) && t[i] != '\n') ++i;
    return t.substr(wordStart, i - wordStart);
  };
  while (i < t.size()) {
    const size_t lineEnd = std::min(t.find('\n', i), t.size());
    skipBlanks();
    if (i < lineEnd && t[i] == '#') {
      const size_t hash = i++;
      size_t wordStart = 0;
      const std::string keyword = readWord(wordStart);
      Directive directive;
      directive.location = at(hash);
      if (keyword == "pragma") {
        directive.kind = Directive::Kind::Pragma;
        directive.pragma.location = directive.location;
        directive.pragma.name = readWord(wordStart);
        for (;;) {
          std::string word = readWord(wordStart);
          if (word.empty()) break;
          directive.pragma.arguments.push_back({std::move(word), at(wordStart)});
        }
        if (!directive.pragma.name.empty()) directives.push_back(std::move(directive));
      } else if (keyword == "if" || keyword == "ifdef" || keyword == "ifndef" || keyword == "elif" ||
                 keyword == "else" || keyword == "endif" || keyword == "define" || keyword == "undef") {
        skipBlanks();
        directive.kind = keyword == "define" || keyword == "undef" ? Directive::Kind::Define : Directive::Kind::Conditional;
        directive.keyword = keyword;
        directive.rest = t.substr(i, lineEnd - i);
        directives.push_back(std::move(directive));
      } else if (keyword == "include") {
        skipBlanks();
        const char open = i < lineEnd ? t[i] : '\0';
        const char close = open == '<' ? '>' : '"';
        const size_t end = t.find(close, i + 1);
        if ((open == '"' || open == '<') && end != std::string::npos && end < lineEnd) {
          directive.kind = Directive::Kind::Include;
          directive.includePath = t.substr(i + 1, end - i - 1);
          directive.angled = open == '<';
          directives.push_back(std::move(directive));
        }
      }
    }
    i = lineEnd + 1;
  }
  return directives;
}

std::vector<variants::Pragma> scanPragmas(const SourceChunk& chunk) {
  std::vector<variants::Pragma> pragmas;
  for (Directive& directive : scanDirectives(chunk))
    if (directive.kind == Directive::Kind::Pragma) pragmas.push_back(std::move(directive.pragma));
  return pragmas;
}

}  // namespace prism::shaderlab
