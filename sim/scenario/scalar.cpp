#include "sim/scenario/scalar.hpp"

#include <charconv>
#include <cmath>
#include <type_traits>

namespace ramp::sim::format {
namespace {

bool digits(const std::string& s, std::size_t& i) {
  const std::size_t b = i;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i > b;
}

template <class Int>
Parsed parse_integer(const std::string& s, Int& out) {
  std::size_t k = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (!digits(s, k) || k != s.size()) return Parsed::not_number;
  if (s[0] == '-' && std::is_unsigned_v<Int>) return Parsed::out_of_range;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  return r.ec == std::errc() ? Parsed::ok : Parsed::not_number;
}

}  // namespace

Parsed parse_double(const std::string& s, double& out) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  const std::string body = s.substr(i);
  if (body == ".inf" || body == ".Inf" || body == ".INF") return Parsed::non_finite;
  if (i == 0 && (s == ".nan" || s == ".NaN" || s == ".NAN")) return Parsed::non_finite;
  std::size_t k = i;
  const bool int_part = digits(s, k);
  bool frac_part = false;
  if (k < s.size() && s[k] == '.') {
    ++k;
    frac_part = digits(s, k);
  }
  if (!int_part && !frac_part) return Parsed::not_number;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    ++k;
    if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    if (!digits(s, k)) return Parsed::not_number;
  }
  if (k != s.size()) return Parsed::not_number;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return Parsed::not_number;
  return std::isfinite(out) ? Parsed::ok : Parsed::non_finite;
}

Parsed parse_int(const std::string& s, std::int64_t& out) { return parse_integer(s, out); }
Parsed parse_int(const std::string& s, std::uint64_t& out) { return parse_integer(s, out); }

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "TRUE") return out = true, true;
  if (s == "false" || s == "False" || s == "FALSE") return out = false, true;
  return false;
}

bool is_null_word(const std::string& s) { return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL"; }

bool plain_safe(const std::string& s) {
  if (s.empty() || s[0] == '-' || s[0] == '.') return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
          c == '/' || c == '-'))
      return false;
  double d = 0.0;
  bool b = false;
  return parse_double(s, d) == Parsed::not_number && !parse_bool(s, b) && !is_null_word(s);
}

}  // namespace ramp::sim::format
