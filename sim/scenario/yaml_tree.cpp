#include "sim/scenario/yaml_tree.hpp"

#include <exception>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

namespace ramp::sim::yaml {

const Node* Node::find(const std::string& key) const {
  const int i = index_of(key);
  return i < 0 ? nullptr : &items[static_cast<std::size_t>(i)];
}

Node* Node::find(const std::string& key) {
  const int i = index_of(key);
  return i < 0 ? nullptr : &items[static_cast<std::size_t>(i)];
}

int Node::index_of(const std::string& key) const {
  if (kind != Kind::map) return -1;
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return static_cast<int>(i);
  return -1;
}

const char* kind_name(Node::Kind k) {
  switch (k) {
    case Node::Kind::null: return "null";
    case Node::Kind::scalar: return "scalar";
    case Node::Kind::seq: return "list";
    case Node::Kind::map: return "map";
  }
  return "?";
}

void relocate(Node& n, int source, int column_offset) {
  const auto fix = [&](Mark& m) {
    if (m.line == 0) m.column += column_offset;
    m.source = source;
  };
  fix(n.mark);
  for (auto& m : n.key_marks) fix(m);
  for (auto& c : n.items) relocate(c, source, column_offset);
}

namespace {

/// Thrown from the event handler to stop parsing at a limit.
struct Stop {
  Problem problem;
};

/// Builds a Node tree from yaml-cpp's events, without recursion, within the limits.
class Builder : public YAML::EventHandler {
 public:
  Builder(const Limits& limits, int source, std::vector<Problem>& problems)
      : limits_(limits), source_(source), problems_(problems) {}

  std::optional<Node> root;

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ > 1) throw Stop{{mark(m), "more than one YAML document (---) in one scenario"}};
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    Node n;
    n.mark = mark(m);
    count(n.mark, 1, 0);
    attach(std::move(n), anchor);
  }

