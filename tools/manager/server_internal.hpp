// Inside the Manager's server: the state its route files share. Not for use elsewhere.
#pragma once

#include <httplib.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "engine/core/live_state.hpp"
#include "engine/core/manager_channel.hpp"
#include "tools/manager/manager_server.hpp"

namespace activa::manager {

struct ManagerServer::Impl {
  ServerParts parts;
  ServerOptions options;
  httplib::Server http;
  std::thread thread;
  int port = 0;
  std::atomic<bool> stopping{false};
  std::atomic<int> streams{0};
  std::mutex wake_mutex;  // streams wait on `wake` so that stop() ends them at once
  std::condition_variable wake;

  // The snapshot as JSON, made once per published state however many streams send it.
  std::mutex cache_mutex;
  std::uint64_t cache_version = ~std::uint64_t{0};
  std::shared_ptr<const std::string> cache;
  std::shared_ptr<const std::string> snapshot_text();

  void routes();
  void component_routes();
  void file_routes();
  void movement_routes();
  void joint_routes();
  void sim_routes();
  void game_routes();
  void camera_routes();
  void camera_settings_routes();
  void calibration_routes();
  void stream_routes();
  void debug_routes();
  void web_routes();
  bool authorised(const httplib::Request& req, httplib::Response& res) const;
  // POST routes: httplib answers 400 to a POST without Content-Length (`curl -X POST URL`)
  // before any plain handler runs, so they take the body themselves, and only if one is sent.
  void post(const std::string& pattern, httplib::Server::Handler handler);
};

// Helpers for the routes.
void reply(httplib::Response& res, int status, const nlohmann::json& body);
void fail(httplib::Response& res, int status, const std::string& message);
// The request's JSON body, or a 400 answer and nullopt.
std::optional<nlohmann::json> json_body(const httplib::Request& req, httplib::Response& res, bool allow_empty = false);
// The last published state, or a 503 answer and false.
bool published(const ManagerChannel& channel, LiveState& s, httplib::Response& res);
// A component of the published shape by name, or a 404 answer and -1.
int component_id(const LiveState& s, const std::string& name, httplib::Response& res);
// A string member of a JSON body; `otherwise` if it is absent, empty if it is not a string (every
// caller refuses an empty one with what it expects).
std::string string_member(const nlohmann::json& body, const char* key, std::string otherwise = {});
// A finite number member of a JSON body, or a 400 answer.
std::optional<double> number_member(const nlohmann::json& body, const char* key, httplib::Response& res,
                                    std::optional<double> otherwise = std::nullopt);

}  // namespace activa::manager
