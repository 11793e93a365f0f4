// SPDX-License-Identifier: MIT
// host_sim/text.hpp — line numbers, quoting and out-of-memory reporting for the loaders'
// messages, and guarded(), which turns a loading step's exceptions and allocation failures
// into such a message.
//
// The loaders never read a file's text a second time to check it; they only map what the
// parser reports (a byte offset, a number of lines) to the line a person sees, with the line
// ends of tinyobjloader's reader: "\n", "\r\n" and a lone "\r" each end a line. JSON messages
// use the same rule, so a file with lone carriage returns gets the lines its editor shows.
#pragma once

#include <cstddef>
#include <exception>
#include <new>
#include <string>
#include <string_view>

namespace fixshade::host {

// Line numbers for offsets visited in increasing order, in O(text size) over all of them.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  // The 1-based line holding byte `at` (a line end belongs to the line it ends); past the
  // end: the line after the last line end, or the last line when the text ends without one.
  // `at` must not decrease from one call to the next.
  size_t line_of(size_t at) {
    const size_t end = at < text_.size() ? at : text_.size();
    for (; pos_ < end; ++pos_)
      if (ends_line(pos_)) ++line_;
    return line_;
  }
  bool ends_line(size_t i) const {
    return text_[i] == '\n' || (text_[i] == '\r' && (i + 1 >= text_.size() || text_[i + 1] != '\n'));
  }

 private:
  std::string_view text_;
  size_t pos_ = 0, line_ = 1;
};

// The 1-based line holding byte `at` of text; at ≥ text.size(): its last line. O(at).
inline size_t line_at(std::string_view text, size_t at) {
  if (at >= text.size()) {
    if (text.empty()) return 1;
    at = text.size() - 1;
  }
  LineCursor c(text);
  return c.line_of(at);
}

// The byte offset just past the end of line `lines` (its line end included); text.size()
// when text has fewer lines.
inline size_t end_of_lines(std::string_view text, size_t lines) {
  const LineCursor c(text);
  size_t seen = 0;
  for (size_t i = 0; i < text.size(); ++i)
    if (c.ends_line(i) && ++seen == lines) return i + 1;
  return text.size();
}

// ch, or '?' for a control or non-ASCII byte: what a message may show of input, so control
// bytes and broken UTF-8 stay out of the terminal.
inline char printable(char ch) {
  const unsigned char c = static_cast<unsigned char>(ch);
  return c < 0x20 || c >= 0x7f ? '?' : ch;
}

// s for a message, in single quotes: at most max bytes of it (then "..." and its size), so
// a message never echoes unbounded input. Control and non-ASCII bytes become '?'.
inline std::string quote(std::string_view s, size_t max = 48) {
  std::string q = "'";
  for (size_t i = 0; i < s.size() && i < max; ++i) q += printable(s[i]);
  q += '\'';
  if (s.size() > max) q += "... (" + std::to_string(s.size()) + " bytes)";
  return q;
}

// While alive, remembers whether an allocation failed anywhere — also inside code that
// catches the exception and carries on (iostreams do: a failed insertion only sets badbit),
// which would otherwise turn running out of memory into a wrong message or wrong data.
// Installs a new-handler that notes the failure and throws std::bad_alloc. Nests; one
// thread (the simulator loads on one).
class OutOfMemoryWatch {
 public:
  OutOfMemoryWatch() : previous_(std::set_new_handler(&handler)), outer_seen_(flag()) { flag() = false; }
  ~OutOfMemoryWatch() {
    std::set_new_handler(previous_);
    flag() = flag() || outer_seen_;
  }
  OutOfMemoryWatch(const OutOfMemoryWatch&) = delete;
  OutOfMemoryWatch& operator=(const OutOfMemoryWatch&) = delete;
  bool seen() const { return flag(); }

 private:
  static bool& flag() {
    static bool seen = false;
    return seen;
  }
  [[noreturn]] static void handler() {
    flag() = true;
    throw std::bad_alloc();
  }
  std::new_handler previous_;
  bool outer_seen_;
};

// *error = "<path>: out of memory", or only "out of memory" when even that cannot be
// allocated (13 bytes fit std::string's own storage). For the loaders' bad_alloc handlers.
inline void out_of_memory_error(const std::string& path, std::string* error) noexcept {
  try {
    *error = path + ": out of memory";
  } catch (...) {
    *error = "out of memory";
  }
}

// Runs the loading step step() → ok, turning every std::exception and every allocation
// failure — also one that code inside the step catches and carries on from — into a failure
// with *error set: the message of out_of_memory_error for an allocation failure (replacing
// whatever the step wrote), "<path>: internal error while loading: <what()>" for any other
// exception, else what the step wrote. On failure it then calls undo() (which must not
// throw; it drops what the step left half-made) and makes every control and non-ASCII byte
// of *error '?' (messages quote input). Returns ok.
template <typename Step, typename Undo>
bool guarded(const std::string& path, std::string* error, Step&& step, Undo&& undo) {
  bool ok = false;
  {
    OutOfMemoryWatch watch;  // also failures that iostreams inside the parsers swallow
    try {
      ok = step();
    } catch (const std::bad_alloc&) {
      ok = false;
    } catch (const std::exception& e) {
      ok = false;
      try {
        *error = path + ": internal error while loading: " + e.what();
      } catch (...) {
        *error = "out of memory";
      }
    }
    if (watch.seen()) {
      ok = false;
      out_of_memory_error(path, error);
    }
  }
  if (!ok) {
    undo();
    for (char& ch : *error) ch = printable(ch);
  }
  return ok;
}

// guarded for a step that leaves nothing to undo when it fails.
template <typename Step>
bool guarded(const std::string& path, std::string* error, Step&& step) {
  return guarded(path, error, step, [] {});
}

}  // namespace fixshade::host
