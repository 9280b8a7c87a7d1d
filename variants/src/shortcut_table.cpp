#include "prism/variants/shortcut_table.h"

#include <algorithm>
#include <cctype>

#include "prism/variants/keyword_declaration.h"
#include "prism/variants/table_lines.h"

namespace prism::variants {
namespace {

struct Word {
  std::string text;
  int column;  // 1-based
};

// Splits `line` into words separated by spaces, with '|', ';', ':' and '='
// as words of their own.
std::vector<Word> splitWords(std::string_view line) {
  std::vector<Word> words;
  size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '|' || c == ';' || c == ':' || c == '=') {
      words.push_back({std::string(1, c), static_cast<int>(i) + 1});
      ++i;
    } else {
      const size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != '|' &&
             line[i] != ';' && line[i] != ':' && line[i] != '=')
        ++i;
      words.push_back({std::string(line.substr(start, i - start)), static_cast<int>(start) + 1});
    }
  }
  return words;
}

// Parses one non-comment line; returns false (with a diagnostic) when malformed.
bool parseShortcutLine(const std::vector<Word>& words, SourceLocation at, Shortcut& out,
                       DiagnosticList& diagnostics) {
  auto located = [&](int column) {
    SourceLocation l = at;
    l.column = column;
    return l;
  };
  if (words.size() < 2 || words[1].text != ":") {
    diagnostics.error(located(words[0].column), "expected 'name: keyword sets' in shortcut table");
    return false;
  }
  if (!isValidKeywordName(words[0].text)) {
    diagnostics.error(located(words[0].column), "invalid shortcut name '" + words[0].text + "'");
    return false;
  }
  out.name = words[0].text;
  out.location = located(words[0].column);
  out.sets.emplace_back();
  size_t i = 2;
  for (; i < words.size() && words[i].text != ";"; ++i) {
    const Word& w = words[i];
    if (w.text == "|") {
      if (out.sets.back().empty()) {
        diagnostics.error(located(w.column), "empty keyword set in shortcut '" + out.name + "'");
        return false;
      }
      out.sets.emplace_back();
    } else if (isNoKeyword(w.text)) {
      out.sets.back().push_back("");
    } else if (isValidKeywordName(w.text)) {
      out.sets.back().push_back(w.text);
    } else {
      diagnostics.error(located(w.column), "invalid keyword '" + w.text + "' in shortcut '" + out.name + "'");
      return false;
    }
  }
  if (out.sets.back().empty()) {
    const int column = i < words.size() ? words[i].column : words.back().column;
    diagnostics.error(located(column), "empty keyword set in shortcut '" + out.name + "'");
    return false;
  }
  auto declared = [&](const std::string& keyword) {
    return std::any_of(out.sets.begin(), out.sets.end(), [&](const auto& set) {
      return std::find(set.begin(), set.end(), keyword) != set.end();
    });
  };
  // Sections after the sets, each after a ';': options (option=KEYWORD ...),
  // or one requirement (KEYWORD needs KEYWORD...). Every KEYWORD is the shortcut's.
  while (i < words.size()) {
    const size_t start = ++i;
    size_t end = start;
    while (end < words.size() && words[end].text != ";") ++end;
    if (end - start >= 3 && words[start + 1].text == "needs") {
      auto known = [&](const Word& w) {
        if (declared(w.text)) return true;
        diagnostics.error(located(w.column),
                          "requirement names '" + w.text + "', which shortcut '" + out.name + "' does not declare");
        return false;
      };
      if (!known(words[start])) return false;
      KeywordRequirement requirement{words[start].text, {}};
      for (size_t k = start + 2; k < end; ++k) {
        if (!known(words[k])) return false;
        requirement.anyOf.push_back(words[k].text);
      }
      out.requirements.push_back(std::move(requirement));
      i = end;
      continue;
    }
    for (i = start; i < end; i += 3) {
      if (i + 2 >= end || words[i + 1].text != "=") {
        diagnostics.error(located(words[i].column),
                          "expected 'option=KEYWORD' or 'KEYWORD needs KEYWORD...' in shortcut '" + out.name + "'");
        return false;
      }
      const std::string& keyword = words[i + 2].text;
      if (!declared(keyword)) {
        diagnostics.error(located(words[i + 2].column),
                          "option '" + words[i].text + "' removes '" + keyword + "', which shortcut '" +
                              out.name + "' does not declare");
        return false;
      }
      out.options[words[i].text] = keyword;
    }
    i = end;
  }
  return true;
}

}  // namespace

bool ShortcutTable::load(std::string_view text, const std::string& file, DiagnosticList& diagnostics) {
  bool ok = true;
  forEachTableLine(text, [&](std::string_view line, int lineNumber) {
    const std::vector<Word> words = splitWords(line);
    if (words.empty()) return;
    Shortcut shortcut;
    if (!parseShortcutLine(words, {file, lineNumber, 0}, shortcut, diagnostics)) {
      ok = false;
      return;
    }
    auto existing = std::find_if(shortcuts_.begin(), shortcuts_.end(),
                                 [&](const Shortcut& s) { return s.name == shortcut.name; });
    if (existing != shortcuts_.end())
      *existing = std::move(shortcut);
    else
      shortcuts_.push_back(std::move(shortcut));
  });
  return ok;
}

const Shortcut* ShortcutTable::find(std::string_view name) const {
  for (const Shortcut& s : shortcuts_)
    if (s.name == name) return &s;
  return nullptr;
}

const ShortcutTable& ShortcutTable::builtin() {
  static const ShortcutTable table = [] {
    ShortcutTable t;
    DiagnosticList ignored;  // the shipped table is checked by a unit test
    t.load(builtinShortcutTableText(), "shortcuts.table", ignored);
    return t;
  }();
  return table;
}

}  // namespace prism::variants
