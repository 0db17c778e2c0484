#include "bridge/graph_names.hpp"

#include <algorithm>

namespace ramp::bridge {

std::string frame_of(const std::string& topic) { return topic[0] == '/' ? topic.substr(1) : topic; }

std::string child_frame_of(const std::string& topic) {
  const std::string f = frame_of(topic);
  const std::size_t slash = f.rfind('/');
  return (slash == std::string::npos ? std::string() : f.substr(0, slash + 1)) + "base_footprint";
}

std::string resolve_name(const std::string& name, const std::string& ns, const std::string& node) {
  std::string base = ns;
  if (base.empty() || base[0] != '/') base = "/" + base;
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  const std::string prefix = base == "/" ? "/" : base + "/";
  if (name.empty() || name[0] == '/') return name;
  if (name[0] == '~') {
    const std::string rest = name.size() > 1 && name[1] == '/' ? name.substr(2) : name.substr(1);
    return prefix + node + (rest.empty() ? "" : "/" + rest);
  }
  return prefix + name;
}

std::string ros2_name_problem(const std::string& resolved) {
  if (resolved.size() < 2 || resolved[0] != '/') return "not a fully qualified name";
  if (resolved.back() == '/') return "ends in '/'";
  std::size_t start = 1;
  while (start <= resolved.size()) {
    const std::size_t end = std::min(resolved.find('/', start), resolved.size());
    if (end == start) return "has an empty token ('//')";
    if (resolved[start] >= '0' && resolved[start] <= '9')
      return "token '" + resolved.substr(start, end - start) + "' starts with a digit";
    for (std::size_t i = start; i < end; ++i) {
      const char c = resolved[i];
      if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
        return std::string("has the character '") + c + "' (letters, digits and '_' only)";
    }
    start = end + 1;
  }
  return "";
}

}  // namespace ramp::bridge
