// Params → YAML text (config_writer.hpp): every key of the schema, nested in its sections.
#include "config_writer.hpp"

#include <memory>
#include <string_view>
#include <vector>

#include "config.hpp"
#include "config_keys.hpp"
#include "param_table.hpp"

namespace jumpsim {

namespace {

// A section (children, in the order they first appear in the schema) or a key (value).
struct Node {
  std::string name, value;
  bool leaf = false;
  std::vector<std::unique_ptr<Node>> children;

  Node& child(std::string_view n) {
    for (auto& c : children)
      if (c->name == n) return *c;
    children.push_back(std::make_unique<Node>());
    children.back()->name = std::string(n);
    return *children.back();
  }
};

void emit(const Node& n, int depth, std::string& out) {
  for (const auto& c : n.children) {
    out.append(static_cast<std::size_t>(2 * depth), ' ');
    out += c->name;
    out += ':';
    if (c->leaf) {
      out += ' ';
      out += c->value;
      out += '\n';
    } else {
      out += '\n';
      emit(*c, depth + 1, out);
    }
  }
}

}  // namespace

std::string to_yaml(const Params& p) {
  Node root;
  const WrittenKeys shown = written_keys(p);
  for (const Entry& e : table()) {
    if (!shown.shows(*e.row)) continue;  // the paper's configs keep their text
    const KeySpec& k = e.spec;
    Node* node = &root;
    std::string_view path = k.path;
    for (;;) {
      const auto dot = path.find('.');
      node = &node->child(path.substr(0, dot));
      if (dot == std::string_view::npos) break;
      path.remove_prefix(dot + 1);
    }
    node->leaf = true;
    // Choice values are bare words (bilateral, rodas5p), numbers plain decimal: no quoting needed.
    node->value = get_value(p, k.path);
  }
  std::string out;
  emit(root, 0, out);
  return out;
}

}  // namespace jumpsim
