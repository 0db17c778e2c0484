#include "app/batch_spec.hpp"

#include <cerrno>
#include <cstdlib>
#include <limits>

namespace ramp::app {

namespace {

/// A whole number without sign, spaces or trailing text.
bool parse_whole(const std::string& s, std::uint64_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0') return false;
  out = v;
  return true;
}

}  // namespace

bool parse_seed_range(const std::string& text, SeedRange& range, std::string& why) {
  const auto dash = text.find('-');
  std::uint64_t a = 0, b = 0;
  if (dash == std::string::npos || !parse_whole(text.substr(0, dash), a) || !parse_whole(text.substr(dash + 1), b)) {
    why = "'" + text + "' is not a seed range A-B of whole numbers, e.g. 1-100";
    return false;
  }
  if (a > b) {
    why = "'" + text + "': the first seed is after the last";
    return false;
  }
  if (b - a >= 10'000'000) {
    why = "'" + text + "': more than 10,000,000 seeds";
    return false;
  }
  range = {a, b};
  return true;
}

bool parse_shard(const std::string& text, Shard& shard, std::string& why) {
  const auto slash = text.find('/');
  std::uint64_t i = 0, n = 0;
  if (slash == std::string::npos || !parse_whole(text.substr(0, slash), i) || !parse_whole(text.substr(slash + 1), n) ||
      n > 1'000'000) {
    why = "'" + text + "' is not I/N with whole numbers, e.g. 3/8";
    return false;
  }
  if (n < 1 || i < 1 || i > n) {
    why = "'" + text + "': need 1 <= I <= N";
    return false;
  }
  shard = {static_cast<int>(i), static_cast<int>(n)};
  return true;
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t total, const Shard& shard) {
  const auto cut = [&](std::size_t k) { return static_cast<std::size_t>(
                                            static_cast<unsigned long long>(total) * k / shard.count); };
  return {cut(static_cast<std::size_t>(shard.index - 1)), cut(static_cast<std::size_t>(shard.index))};
}

Json BatchSpec::definition() const {
  Json d;
  d["scenarios"] = Json::array();
  for (const auto& s : scenarios) d["scenarios"].push_back({{"name", s.name()}, {"content_hash", s.content_hash}});
  d["modes"] = modes;
  d["seeds"] = {{"first", seeds.first}, {"last", seeds.last}};
  d["sets"] = sets;
  return d;
}

std::string batch_id(const Json& definition) { return fnv1a_hex(definition.dump()); }

std::vector<RunSpec> run_list(const BatchSpec& spec) {
  std::vector<RunSpec> runs;
  runs.reserve(spec.scenarios.size() * spec.modes.size() * spec.seeds.size());
  for (std::size_t s = 0; s < spec.scenarios.size(); ++s)
    for (std::size_t m = 0; m < spec.modes.size(); ++m)
      for (std::uint64_t seed = spec.seeds.first;; ++seed) {
        runs.push_back({s, m, seed});
        if (seed == spec.seeds.last) break;
      }
  return runs;
}

}  // namespace ramp::app
