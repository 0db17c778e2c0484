#include "sim/scenario/render.hpp"

#include <cmath>

namespace ramp::sim::format {

std::string render(double v, Style s) { return number_text(v, s); }
std::string render(int v, Style) { return std::to_string(v); }
std::string render(std::uint64_t v, Style) { return std::to_string(v); }
std::string render(bool v, Style) { return v ? "true" : "false"; }
std::string render(const std::string& v, Style s) { return text_value(v, s); }

std::string render(const std::array<double, 2>& v, Style s) { return flow_list({render(v[0], s), render(v[1], s)}); }

std::string render(const Pose& v, Style s) { return flow_list({render(v.x, s), render(v.y, s), render(v.theta, s)}); }

std::string render(const Goal& v, Style s) {
  std::vector<std::string> items{render(v.position.x(), s), render(v.position.y(), s)};
  if (v.has_theta) items.push_back(render(v.theta, s));
  return flow_list(items);
}

std::string render(const TimeOrForever& v, Style s) {
  return std::isinf(v.time) ? text_value("forever", s) : render(v.time, s);
}

std::string render(const std::vector<Vec2>& points, Style s) {
  std::vector<std::string> items;
  for (const Vec2& p : points) items.push_back(flow_list({render(p.x(), s), render(p.y(), s)}));
  return flow_list(items);
}

std::string render(const Polygon& v, Style s) { return render(v.vertices, s); }

std::string key_text(const std::string& key, Style s) { return s == Style::json ? text_value(key, s) : key; }

std::string flow_map(const std::vector<std::pair<std::string, std::string>>& entries, Style) {
  std::string out = "{";
  for (const auto& [k, v] : entries) out += (out.size() > 1 ? ", " : "") + k + ": " + v;
  return out + "}";
}

std::string flow_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (const auto& i : items) out += (out.size() > 1 ? ", " : "") + i;
  return out + "]";
}

}  // namespace ramp::sim::format
