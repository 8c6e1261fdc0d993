// `activa schema [--behaviors DIR...] [--base FILE] [--out FILE]`: the behaviour schema with what
// this engine knows -- the registered components and the behaviour files' own, with their
// inputs (types, ranges, enum choices, docs), and each file's states -- so an editor with
// yaml-language-server completes component names, modulation inputs, initial: and to: states
// and flags an unknown one as you type. The checker stays the authority: a Lua expression is
// accepted wherever a value is (it is checked when the file is).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/language/behavior_check.hpp"
#include "engine/language/behavior_def.hpp"
#include "engine/language/catalogue.hpp"
#include "tools/command.hpp"

namespace {

using nlohmann::json;

struct SchemaArgs {
  std::vector<std::string> behaviors{"behaviors"};
  std::string base = "schemas/behavior.schema.json";
  std::string out;  // empty: stdout
};

std::string describe(const activa::PortSpec& p) {
  std::string d = p.doc.empty() ? p.name : p.doc;
  if (p.type == activa::PortType::Number) d += " [" + p.format(p.min) + ", " + p.format(p.max) + "]";
  return d + " (or a Lua expression)";
}

// A modulation of one input: a constant of its type (completed by editors) or Lua.
json input_schema(const activa::PortSpec& p) {
  json constant;
  switch (p.type) {
    case activa::PortType::Number: constant = {{"type", "number"}, {"minimum", p.min}, {"maximum", p.max}}; break;
    case activa::PortType::Bool: constant = {{"type", "boolean"}}; break;
    case activa::PortType::Enum: constant = {{"type", "string"}, {"enum", p.choices}}; break;
  }
  // Lua is text: a number or a boolean of the wrong kind or range is flagged.
  const json lua = {{"type", "string"}, {"pattern", "\\S"}, {"maxLength", 4096}};
  return {{"description", describe(p)}, {"anyOf", json::array({constant, lua})}};
}

json component_schema(const activa::ComponentInfo& c) {
  json props = json::object();
  for (const auto& in : c.inputs) props[in.name] = input_schema(in);
  for (const char* k : {"$rate_hz", "$restart", "$role"}) props[k] = true;  // validated by activation
  std::string outs;
  for (const auto& o : c.outputs) outs += (outs.empty() ? "" : ", ") + o.name;
  return {{"description", c.name + (c.behavior ? " (a behaviour)" : "") + "; outputs: " + (outs.empty() ? "none" : outs)},
          {"type", json::array({"object", "null"})},
          {"allOf", json::array({{{"$ref", "#/definitions/activation"}}})},
          {"properties", props},
          {"additionalProperties", false}};
}

// Within a file declaring `component`, initial: and every to: name one of its states.
json states_of(const activa::BehaviorDef& def) {
  json names = json::array();
  for (const auto& s : def.states) names.push_back(s.name);
  const json to = {{"type", "string"}, {"enum", names}};
  const json transitions = {{"type", json::array({"array", "null"})},
                            {"items", {{"type", "object"}, {"properties", {{"to", to}}}}}};
  return {{"if", {{"type", "object"}, {"properties", {{"component", {{"const", def.component}}}}}, {"required", {"component"}}}},
          {"then",
           {{"type", "object"},
            {"properties",
             {{"initial", to},
              {"any", transitions},
              {"states", {{"type", "object"},
                          {"additionalProperties", {{"type", json::array({"object", "null"})},
                                                    {"properties", {{"transitions", transitions}}}}}}}}}}}};
}

int run(const SchemaArgs& a) {
  std::ifstream in(a.base);
  if (!in) {
    std::cerr << a.base << ": error: cannot read the base schema\n";
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  json schema = json::parse(text.str(), nullptr, false);
  if (schema.is_discarded() || !schema.contains("definitions") || !schema["definitions"].contains("state")) {
    std::cerr << a.base << ": error: not the behaviour schema\n";
    return 1;
  }
  activa::Diagnostics d;
  const std::vector<activa::SourceFile> files = activa::read_behavior_files(a.behaviors, d);
  std::vector<activa::BehaviorDef> defs;
  defs.reserve(files.size());
  for (const auto& f : files) defs.push_back(activa::parse_behavior(f.text, f.path, d));
  if (!d.empty()) std::cerr << activa::to_text(d);  // a broken file still gives the others
  activa::Catalogue cat = activa::Catalogue::registered();
  for (const auto& def : defs)
    if (!def.component.empty()) cat.add_behavior(def);

  json& defs_json = schema["definitions"];
  json known = json::object();
  for (const auto& [name, info] : cat.all()) {
    defs_json["component_" + name] = component_schema(info);
    known[name] = {{"$ref", "#/definitions/component_" + name}};
  }
  defs_json["activate_known"] = {
      {"description", "The activation set of this state: a component this engine knows -> its modulations."},
      {"type", json::array({"object", "null"})},
      {"properties", known},
      {"additionalProperties", false}};
  defs_json["state"]["properties"]["activate"] = {{"$ref", "#/definitions/activate_known"}};
  json per_file = json::array();
  for (const auto& def : defs)
    if (!def.component.empty() && !def.states.empty()) per_file.push_back(states_of(def));
  if (!per_file.empty()) schema["allOf"] = per_file;
  schema["title"] = "activa behaviour, with this engine's components and states";
  const std::string out = schema.dump(1) + "\n";
  if (a.out.empty()) {
    std::cout << out;
    return 0;
  }
  std::ofstream o(a.out, std::ios::trunc);
  o << out;
  if (!o) {
    std::cerr << a.out << ": error: cannot write the schema\n";
    return 1;
  }
  std::fprintf(stderr, "wrote %s: %zu components, %zu behaviour files\n", a.out.c_str(), cat.all().size(), defs.size());
  return 0;
}

const activa::tools::CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("schema", "Write the behaviour schema with this engine's components and the files' states (for editors)");
  auto a = std::make_shared<SchemaArgs>();
  sub->add_option("--behaviors", a->behaviors, "behaviour folders or files whose components and states it knows")->capture_default_str();
  sub->add_option("--base", a->base, "the format's schema to extend")->capture_default_str();
  sub->add_option("--out", a->out, "where to write it (default: standard output)");
  sub->callback([a] { activa::tools::exit_code() = run(*a); });
});

}  // namespace
