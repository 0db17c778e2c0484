#pragma once
// Scalars of the YAML 1.2 core schema, strictly: what a plain (unquoted) scalar's text is.
// A quoted scalar is always text; the reader checks that before it asks these.

#include <cstdint>
#include <string>

namespace ramp::sim::format {

enum class Parsed { ok, not_number, non_finite, out_of_range };

/// A decimal number ("1", "-0.5", "2.5e-3", ".5"); ".inf" and ".nan" are non_finite.
Parsed parse_double(const std::string& s, double& out);

/// [-+]?[0-9]+ into a signed 64-bit integer.
Parsed parse_int(const std::string& s, std::int64_t& out);
/// [-+]?[0-9]+ into an unsigned 64-bit integer (a minus sign is out_of_range).
Parsed parse_int(const std::string& s, std::uint64_t& out);

/// true/True/TRUE or false/False/FALSE.
bool parse_bool(const std::string& s, bool& out);

/// The empty value written out: "", "~", "null", "Null", "NULL".
bool is_null_word(const std::string& s);

/// Whether `s` can be written as a plain scalar and read back as the same text: letters,
/// digits, '_', '.', '/', '-' (not first), and not a number, a bool or null.
bool plain_safe(const std::string& s);

}  // namespace ramp::sim::format