  void OnAlias(const YAML::Mark& m, YAML::anchor_t anchor) override {
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end()) throw Stop{{mark(m), "alias to an unknown anchor"}};
    count(mark(m), it->second.nodes, it->second.bytes);
    Node copy = it->second.node;
    remark(copy, mark(m));  // messages about the copy point at the alias
    attach(std::move(copy), 0);
  }

  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Node n;
    n.kind = Node::Kind::scalar;
    n.mark = mark(m);
    n.value = value;
    n.quoted = tag == "!";
    check_tag(n.mark, tag);
    count(n.mark, 1, value.size());
    attach(std::move(n), anchor);
  }

  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Node::Kind::seq, m, tag, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Node::Kind::map, m, tag, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    Node node;
    YAML::anchor_t anchor{0};
    bool expect_key{true};  // maps: the next node is a key
    bool skip_value{false};  // maps: drop the next value (its key was refused)
    std::string key;
    Mark key_mark;
    std::unordered_map<std::string, int> lines;  // maps: key -> 0-based line of its first use
  };
  struct Anchored {
    Node node;
    std::size_t nodes{0}, bytes{0};
  };

  Mark mark(const YAML::Mark& m) const {
    if (m.is_null()) return {0, 0, source_};
    return {m.line, m.column, source_};
  }

  void count(const Mark& at, std::size_t nodes, std::size_t bytes) {
    nodes_ += nodes;
    bytes_ += bytes;
    if (nodes_ > limits_.max_nodes)
      throw Stop{{at, "too many YAML nodes (more than " + std::to_string(limits_.max_nodes) +
                          " after expanding aliases)"}};
    if (bytes_ > limits_.max_expanded_bytes)
      throw Stop{{at, "too much text after expanding aliases (more than " +
                          std::to_string(limits_.max_expanded_bytes) + " bytes)"}};
  }

  void check_tag(const Mark& at, const std::string& tag) {
    if (tag.empty() || tag == "?" || tag == "!") return;
    problems_.push_back({at, "YAML tags such as '" + tag + "' are not supported"});
  }

  void open(Node::Kind kind, const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor) {
    Frame f;
    f.node.kind = kind;
    f.node.mark = mark(m);
    f.anchor = anchor;
    check_tag(f.node.mark, tag);
    count(f.node.mark, 1, 0);
    if (static_cast<int>(stack_.size()) + 1 > limits_.max_depth)
      throw Stop{{f.node.mark, "nesting deeper than " + std::to_string(limits_.max_depth) + " levels"}};
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.node.kind == Node::Kind::map && !f.expect_key) {
      // A key without a value cannot happen with yaml-cpp (it reports null); keep the tree sane.
      f.node.keys.push_back(f.key);
      f.node.key_marks.push_back(f.key_mark);
      f.node.items.emplace_back();
    }
    attach(std::move(f.node), f.anchor);
  }

  void attach(Node n, YAML::anchor_t anchor) {
    if (anchor != 0) {
      Anchored a;
      a.node = n;
      measure(a.node, a.nodes, a.bytes);
      anchors_[anchor] = std::move(a);
    }
    if (stack_.empty()) {
      root = std::move(n);
      return;
    }
    Frame& f = stack_.back();
    if (f.node.kind == Node::Kind::seq) {
      f.node.items.push_back(std::move(n));
      return;
    }
    if (f.expect_key) {
      f.expect_key = false;
      f.skip_value = false;
      if (n.kind != Node::Kind::scalar) {
        problems_.push_back({n.mark, std::string("a map key must be a plain name, not a ") + kind_name(n.kind)});
        f.skip_value = true;
        return;
      }
      f.key = n.value;
      f.key_mark = n.mark;
      const auto first = f.lines.find(f.key);
      if (first != f.lines.end()) {
        problems_.push_back({n.mark, "duplicate key '" + f.key + "' (first at line " +
                                         std::to_string(first->second + 1) + ")"});
        f.skip_value = true;
      } else {
        f.lines.emplace(f.key, n.mark.line);
      }
      return;
    }
    f.expect_key = true;
    if (f.skip_value) return;
    f.node.keys.push_back(std::move(f.key));
    f.node.key_marks.push_back(f.key_mark);
    f.node.items.push_back(std::move(n));
  }

  static void measure(const Node& n, std::size_t& nodes, std::size_t& bytes) {
    nodes += 1 + n.keys.size();
    bytes += n.value.size();
    for (const auto& k : n.keys) bytes += k.size();
    for (const auto& c : n.items) measure(c, nodes, bytes);
  }

  static void remark(Node& n, const Mark& m) {
    n.mark = m;
    for (auto& k : n.key_marks) k = m;
    for (auto& c : n.items) remark(c, m);
  }

  const Limits& limits_;
  int source_;
  std::vector<Problem>& problems_;
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, Anchored> anchors_;
  std::size_t nodes_{0}, bytes_{0};
  int documents_{0};
};

}  // namespace

ParseResult parse(const std::string& text, const Limits& limits, int source) {
  ParseResult out;
  if (auto p = prescan(text, limits)) {
    p->mark.source = source;
    out.problems.push_back(*p);
    return out;
  }
  Builder builder(limits, source, out.problems);
  bool stopped = true;  // the parser did not finish: no usable tree
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
    stopped = false;
  } catch (const Stop& s) {
    out.problems.push_back(s.problem);
  } catch (const YAML::Exception& e) {
    Mark m{0, 0, source};
    if (!e.mark.is_null()) m = {e.mark.line, e.mark.column, source};
    out.problems.push_back({m, "YAML syntax error: " + e.msg});
  } catch (const std::exception& e) {
    out.problems.push_back({{0, 0, source}, std::string("cannot parse: ") + e.what()});
  }
  // Duplicate keys, tags and non-scalar keys are reported but leave a usable tree.
  if (!stopped) out.root = std::move(builder.root);
  return out;
}

}  // namespace ramp::sim::yaml
