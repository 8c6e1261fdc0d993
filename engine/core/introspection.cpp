#include "engine/core/introspection.hpp"

#include <cstdio>
#include <sstream>

namespace activa {

namespace {

void tree(std::ostringstream& o, const Snapshot& s, int id, int depth, std::vector<int>& path) {
  for (int p : path)
    if (p == id) return;  // shared children appear under each holder; cycles do not loop
  const ComponentSnapshot& c = s.components[static_cast<std::size_t>(id)];
  o << std::string(static_cast<std::size_t>(depth) * 2, ' ') << c.name;
  char buf[48];
  std::snprintf(buf, sizeof buf, " @%gHz", c.rate_hz);
  o << buf;
  if (c.holders > 1) o << " (held by " << c.holders << ")";
  bool first = true;
  for (const auto& in : c.inputs) {
    o << (first ? " [" : ", ") << in.spec->name << "=" << in.spec->format(in.value);
    first = false;
  }
  if (!first) o << "]";
  first = true;
  for (const auto& out : c.outputs) {
    o << (first ? " -> {" : ", ") << out.spec->name << "=" << out.spec->format(out.value);
    first = false;
  }
  if (!first) o << "}";
  o << "\n";
  path.push_back(id);
  for (const auto& l : c.children) tree(o, s, l.child, depth + 1, path);
  path.pop_back();
}

}  // namespace

std::string to_text(const Snapshot& s) {
  std::ostringstream o;
  char buf[160];
  std::snprintf(buf, sizeof buf, "t=%.3fs cycle=%llu cycle_overruns=%llu\n", nanos_to_seconds(s.time),
                static_cast<unsigned long long>(s.cycle), static_cast<unsigned long long>(s.cycle_overruns));
  o << buf;
  std::vector<int> path;
  for (int r : s.root) tree(o, s, r, 0, path);
  if (!s.manager.empty()) o << "held by the manager:\n";
  for (int r : s.manager) tree(o, s, r, 1, path);
  o << "component            active  runs      mean_us   max_us   overruns late  rate_hz\n";
  for (const auto& c : s.components) {
    std::snprintf(buf, sizeof buf, "%-20.*s %-7s %-9llu %-9.2f %-8.2f %-8llu %-5llu %.1f\n",
                  static_cast<int>(c.name.size()), c.name.data(), c.active ? "yes" : "no",
                  static_cast<unsigned long long>(c.stats.runs), c.stats.mean() / 1e3,
                  static_cast<double>(c.stats.max) / 1e3, static_cast<unsigned long long>(c.stats.overruns),
                  static_cast<unsigned long long>(c.stats.late), c.stats.effective_hz());
    o << buf;
  }
  return o.str();
}

std::string to_dot(const Snapshot& s) {
  std::ostringstream o;
  o << "digraph activation {\n  rankdir=TB;\n  root [shape=point];\n";
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    if (!c.active) continue;
    o << "  c" << i << " [shape=box,label=\"" << c.name << "\\n" << c.rate_hz << " Hz\"];\n";
  }
  for (int r : s.root) o << "  root -> c" << r << ";\n";
  for (std::size_t i = 0; i < s.components.size(); ++i)
    for (const auto& l : s.components[i].children)
      o << "  c" << i << " -> c" << l.child << (l.role == Role::Provider ? " [style=dashed,label=reads]" : "")
        << ";\n";
  o << "}\n";
  return o.str();
}

}  // namespace activa
