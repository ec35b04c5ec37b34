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

// `text` as a message echoes it: on one line (control characters written as \n, \t,
// \x1b) and at most about `max` characters, its middle cut out and marked "…", so that a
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
  std::string shown;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') shown += "\\n";
    else if (c == '\t') shown += "\\t";
    else if (u < 0x20 || u == 0x7f) {
      constexpr char kHex[] = "0123456789abcdef";
      shown += {'\\', 'x', kHex[u >> 4], kHex[u & 15]};
    } else {
      shown += c;
    }
  }
  return shown;
}

}  // namespace vn
