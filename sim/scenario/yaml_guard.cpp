#include "sim/scenario/yaml_guard.hpp"

#include <cstdio>
#include <vector>

namespace ramp::sim::yaml {
namespace {

std::string hex_byte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

/// Length of the UTF-8 sequence starting at s[i], or 0 when it is invalid
/// (overlong forms, surrogates and code points above U+10FFFF are invalid).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) n = 3;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

/// Text, not binary: valid UTF-8 without NUL or other control characters (tab, LF, CR allowed).
std::optional<Problem> check_encoding(const std::string& t) {
  int line = 0, column = 0;
  std::size_t i = 0;
  if (t.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;  // UTF-8 byte order mark
  while (i < t.size()) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c == '\n') {
      ++line, column = 0, ++i;
      continue;
    }
    if (c == 0) return Problem{{line, column, 0}, "binary data, not a YAML text file (byte 0x00)"};
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F)
      return Problem{{line, column, 0}, "control character " + hex_byte(c) + " is not allowed in YAML text"};
    const std::size_t n = utf8_length(t, i);
    if (n == 0) return Problem{{line, column, 0}, "invalid UTF-8 (byte " + hex_byte(c) + "): not a YAML text file"};
    i += n;
    column += static_cast<int>(n);
  }
  return std::nullopt;
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

/// Tabs in indentation, and an estimate of the nesting depth that never underestimates the
/// common forms of deep nesting: [ and { (outside quotes and comments), indentation levels,
/// and compact "- " / "? " / ": " entries at the start of a line.
std::optional<Problem> check_layout(const std::string& t, const Limits& limits) {
  std::vector<int> indents;      // block indentation stack [columns]
  int flow = 0;                  // open [ and {
  int base = 0;                  // block depth of the line where the open flow collection started
  char quote = 0;                // inside '...' or "..."
  int block_scalar_parent = -1;  // >= 0: inside a | or > scalar below a line of this indentation
  const std::string deep = "nesting deeper than " + std::to_string(limits.max_depth) + " levels";

  std::size_t i = 0;
  for (int line = 0; i < t.size() || line == 0; ++line) {
    std::size_t end = t.find('\n', i);
    if (end == std::string::npos) end = t.size();
    std::size_t e = end;
    if (e > i && t[e - 1] == '\r') --e;
    std::size_t p = i;  // scan position in the line

    if (!quote && flow == 0) {
      std::size_t q = i;
      while (q < e && t[q] == ' ') ++q;
      const int indent = static_cast<int>(q - i);
      std::size_t r = q;
      while (r < e && is_space(t[r])) ++r;
      const bool blank = r == e, comment = !blank && t[r] == '#';
      bool skip = blank || comment;
      if (block_scalar_parent >= 0) {
        if (blank || indent > block_scalar_parent) skip = true;
        else block_scalar_parent = -1;
      }
      if (!skip) {
        if (r != q) return Problem{{line, indent, 0}, "tab character in indentation (YAML indents with spaces only)"};
        while (!indents.empty() && indents.back() >= indent) indents.pop_back();
        indents.push_back(indent);
        int compact = 0;  // "- - x": one more level per indicator
        p = q;
        while (p < e && (t[p] == '-' || t[p] == '?' || t[p] == ':') && (p + 1 == e || is_space(t[p + 1]))) {
          ++compact, ++p;
          while (p < e && is_space(t[p])) ++p;
        }
        base = static_cast<int>(indents.size()) + compact;
        if (base > limits.max_depth) return Problem{{line, static_cast<int>(q - i), 0}, deep};
      } else {
        p = e;
      }
    }

    char prev_nonspace = 0;  // last non-space character before p on this line (0: none)
    std::size_t last_token = std::string::npos;  // start of the last token outside quotes
    for (; p < e; ++p) {
      const char c = t[p];
      if (quote == '"') {
        if (c == '\\') ++p;
        else if (c == '"') quote = 0, prev_nonspace = c;
        continue;
      }
      if (quote == '\'') {
        if (c == '\'' && p + 1 < e && t[p + 1] == '\'') ++p;
        else if (c == '\'') quote = 0, prev_nonspace = c;
        continue;
      }
      const bool token_start = p == i || is_space(t[p - 1]);
      if (c == '#' && token_start) break;  // comment to the end of the line
      if (!is_space(c) && token_start) last_token = p;
      if ((c == '"' || c == '\'') &&
          (prev_nonspace == 0 || std::string("-?:,[{").find(prev_nonspace) != std::string::npos)) {
        quote = c;
        continue;
      }
      if (c == '[' || c == '{') {
        if (flow > 0 || token_start || std::string("[{,:&!").find(t[p - 1]) != std::string::npos) {
          ++flow;
          if (base + flow > limits.max_depth) return Problem{{line, static_cast<int>(p - i), 0}, deep};
        }
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
      if (!is_space(c)) prev_nonspace = c;
    }

    // A block scalar indicator (| or > with optional -, + or digit) ends the line: its content follows.
    if (!quote && flow == 0 && last_token != std::string::npos && (t[last_token] == '|' || t[last_token] == '>')) {
      std::size_t k = last_token + 1;
      while (k < e && (t[k] == '-' || t[k] == '+' || (t[k] >= '1' && t[k] <= '9'))) ++k;
      while (k < e && is_space(t[k])) ++k;
      if (k == e || t[k] == '#') {
        std::size_t q = i;
        while (q < e && t[q] == ' ') ++q;
        block_scalar_parent = static_cast<int>(q - i);
      }
    }
    if (end >= t.size()) break;
    i = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Problem> prescan(const std::string& text, const Limits& limits) {
  if (text.size() > limits.max_bytes)
    return Problem{{0, 0, 0}, "too large: more than " + std::to_string(limits.max_bytes) + " bytes"};
  if (auto p = check_encoding(text)) return p;
  return check_layout(text, limits);
}

}  // namespace ramp::sim::yaml
