#include "prism/compiler/shaderlab/lexer.h"

#include <algorithm>

#include "prism/io/read_file.h"

namespace prism::shaderlab {
namespace {

bool isIdentifierStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifierChar(char c) { return isIdentifierStart(c) || isDigit(c); }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool isPunctuation(char c) {
  return c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ',' || c == '=';
}
// Other printable symbols, e.g. the `*` of a fixed-function `combine texture * primary`:
// tokens the parser skips or reports, not lexical errors.
bool isSymbol(char c) { return c != '"' && c > ' ' && c < 0x7f && !isPunctuation(c); }

// The keyword that closes a program block opened by `opening`, or empty when
// `opening` opens none.
std::string_view programEndKeyword(std::string_view opening) {
  if (opening == "CGPROGRAM" || opening == "CGINCLUDE") return "ENDCG";
  if (opening == "HLSLPROGRAM" || opening == "HLSLINCLUDE") return "ENDHLSL";
  if (opening == "GLSLPROGRAM" || opening == "GLSLINCLUDE") return "ENDGLSL";
  return {};
}

}  // namespace

Lexer::Lexer(std::string_view source, std::string file, DiagnosticList& diagnostics)
    : source_(withoutByteOrderMark(source)), file_(std::move(file)), diagnostics_(diagnostics) {
  lineStarts_.push_back(0);
  for (size_t i = 0; i < source_.size(); ++i)
    if (source_[i] == '\n') lineStarts_.push_back(i + 1);
}

SourceLocation Lexer::locationAt(size_t offset) const {
  auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  const size_t line = static_cast<size_t>(it - lineStarts_.begin());
  return {file_, static_cast<int>(line), static_cast<int>(offset - lineStarts_[line - 1] + 1)};
}

void Lexer::skipSpaceAndComments() {
  while (pos_ < source_.size()) {
    const char c = source_[pos_];
    if (isSpace(c)) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < source_.size() && source_[pos_ + 1] == '/') {
      while (pos_ < source_.size() && source_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < source_.size() && source_[pos_ + 1] == '*') {
      const size_t close = source_.find("*/", pos_ + 2);
      if (close == std::string_view::npos) {
        diagnostics_.error(locationAt(pos_), "unterminated comment: expected '*/'");
        pos_ = source_.size();
        endedInsideToken_ = true;
      } else {
        pos_ = close + 2;
      }
    } else {
      return;
    }
  }
}

Token Lexer::next() {
  for (;;) {
    skipSpaceAndComments();
    Token token;
    token.location = locationAt(pos_);
    if (pos_ >= source_.size()) return token;  // End
    const size_t start = pos_;
    const char c = source_[pos_];

    if (isPunctuation(c)) {
      ++pos_;
      token.kind = TokenKind::Punctuation;
      token.text = std::string(1, c);
      return token;
    }
    if (c == '"') {
      const size_t close = source_.find_first_of("\"\n", pos_ + 1);
      const bool terminated = close != std::string_view::npos && source_[close] == '"';
      const size_t textEnd = close == std::string_view::npos ? source_.size() : close;
      if (!terminated) diagnostics_.error(token.location, "unterminated string: expected '\"'");
      token.kind = TokenKind::String;
      token.text = std::string(source_.substr(start + 1, textEnd - start - 1));
      pos_ = terminated ? close + 1 : textEnd;
      return token;
    }
    const bool signedNumber = (c == '-' || c == '+') && pos_ + 1 < source_.size() &&
                              (isDigit(source_[pos_ + 1]) || source_[pos_ + 1] == '.');
    if (isDigit(c) || signedNumber || (c == '.' && pos_ + 1 < source_.size() && isDigit(source_[pos_ + 1]))) {
      if (signedNumber) ++pos_;
      while (pos_ < source_.size() && (isDigit(source_[pos_]) || source_[pos_] == '.')) ++pos_;
      if (pos_ < source_.size() && (source_[pos_] == 'e' || source_[pos_] == 'E')) {
        size_t p = pos_ + 1;
        if (p < source_.size() && (source_[p] == '+' || source_[p] == '-')) ++p;
        if (p < source_.size() && isDigit(source_[p])) {
          pos_ = p;
          while (pos_ < source_.size() && isDigit(source_[pos_])) ++pos_;
        }
      }
      token.kind = TokenKind::Number;
      // A digit-led word such as `2D` or `2DArray` is a name, not a number.
      if (!signedNumber && pos_ < source_.size() && isIdentifierStart(source_[pos_])) {
        while (pos_ < source_.size() && isIdentifierChar(source_[pos_])) ++pos_;
        token.kind = TokenKind::Identifier;
      }
      token.text = std::string(source_.substr(start, pos_ - start));
      return token;
    }
    if (isIdentifierStart(c)) {
      while (pos_ < source_.size() && isIdentifierChar(source_[pos_])) ++pos_;
      token.kind = TokenKind::Identifier;
      token.text = std::string(source_.substr(start, pos_ - start));
      const std::string_view endKeyword = programEndKeyword(token.text);
      if (!endKeyword.empty()) return lexProgramBlock(std::move(token), endKeyword);
      return token;
    }
    if (isSymbol(c) && !isIdentifierChar(c)) {
      ++pos_;
      token.kind = TokenKind::Punctuation;
      token.text = std::string(1, c);
      return token;
    }
    // Anything else: report the whole run of unexpected bytes once.
    auto isGarbage = [](char b) {
      const auto u = static_cast<unsigned char>(b);
      return !isSpace(b) && (u < 0x20 || u >= 0x7f);
    };
    while (pos_ < source_.size() && isGarbage(source_[pos_])) ++pos_;
    static const char* hex = "0123456789abcdef";
    const auto first = static_cast<unsigned char>(c);
    diagnostics_.error(token.location, std::string("unexpected byte 0x") + hex[first >> 4] + hex[first & 15] +
                                           (pos_ - start > 1 ? " (and " + std::to_string(pos_ - start - 1) + " more)" : ""));
  }
}

Token Lexer::lexProgramBlock(Token opening, std::string_view endKeyword) {
  opening.kind = TokenKind::ProgramBlock;
  opening.bodyStart = locationAt(pos_);
  // The block ends at the first whole-word end keyword, as in Unity: the
  // program text is not tokenized, so a keyword in an HLSL comment ends it too.
  size_t search = pos_;
  for (;;) {
    const size_t found = source_.find(endKeyword, search);
    if (found == std::string_view::npos) {
      diagnostics_.error(opening.location, "unterminated " + opening.text + " block: expected " +
                                               std::string(endKeyword));
      opening.body = std::string(source_.substr(pos_));
      pos_ = source_.size();
      endedInsideToken_ = true;
      return opening;
    }
    const size_t after = found + endKeyword.size();
    const bool wordStart = found == 0 || !isIdentifierChar(source_[found - 1]);
    const bool wordEnd = after >= source_.size() || !isIdentifierChar(source_[after]);
    if (wordStart && wordEnd) {
      opening.body = std::string(source_.substr(pos_, found - pos_));
      pos_ = after;
      return opening;
    }
    search = after;
  }
}

std::string Lexer::rawUntilClosingParen() {
  const size_t start = pos_;
  int depth = 1;
  while (pos_ < source_.size()) {
    const char c = source_[pos_];
    if (c == '\n' || c == ']') break;  // attributes stay on one line
    ++pos_;
    if (c == '(') ++depth;
    if (c == ')' && --depth == 0) return std::string(source_.substr(start, pos_ - 1 - start));
  }
  diagnostics_.error(locationAt(start > 0 ? start - 1 : 0), "unterminated attribute arguments: expected ')'");
  return std::string(source_.substr(start, pos_ - start));
}

}  // namespace prism::shaderlab
