// Behaviour files over the network: list, read, write (checked; only a clean file is saved and
// applied), versions and revert.
#include "tools/manager/behavior_store.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

namespace {

void answer(Response& res, const WriteResult& r, std::uint64_t generation) {
  int status = 200;
  switch (r.status) {
    case WriteResult::Status::Saved: status = 200; break;
    case WriteResult::Status::Rejected: status = 422; break;
    case WriteResult::Status::BadName: status = 400; break;
    case WriteResult::Status::NoVersion: status = 404; break;
    case WriteResult::Status::Clean: status = 200; break;
  }
  json j = {{"status", to_string(r.status)},
            {"saved", r.saved},
            {"staged", r.staged},
            {"diagnostics", diagnostics_json(r.diagnostics)},
            {"text", to_text(r.diagnostics)},
            // The loop has applied the files once behaviors_generation (in GET /api/v1/behaviors
            // and the snapshot) is above this.
            {"generation", generation}};
  if (!r.message.empty()) j["error"] = r.message;
  reply(res, status, j);
}

}  // namespace

void ManagerServer::Impl::file_routes() {
  auto store = [this](Response& res) -> BehaviorStore* {
    if (!parts.behaviors) fail(res, 404, "this process serves no behaviour files");
    return parts.behaviors;
  };
  auto generation = [this] { return parts.behaviors_generation ? parts.behaviors_generation() : 0; };

  http.Get("/api/v1/behaviors", [store, generation](const Request&, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    json files = json::array();
    for (const auto& f : b->list()) files.push_back({{"name", f.name}, {"bytes", f.bytes}, {"versions", f.versions}});
    reply(res, 200, {{"folder", b->folder().string()}, {"files", files}, {"generation", generation()}});
  });
  http.Get(R"(/api/v1/behaviors/([^/]+)/versions)", [store](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    std::string why;
    if (!b->resolve(req.matches[1], why)) return fail(res, 400, why);
    reply(res, 200, {{"name", std::string(req.matches[1])}, {"versions", b->versions(req.matches[1])}});
  });
  http.Get(R"(/api/v1/behaviors/([^/]+))", [store](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    std::string why;
    if (!b->resolve(req.matches[1], why)) return fail(res, 400, why);
    const auto text = b->read(req.matches[1], why);
    if (!text) return fail(res, 404, why);
    res.set_content(*text, "text/yaml; charset=utf-8");
  });
  http.Put(R"(/api/v1/behaviors/([^/]+))", [store, generation](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    const std::uint64_t g = generation();
    answer(res, b->write({{req.matches[1], req.body}}), g);
  });
  // Several files checked as one set and saved together (`activa push` of a folder).
  post("/api/v1/behaviors", [store, generation](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    const auto body = json_body(req, res);
    if (!body) return;
    const auto files = body->find("files");
    if (files == body->end() || !files->is_array() || files->empty())
      return fail(res, 400, "expected {\"files\": [{\"name\": \"x.yaml\", \"text\": \"...\"}, ...]}");
    std::vector<FileUpload> up;
    for (const auto& f : *files) {
      if (!f.is_object() || !f.contains("name") || !f.contains("text") || !f["name"].is_string() || !f["text"].is_string())
        return fail(res, 400, "each file is {\"name\": \"x.yaml\", \"text\": \"...\"}");
      up.push_back({f["name"].get<std::string>(), f["text"].get<std::string>()});
    }
    const std::uint64_t g = generation();
    answer(res, b->write(up), g);
  });
  // The check of a write, saving nothing (the editor's diagnostics as a person types).
  post(R"(/api/v1/behaviors/([^/]+)/check)", [store, generation](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    answer(res, b->check({{req.matches[1], req.body}}), generation());
  });
  post(R"(/api/v1/behaviors/([^/]+)/revert)", [store, generation](const Request& req, Response& res) {
    BehaviorStore* b = store(res);
    if (!b) return;
    const std::uint64_t g = generation();
    answer(res, b->revert(req.matches[1]), g);
  });
}

}  // namespace activa::manager
