#include "sim/scenario/value_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "sim/scenario/scalar.hpp"

namespace ramp::sim::format {

std::string number_text(double v, Style style) {
  if (!std::isfinite(v)) return style == Style::json ? "null" : std::isnan(v) ? ".nan" : v > 0 ? ".inf" : "-.inf";
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string text_value(const std::string& s, Style style) {
  if (style == Style::yaml && plain_safe(s)) return s;
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7F) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace ramp::sim::format
