#include "engine/language/behavior_check.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "engine/language/catalogue.hpp"
#include "engine/language/internal/schema_check.hpp"

namespace activa {

namespace fs = std::filesystem;

namespace {

void check_names(const std::vector<BehaviorDef>& defs, const Catalogue& base, Diagnostics& d) {
  std::map<std::string, const BehaviorDef*> seen;
  for (const auto& b : defs) {
    if (b.component.empty()) continue;
    if (base.find(b.component))
      d.push_back(error_at(b.component_mark, "component '" + b.component + "' is already a C++ component"));
    if (auto it = seen.find(b.component); it != seen.end())
      d.push_back(error_at(b.component_mark, "component '" + b.component + "' is also defined in " + it->second->file));
    else
      seen[b.component] = &b;
  }
}

// A activates B activates A, across files: the tree would never end.
void check_cycles(const std::vector<BehaviorDef>& defs, Diagnostics& d) {
  std::map<std::string, const BehaviorDef*> by_name;
  for (const auto& b : defs) by_name.emplace(b.component, &b);
  std::map<std::string, int> colour;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::set<std::string> reported;
  std::function<void(const BehaviorDef&)> visit = [&](const BehaviorDef& b) {
    colour[b.component] = 1;
    path.push_back(b.component);
    for (const auto& s : b.states)
      for (const auto& a : s.activate) {
        auto it = by_name.find(a.component);
        if (it == by_name.end() || a.component == b.component) continue;
        if (colour[a.component] == 1) {
          std::string cycle;
          bool on = false;
          for (const auto& n : path) {
            on = on || n == a.component;
            if (on) cycle += n + " -> ";
          }
          cycle += a.component;
          if (reported.insert(b.file + a.component).second)
            d.push_back(error_at(a.mark, "activation cycle: " + cycle));
        } else if (colour[a.component] == 0) {
          visit(*it->second);
        }
      }
    path.pop_back();
    colour[b.component] = 2;
  };
  for (const auto& b : defs)
    if (colour[b.component] == 0) visit(b);
}

void check_reachable(const BehaviorDef& b, Diagnostics& d) {
  std::map<std::string, int> index;  // not BehaviorDef::state_index per transition: quadratic
  for (std::size_t i = 0; i < b.states.size(); ++i) index.emplace(b.states[i].name, static_cast<int>(i));
  auto state_index = [&](const std::string& n) {
    auto it = index.find(n);
    return it == index.end() ? -1 : it->second;
  };
  const int init = state_index(b.initial);
  if (init < 0) return;
  std::set<int> seen{init};
  std::vector<int> todo{init};
  for (const auto& t : b.any)
    if (const int i = state_index(t.to); i >= 0 && seen.insert(i).second) todo.push_back(i);
  while (!todo.empty()) {
    const int s = todo.back();
    todo.pop_back();
    for (const auto& t : b.states[static_cast<std::size_t>(s)].transitions)
      if (const int i = state_index(t.to); i >= 0 && seen.insert(i).second) todo.push_back(i);
  }
  for (std::size_t i = 0; i < b.states.size(); ++i)
    if (!seen.count(static_cast<int>(i)))
      d.push_back(warning_at(b.states[i].mark, "state '" + b.states[i].name + "' is unreachable from '" + b.initial + "'"));
}

}  // namespace

ParsedFile parse_file(const SourceFile& f, bool schema) {
  ParsedFile out;
  out.path = f.path;
  out.hash = std::hash<std::string>{}(f.text);
  Diagnostics& d = out.diagnostics;
  // The door and the YAML layer first: size, encoding, syntax, limits, duplicate keys.
  Result<YAML::Node> doc = parse_yaml(f.text, f.path);
  d = std::move(doc.diagnostics);
  if (!doc.value) {
    out.def.file = f.path;
    return out;
  }
  const std::size_t yaml_count = d.size();
  if (schema) validate_behavior_schema(*doc.value, f.text, f.path, d);
  const std::size_t schema_end = d.size();
  out.schema_errors = std::any_of(d.begin() + static_cast<long>(yaml_count), d.end(), [](const Diagnostic& x) { return x.is_error(); });
  // The parser reports some structural problems the schema found, in its own words: keep the
  // schema's.
  Diagnostics parse_diags;
  out.def = parse_behavior(*doc.value, f.text, f.path, parse_diags);
  replace_key_findings(d, 0, parse_diags);
  for (auto& pd : parse_diags) {
    const bool dup = std::any_of(d.begin() + static_cast<long>(yaml_count), d.begin() + static_cast<long>(schema_end),
                                 [&](const Diagnostic& x) { return x.where.line == pd.where.line; });
    if (!dup) d.push_back(std::move(pd));
  }
  return out;
}

namespace {

// What a compile could have seen of a component: its ports and the children it may activate.
void add_interface(std::string& s, const ComponentInfo* c) {
  if (!c) {
    s += "-\n";
    return;
  }
  auto ports = [&s](const std::vector<PortSpec>& ps) {
    for (const auto& p : ps) {
      s += p.name + ' ' + std::string(p.type_name()) + ' ' + std::to_string(p.min) + ' ' + std::to_string(p.max) + ' ' +
           std::to_string(p.def);
      for (const auto& c : p.choices) s += ' ' + c;
      s += ';';
    }
    s += '|';
  };
  ports(c->inputs);
  ports(c->outputs);
  for (const auto& k : c->children) s += k + ',';
  s += '\n';
}

std::size_t dependencies_hash(const std::set<std::string>& names, const Catalogue& cat) {
  std::string s;
  for (const auto& n : names) {
    s += n + '=';
    add_interface(s, cat.find(n));
  }
  return std::hash<std::string>{}(s);
}

std::shared_ptr<FsmProgram> compile_cached(const ParsedFile& f, const BehaviorDef& b, const Catalogue& cat,
                                           Diagnostics& d, CompileCache* cache, const LuaSandbox::Limits& limits) {
  if (cache) {
    auto it = cache->by_path.find(f.path);
    if (it != cache->by_path.end() && it->second.text_hash == f.hash &&
        it->second.dependencies_hash == dependencies_hash(it->second.program->looked_up, cat)) {
      ++cache->reused;
      return it->second.program;
    }
  }
  // Empty and too long expressions are the schema's findings when it found errors in the file:
  // the compiler refuses them without saying so again.
  auto p = compile_behavior(b, cat, d, limits, f.schema_errors);
  if (cache) {
    ++cache->compiled;
    if (p)
      cache->by_path[f.path] = {f.hash, dependencies_hash(p->looked_up, cat), p};
    else
      cache->by_path.erase(f.path);
  }
  return p;
}

}  // namespace

CheckedSet check_parsed(const std::vector<const ParsedFile*>& files, const Catalogue& base, CompileCache* cache,
                        const LuaSandbox::Limits& limits) {
  CheckedSet out;
  Diagnostics& d = out.diagnostics;
  for (const ParsedFile* f : files) {
    out.defs.push_back(f->def);
    d.insert(d.end(), f->diagnostics.begin(), f->diagnostics.end());
  }
  check_names(out.defs, base, d);
  check_cycles(out.defs, d);
  Catalogue cat = base;
  for (const auto& b : out.defs)
    if (!b.component.empty()) cat.add_behavior(b);
  bool compiled = true;
  if (cache) cache->compiled = cache->reused = 0;
  for (std::size_t i = 0; i < out.defs.size(); ++i) {
    const BehaviorDef& b = out.defs[i];
    if (!has_errors(files[i]->diagnostics)) check_reachable(b, d);  // of a well-formed file only
    auto p = b.component.empty() ? nullptr : compile_cached(*files[i], b, cat, d, cache, limits);
    compiled = compiled && p;
    out.programs.push_back(std::move(p));
  }
  if (cache)  // files gone from the set
    for (auto it = cache->by_path.begin(); it != cache->by_path.end();)
      it = std::any_of(files.begin(), files.end(), [&](const ParsedFile* f) { return f->path == it->first; })
               ? std::next(it)
               : cache->by_path.erase(it);
  sort_diagnostics(d);
  if (!compiled || has_errors(d)) out.programs.assign(out.programs.size(), nullptr);
  return out;
}

CheckedSet check_behaviors(const std::vector<SourceFile>& files, const Catalogue& base, bool schema) {
  std::vector<ParsedFile> parsed;
  for (const auto& f : files) parsed.push_back(parse_file(f, schema));
  std::vector<const ParsedFile*> ptrs;
  for (const auto& p : parsed) ptrs.push_back(&p);
  return check_parsed(ptrs, base);
}

bool is_behavior_test_file(const std::string& path) {
  const std::string suffix = ".test.yaml";
  return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<SourceFile> read_behavior_files(const std::vector<std::string>& paths, Diagnostics& diags) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p, ec))
        if (e.is_regular_file() && e.path().extension() == ".yaml" && e.path().filename().string()[0] != '.' &&
            !is_behavior_test_file(e.path().string()))  // its unit tests sit beside a behaviour
          in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.push_back(p);
    }
  }
  std::vector<SourceFile> out;
  for (const auto& f : files) {
    auto text = read_user_file(f, "cannot read the file");
    if (!text) {
      diags.insert(diags.end(), text.diagnostics.begin(), text.diagnostics.end());
      continue;
    }
    out.push_back({f, std::move(*text.value)});
  }
  return out;
}

}  // namespace activa
