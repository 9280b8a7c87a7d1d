#include "prism/compiler/pragma_conditions.h"

#include <cctype>
#include <optional>

namespace prism {
namespace {

bool isIdentifierStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The first identifier of `text` (the macro a #ifdef or #define names).
std::string firstIdentifier(const std::string& text) {
  size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  size_t end = i;
  while (end < text.size() && isIdentifierChar(text[end])) ++end;
  return text.substr(i, end - i);
}

// A recursive-descent reader of #if expressions over integers. Identifiers are
// replaced by their macro's value (read again as an expression) or 0.
class Expression {
 public:
  Expression(const std::string& text, const std::map<std::string, std::string>& macros, int depth)
      : text_(text), macros_(macros), depth_(depth) {}

  std::optional<long long> read() {
    const std::optional<long long> value = conditional();
    skipSpace();
    if (!value || pos_ != text_.size()) return std::nullopt;
    return value;
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool take(const char* op) {
    skipSpace();
    const size_t n = std::char_traits<char>::length(op);
    if (text_.compare(pos_, n, op) != 0) return false;
    // "<" is not the start of "<<" or "<=", "&" not of "&&", and so on.
    if (n == 1 && pos_ + 1 < text_.size()) {
      const char next = text_[pos_ + 1];
      if ((op[0] == '<' || op[0] == '>') && (next == op[0] || next == '=')) return false;
      if ((op[0] == '&' || op[0] == '|') && next == op[0]) return false;
      if ((op[0] == '!' || op[0] == '=') && next == '=') return false;
    }
    pos_ += n;
    return true;
  }

  std::optional<long long> conditional() {
    std::optional<long long> c = binary(0);
    if (!c || !take("?")) return c;
    const std::optional<long long> a = conditional();
    if (!a || !take(":")) return std::nullopt;
    const std::optional<long long> b = conditional();
    if (!b) return std::nullopt;
    return *c ? a : b;
  }

  // Binary operators by precedence, loosest first.
  std::optional<long long> binary(int level) {
    static const std::vector<std::vector<const char*>> levels = {
        {"||"}, {"&&"}, {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<=", ">=", "<", ">"}, {"<<", ">>"}, {"+", "-"},
        {"*", "/", "%"}};
    if (level == static_cast<int>(levels.size())) return unary();
    std::optional<long long> left = binary(level + 1);
    for (;;) {
      if (!left) return std::nullopt;
      const char* matched = nullptr;
      for (const char* op : levels[level])
        if (take(op)) {
          matched = op;
          break;
        }
      if (!matched) return left;
      const std::optional<long long> right = binary(level + 1);
      if (!right) return std::nullopt;
      const std::string op = matched;
      const long long a = *left, b = *right;
      if ((op == "/" || op == "%") && b == 0) return std::nullopt;
      left = op == "||" ? (a || b) : op == "&&" ? (a && b) : op == "|" ? (a | b) : op == "^" ? (a ^ b)
           : op == "&" ? (a & b) : op == "==" ? (a == b) : op == "!=" ? (a != b) : op == "<=" ? (a <= b)
           : op == ">=" ? (a >= b) : op == "<" ? (a < b) : op == ">" ? (a > b) : op == "<<" ? (a << (b & 63))
           : op == ">>" ? (a >> (b & 63)) : op == "+" ? a + b : op == "-" ? a - b : op == "*" ? a * b
           : op == "/" ? a / b : a % b;
    }
  }

  std::optional<long long> unary() {
    if (take("!")) {
      const auto v = unary();
      return v ? std::optional<long long>(!*v) : std::nullopt;
    }
    if (take("-")) {
      const auto v = unary();
      return v ? std::optional<long long>(-*v) : std::nullopt;
    }
    if (take("+")) return unary();
    if (take("~")) {
      const auto v = unary();
      return v ? std::optional<long long>(~*v) : std::nullopt;
    }
    return primary();
  }

  std::optional<long long> primary() {
    skipSpace();
    if (take("(")) {
      const std::optional<long long> v = conditional();
      if (!v || !take(")")) return std::nullopt;
      return v;
    }
    if (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      size_t end = pos_;
      while (end < text_.size() && std::isalnum(static_cast<unsigned char>(text_[end]))) ++end;
      if (end < text_.size() && text_[end] == '.') return std::nullopt;  // floating point
      std::string digits = text_.substr(pos_, end - pos_);
      while (!digits.empty() && (digits.back() == 'u' || digits.back() == 'U' || digits.back() == 'l' ||
                                 digits.back() == 'L'))
        digits.pop_back();
      pos_ = end;
      try {
        size_t used = 0;
        const long long v = std::stoll(digits, &used, 0);
        if (used != digits.size()) return std::nullopt;
        return v;
      } catch (...) {
        return std::nullopt;
      }
    }
    if (pos_ < text_.size() && isIdentifierStart(text_[pos_])) {
      size_t end = pos_;
      while (end < text_.size() && isIdentifierChar(text_[end])) ++end;
      const std::string name = text_.substr(pos_, end - pos_);
      pos_ = end;
      if (name == "defined") {
        const bool parenthesized = take("(");
        skipSpace();
        size_t nameEnd = pos_;
        while (nameEnd < text_.size() && isIdentifierChar(text_[nameEnd])) ++nameEnd;
        const std::string macro = text_.substr(pos_, nameEnd - pos_);
        pos_ = nameEnd;
        if (macro.empty() || (parenthesized && !take(")"))) return std::nullopt;
        return macros_.count(macro) ? 1 : 0;
      }
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == '(') return std::nullopt;  // a function-like macro
      auto it = macros_.find(name);
      if (it == macros_.end()) return 0;
      if (depth_ > 16) return std::nullopt;
      return Expression(it->second, macros_, depth_ + 1).read();
    }
    return std::nullopt;
  }

  const std::string& text_;
  const std::map<std::string, std::string>& macros_;
  int depth_;
  size_t pos_ = 0;
};

}  // namespace

PragmaConditions::PragmaConditions(const std::vector<std::pair<std::string, std::string>>& macros)
    : macros_(macros.begin(), macros.end()) {}

std::optional<long long> PragmaConditions::evaluate(const std::string& expression) const {
  return Expression(expression, macros_, 0).read();
}

void PragmaConditions::apply(const shaderlab::Directive& directive) {
  const std::string& keyword = directive.keyword;
  if (directive.kind == shaderlab::Directive::Kind::Define) {
    if (!active()) return;
    const std::string name = firstIdentifier(directive.rest);
    if (name.empty()) return;
    if (keyword == "undef") {
      macros_.erase(name);
      return;
    }
    size_t valueStart = directive.rest.find(name) + name.size();
    // NAME(args): a function-like macro; its value cannot be used in #if here.
    std::string value = directive.rest.substr(valueStart);
    if (!value.empty() && value[0] == '(') value = "(";
    macros_[name] = value.empty() ? "" : value;
    return;
  }
  // An unreadable condition makes every branch of its #if count: its pragmas are kept.
  auto evaluateCondition = [&](Frame& frame) {
    const std::optional<long long> value = evaluate(directive.rest);
    if (!value) frame.unknown = true;
    return value && *value != 0;
  };
  if (keyword == "if" || keyword == "ifdef" || keyword == "ifndef") {
    Frame frame;
    frame.parentActive = active();
    bool condition = true;
    if (keyword == "if") condition = evaluateCondition(frame);
    else if (keyword == "ifdef") condition = macros_.count(firstIdentifier(directive.rest)) > 0;
    else condition = macros_.count(firstIdentifier(directive.rest)) == 0;
    frame.active = frame.parentActive && (condition || frame.unknown);
    frame.taken = condition;
    frames_.push_back(frame);
  } else if (frames_.empty()) {
    return;  // an #elif/#else/#endif without #if: glslang reports it when compiling
  } else if (keyword == "elif") {
    Frame& frame = frames_.back();
    const bool condition = !frame.taken && evaluateCondition(frame);
    frame.active = frame.parentActive && (condition || frame.unknown);
    frame.taken = frame.taken || condition;
  } else if (keyword == "else") {
    Frame& frame = frames_.back();
    frame.active = frame.parentActive && (!frame.taken || frame.unknown);
    frame.taken = true;
  } else if (keyword == "endif") {
    frames_.pop_back();
  }
}

}  // namespace prism
