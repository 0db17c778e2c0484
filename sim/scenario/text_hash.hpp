#pragma once
// A short stable fingerprint of a text.

#include <cstdint>
#include <string>

namespace ramp::sim {

/// FNV-1a (64 bits) of `text`.
std::uint64_t fnv1a(const std::string& text);
/// The same as 16 hex digits.
std::string fnv1a_hex(const std::string& text);

}  // namespace ramp::sim
