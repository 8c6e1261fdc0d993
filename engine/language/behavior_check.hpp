// Checking a set of behaviour files together: each file parsed and compiled against the
// registered components and the other files, then what only the whole set shows (duplicate
// names, activation cycles across files, unreachable states). Used by `activa check`, by the
// initial load and by every hot reload, so all three agree.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/language/behavior_def.hpp"
#include "engine/language/catalogue.hpp"
#include "engine/files/diagnostic.hpp"
#include "engine/language/internal/fsm_program.hpp"

namespace activa {

struct SourceFile {
  std::string path;
  std::string text;
};

// One file read and parsed: schema and structural diagnostics. Depends on nothing but its
// text, so a reload reuses it for every file whose text did not change.
struct ParsedFile {
  std::string path;
  std::size_t hash = 0;  // of the text
  BehaviorDef def;
  Diagnostics diagnostics;
  bool schema_errors = false;  // the schema found errors (it also checks expression lengths)
};
ParsedFile parse_file(const SourceFile& file, bool schema = true);

struct CheckedSet {
  std::vector<BehaviorDef> defs;                       // one per file, in input order
  std::vector<std::shared_ptr<FsmProgram>> programs;  // one per file; all null if any error
  Diagnostics diagnostics;                             // sorted
  bool ok() const { return !has_errors(diagnostics); }
};

// `schema` validates each file against schemas/behavior.schema.json first (see schema_check).
// `base` holds the C++ components the files may use (by default every registered one).
CheckedSet check_behaviors(const std::vector<SourceFile>& files, const Catalogue& base, bool schema = true);
inline CheckedSet check_behaviors(const std::vector<SourceFile>& files) {
  return check_behaviors(files, Catalogue::registered());
}
// Programs compiled by earlier checks, by path. A file is compiled again only if its text or
// what its compile looked up in the catalogue (the interfaces of the components it names and
// can see) changed, so a reload recompiles only the files an edit touched, and those that
// depend on them.
struct CompileCache {
  struct Entry {
    std::size_t text_hash = 0;
    std::size_t dependencies_hash = 0;
    std::shared_ptr<FsmProgram> program;
  };
  std::map<std::string, Entry> by_path;
  std::size_t compiled = 0, reused = 0;  // by the last check, for tests and statistics
};

// The set checks and compilation over files parsed already; with a cache, unchanged files
// keep their compiled programs (the same objects).
CheckedSet check_parsed(const std::vector<const ParsedFile*>& files, const Catalogue& base,
                        CompileCache* cache = nullptr, const LuaSandbox::Limits& limits = {});

// Files given as paths or folders (every *.yaml inside), read from disk.
// A behaviour's unit tests (NAME.test.yaml, run by `activa test`): beside the behaviours, never one of them.
bool is_behavior_test_file(const std::string& path);
std::vector<SourceFile> read_behavior_files(const std::vector<std::string>& paths, Diagnostics& diags);

}  // namespace activa
