// The live stream (Server-Sent Events): the snapshot at a rate the client chooses (default
// 10 Hz, at most 30) and every event as it is published (transitions, diagnostics, reloads,
// goals, falls), each with its sim and wall time. Event ids let a reconnecting EventSource
// resume (Last-Event-ID) without losing any that are still kept.
#include <chrono>

#include "tools/manager/debugger.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;
using httplib::Request;
using httplib::Response;

void ManagerServer::Impl::stream_routes() {
  http.Get("/api/v1/stream", [this](const Request& req, Response& res) {
    double hz = 10;
    if (req.has_param("rate")) {
      try {
        hz = std::stod(req.get_param_value("rate"));
      } catch (const std::exception&) {
        hz = -1;
      }
      if (!(hz > 0 && hz <= 30)) return fail(res, 400, "rate must be in (0, 30] Hz");
    }
    std::uint64_t since = parts.channel->last_event();  // from now on, unless resuming
    const std::string resume = req.has_header("Last-Event-ID") ? req.get_header_value("Last-Event-ID") : req.get_param_value("since");
    if (!resume.empty()) {
      try {
        since = std::stoull(resume);
      } catch (const std::exception&) {
        return fail(res, 400, "since / Last-Event-ID must be an event number");
      }
    }
    if (streams.fetch_add(1) >= options.max_streams) {
      streams.fetch_sub(1);
      return fail(res, 503, "too many live streams (" + std::to_string(options.max_streams) + "); close one and retry");
    }
    res.set_header("Cache-Control", "no-store");
    struct Cursor {
      std::uint64_t last_event;
      std::chrono::steady_clock::time_point next;
      std::vector<ManagerEvent> events;
    };
    auto cur = std::make_shared<Cursor>(Cursor{since, std::chrono::steady_clock::now(), {}});
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / hz));
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, cur, period](std::size_t, httplib::DataSink& sink) {
          {
            std::unique_lock<std::mutex> lock(wake_mutex);
            wake.wait_until(lock, cur->next, [this] { return stopping.load(); });
          }
          if (stopping) return false;
          cur->next += period;
          if (cur->next < std::chrono::steady_clock::now()) cur->next = std::chrono::steady_clock::now() + period;  // fell behind: no burst
          std::string out;
          parts.channel->events_since(cur->last_event, cur->events);
          for (const auto& e : cur->events) {
            out += "id: " + std::to_string(e.seq) + "\nevent: event\ndata: " + json_text(event_json(e)) + "\n\n";
            cur->last_event = e.seq;
          }
          out += "event: snapshot\ndata: ";
          out += *snapshot_text();
          out += "\n\n";
          if (!sink.write(out.data(), out.size())) return false;  // the client is gone: the stream ends
          if (parts.debugger) parts.debugger->heard(steady_now_ns());  // a page is there
          return true;
        },
        [this](bool) { streams.fetch_sub(1); });
  });
}

}  // namespace activa::manager
