// SPDX-License-Identifier: MIT
// host_sim/text.hpp — line numbers and quoting for the loaders' messages.
//
// The loaders never read a file's text a second time to check it; they only map what the
// parser reports (a byte offset, a number of lines) to the line a person sees, with the line
// ends of tinyobjloader's reader: "\n", "\r\n" and a lone "\r" each end a line. JSON messages
// use the same rule, so a file with lone carriage returns gets the lines its editor shows.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace fixshade::host {

// The 1-based line holding byte `at` of text (a line end belongs to the line it ends);
// past the end: the last line. O(at).
inline size_t line_at(std::string_view text, size_t at) {
  size_t line = 1;
  const size_t end = at < text.size() ? at : text.size();
  for (size_t i = 0; i < end; ++i)
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) ++line;
  if (at >= text.size() && !text.empty() && (text.back() == '\n' || text.back() == '\r')) --line;
  return line;
}

// The byte offset just past the end of line `lines` (its line end included); text.size()
// when text has fewer lines.
inline size_t end_of_lines(std::string_view text, size_t lines) {
  size_t seen = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool lf = text[i] == '\n';
    const bool cr = text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n');
    if ((lf || cr) && ++seen == lines) return i + 1;
  }
  return text.size();
}

// s for a message, in single quotes: at most max bytes of it (then "..." and its size), so
// a message never echoes unbounded input. Control and non-ASCII bytes become '?'.
inline std::string quote(std::string_view s, size_t max = 48) {
  std::string q = "'";
  for (size_t i = 0; i < s.size() && i < max; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    q += c < 0x20 || c >= 0x7f ? '?' : static_cast<char>(c);
  }
  q += '\'';
  if (s.size() > max) q += "... (" + std::to_string(s.size()) + " bytes)";
  return q;
}

// *error = "<path>: out of memory", or only "out of memory" when even that cannot be
// allocated (13 bytes fit std::string's own storage). For the loaders' bad_alloc handlers.
inline void out_of_memory_error(const std::string& path, std::string* error) noexcept {
  try {
    *error = path + ": out of memory";
  } catch (...) {
    *error = "out of memory";
  }
}

}  // namespace fixshade::host
