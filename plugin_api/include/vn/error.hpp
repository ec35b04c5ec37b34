// vn::Error: the one exception type of VizNav. Its message is a full sentence a user
// can act on (what, where, what to do); the host prints it as one line and exits.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace vn {

// Default visibility: plugins are built with hidden symbols, and the host must still
// recognise an Error thrown inside a plugin.
class __attribute__((visibility("default"))) Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The length of the UTF-8 character that starts at text[at], or 0 where none does (a stray
// continuation byte, an overlong form, a surrogate, a cut-off sequence, a byte like 0xff).
inline std::size_t utf8_char_length(std::string_view text, std::size_t at) {
  auto byte = [&](std::size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  auto cont = [&](std::size_t i, unsigned lo = 0x80, unsigned hi = 0xBF) { return byte(i) >= lo && byte(i) <= hi; };
  const unsigned b = byte(at);
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF) return cont(at + 1) ? 2 : 0;
  if (b >= 0xE0 && b <= 0xEF) {
    const unsigned lo = b == 0xE0 ? 0xA0 : 0x80, hi = b == 0xED ? 0x9F : 0xBF;
    return cont(at + 1, lo, hi) && cont(at + 2) ? 3 : 0;
  }
  if (b >= 0xF0 && b <= 0xF4) {
    const unsigned lo = b == 0xF0 ? 0x90 : 0x80, hi = b == 0xF4 ? 0x8F : 0xBF;
    return cont(at + 1, lo, hi) && cont(at + 2) && cont(at + 3) ? 4 : 0;
  }
  return 0;
}

// Where the first byte that is not part of a UTF-8 character is, or text.size() if none.
inline std::size_t first_non_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t n = utf8_char_length(text, at);
    if (n == 0) return at;
    at += n;
  }
  return text.size();
}

// `text` as a message echoes it: on one line (control characters written as \n, \t,
// \x1b, and a byte that is not UTF-8 as \xff, so that the message itself is UTF-8) and at
// most about `max` characters, its middle cut out and marked "…", so that a
// 100k-character key or path does not bury the message. The start and the end (a path's
// file name) stay.
inline std::string shorten(std::string_view text, std::size_t max = 80) {
  if (text.size() > max) {
    // Cut between UTF-8 characters, never inside one.
    auto boundary = [&](std::size_t at) {
      while (at > 0 && at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80) --at;
      return at;
    };
    const std::size_t head = boundary(max / 2), tail = boundary(text.size() - (max - max / 2 - 1));
    return shorten(text.substr(0, head), max) + "…" + shorten(text.substr(tail), max);
  }
  constexpr char kHex[] = "0123456789abcdef";
  std::string shown;
  for (std::size_t at = 0; at < text.size();) {
    const char c = text[at];
    const auto u = static_cast<unsigned char>(c);
    const std::size_t n = utf8_char_length(text, at);
    if (c == '\n')
      shown += "\\n";
    else if (c == '\t')
      shown += "\\t";
    else if (u < 0x20 || u == 0x7f || n == 0)
      shown += {'\\', 'x', kHex[u >> 4], kHex[u & 15]};
    else
      shown.append(text.substr(at, n));
    at += n == 0 ? 1 : n;
  }
  return shown;
}

}  // namespace vn
