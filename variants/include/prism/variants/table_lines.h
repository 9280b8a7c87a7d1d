#pragma once
// The line reading the data tables share (variants/shortcuts.table, the Unity
// compiler profiles): each line numbered from 1, with its `#` comment removed.

#include <algorithm>
#include <string_view>

namespace prism::variants {

template <typename LineReader>  // void(std::string_view line, int number)
void forEachTableLine(std::string_view text, LineReader&& read) {
  int number = 0;
  for (size_t pos = 0; pos <= text.size();) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    read(line, number);
  }
}

}  // namespace prism::variants
