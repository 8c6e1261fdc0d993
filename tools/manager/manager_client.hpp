// The laptop's side of the Manager: `activa push` (check locally, upload, print the robot's
// answer) and `activa status` (the activation tree and statistics as text).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace activa::manager {

struct Target {
  std::string host;
  int port = 0;
  std::string token;
};
// "http://HOST:PORT[/...][?token=T]"; the token from the URL unless `token` is given.
std::optional<Target> parse_target(const std::string& url, const std::string& token, std::string& error);
// What the command line gives: the token from --token, else --token-file, else the URL's
// ?token=, else the environment's ACTIVA_MANAGER_TOKEN.
std::optional<Target> command_line_target(const std::string& url, const std::string& token, const std::string& token_file,
                                          std::string& error);

struct Answer {
  int status = 0;  // 0: no answer (`error` says why)
  std::string body;
  std::string error;
  nlohmann::json json() const;  // the body as JSON, or null
};

class ManagerClient {
 public:
  explicit ManagerClient(Target target, int timeout_ms = 10000);
  Answer get(const std::string& path) const;
  Answer post(const std::string& path, const std::string& body, const std::string& type = "application/json") const;
  Answer put(const std::string& path, const std::string& body, const std::string& type = "application/json") const;
  Answer del(const std::string& path) const;

 private:
  Target target_;
  int timeout_ms_;
};

// `activa push`: every *.yaml of the folders and the files given, checked locally with their
// folders' other files, then uploaded as one set. Returns the exit code: 0 if the robot saved
// them all, 1 if anything was rejected (here or there), 2 if the robot could not be reached.
int push(const std::vector<std::string>& paths, const Target& target, std::ostream& out, std::ostream& err);

// `activa status`: GET /api/v1/components as text.
std::string status_text(const nlohmann::json& components);

}  // namespace activa::manager
