// The behaviour folder as the Manager serves it: list, read, and write files checked first.
// A write is checked as `activa check` would check the folder with the new text in it; only a
// clean set is saved (each file to a temporary file, then renamed over the old one, inside the
// folder) and then staged through the library's hot-reload path, which the control loop swaps
// in at its next cycle boundary with the running states kept. The text each write replaced is
// kept in the folder's .versions/ so that a revert is one call. Names are confined to the
// folder: a plain "name.yaml", no path, no "..", no link leading out.
#pragma once

#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/catalogue.hpp"

namespace activa::manager {

struct BehaviorFileInfo {
  std::string name;
  std::uintmax_t bytes = 0;
  int versions = 0;  // previous versions kept
};

struct FileUpload {
  std::string name;
  std::string text;
};

struct WriteResult {
  enum class Status { Saved, Rejected, BadName, NoVersion, Clean };
  Status status = Status::Rejected;
  std::string message;        // BadName, NoVersion: why
  Diagnostics diagnostics;    // file names relative to the folder
  std::vector<std::string> saved;
  bool staged = false;        // the reload was staged for the control loop
};

class BehaviorStore {
 public:
  // `reload` stages the folder's files for the loop (BehaviorLibrary::reload) and returns its
  // diagnostics; `check` checks them with some texts in place (BehaviorLibrary::check_with:
  // the reload's own rules and caches); without it, a write is checked as `activa check` would,
  // against `catalogue`, the engine's C++ components.
  using Check = std::function<Diagnostics(const std::vector<SourceFile>&)>;
  BehaviorStore(std::string folder, Catalogue catalogue, std::function<Diagnostics()> reload, Check check = {});

  const std::filesystem::path& folder() const { return folder_; }
  // A name inside the folder, or nullopt and why not.
  std::optional<std::filesystem::path> resolve(const std::string& name, std::string& why) const;

  std::vector<BehaviorFileInfo> list() const;
  std::optional<std::string> read(const std::string& name, std::string& why) const;
  WriteResult write(const std::vector<FileUpload>& files);
  // The same check as a write, saving nothing: status Clean or Rejected (the editor's
  // diagnostics as a person types).
  WriteResult check(const std::vector<FileUpload>& files) const;
  // Puts back the text the last write of `name` replaced (then forgets it), checked like a write.
  WriteResult revert(const std::string& name);
  std::vector<std::string> versions(const std::string& name) const;  // oldest first

  static constexpr int kVersionsKept = 20;

 private:
  WriteResult save(const std::vector<FileUpload>& files, bool keep_versions);
  // Checks the folder with `files` in it; false (with r's status and diagnostics) if not clean.
  bool checked(const std::vector<FileUpload>& files, std::vector<std::filesystem::path>& paths, WriteResult& r) const;
  std::filesystem::path versions_dir() const { return folder_ / ".versions"; }
  std::vector<std::filesystem::path> version_files(const std::string& name) const;
  void in_folder(Diagnostic& d) const;  // a file of the folder named as the client names it

  std::filesystem::path folder_;
  Catalogue catalogue_;
  std::function<Diagnostics()> reload_;
  Check check_;
  mutable std::mutex mutex_;  // one write at a time
};

const char* to_string(WriteResult::Status s);

}  // namespace activa::manager
