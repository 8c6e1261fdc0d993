#include "tools/manager/manager_server.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "tools/manager/debugger.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/server_internal.hpp"

namespace activa::manager {

using nlohmann::json;

void reply(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(json_text(body), "application/json");
}

void fail(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, {{"error", message}, {"status", status}});
}

std::optional<json> json_body(const httplib::Request& req, httplib::Response& res, bool allow_empty) {
  if (req.body.empty()) {
    if (allow_empty) return json::object();
    fail(res, 400, "expected a JSON body");
    return std::nullopt;
  }
  try {
    json j = json::parse(req.body);
    if (!j.is_object()) {
      fail(res, 400, "expected a JSON object");
      return std::nullopt;
    }
    return j;
  } catch (const json::parse_error& e) {
    fail(res, 400, std::string("malformed JSON: ") + e.what());
    return std::nullopt;
  }
}

bool published(const ManagerChannel& channel, LiveState& s, httplib::Response& res) {
  channel.read(s);
  if (s.shape) return true;
  fail(res, 503, "the engine has not run a cycle yet");
  return false;
}

int component_id(const LiveState& s, const std::string& name, httplib::Response& res) {
  const int id = s.shape->find(name);
  if (id < 0) fail(res, 404, "no component named '" + name + "'");
  return id;
}

std::string string_member(const json& body, const char* key, std::string otherwise) {
  const auto it = body.find(key);
  if (it == body.end()) return otherwise;
  return it->is_string() ? it->get<std::string>() : std::string();
}

std::optional<double> number_member(const json& body, const char* key, httplib::Response& res, std::optional<double> otherwise) {
  const auto it = body.find(key);
  if (it == body.end()) {
    if (otherwise) return otherwise;
    fail(res, 400, std::string("expected \"") + key + "\": a number");
    return std::nullopt;
  }
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    fail(res, 400, std::string("\"") + key + "\" must be a finite number, got " + it->dump());
    return std::nullopt;
  }
  return it->get<double>();
}

std::shared_ptr<const std::string> ManagerServer::Impl::snapshot_text() {
  const std::uint64_t v = parts.channel->published();
  std::lock_guard<std::mutex> lock(cache_mutex);
  if (v != cache_version || !cache) {
    LiveState s;
    parts.channel->read(s);
    json j = s.shape ? components_json(s, false) : json::object();
    if (parts.behaviors_generation) j["behaviors_generation"] = parts.behaviors_generation();
    if (parts.debugger) j["debug"] = debug_json(parts.debugger->status());
    cache = std::make_shared<const std::string>(json_text(j));
    cache_version = v;
  }
  return cache;
}

namespace {

std::string given_token(const httplib::Request& req) {
  const std::string auth = req.get_header_value("Authorization");
  if (auth.rfind("Bearer ", 0) == 0) return auth.substr(7);
  // Browsers cannot set headers on an EventSource or an <img>: the token may come in the query.
  return req.get_param_value("token");
}

// errno of binding the address, 0 if it is free (checked before httplib binds, which reports
// only failure, so that a port in use can be said plainly).
int bind_error(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* res = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &res) != 0 || !res) return EADDRNOTAVAIL;
  int err = 0;
  const int fd = ::socket(res->ai_family, res->ai_socktype, res->ai_protocol);
  if (fd < 0) {
    err = errno;
  } else {
    const int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, res->ai_addr, res->ai_addrlen) != 0) err = errno;
    ::close(fd);
  }
  freeaddrinfo(res);
  return err;
}

}  // namespace

std::string ServerOptions::default_web_root() {
#ifdef ACTIVA_MANAGER_WEB_DIR
  return ACTIVA_MANAGER_WEB_DIR;
#else
  return {};
#endif
}

namespace {
// The host part of a Host header: "127.0.0.1:7070" -> "127.0.0.1", "[::1]:7070" -> "::1".
std::string host_name(const std::string& host) {
  if (!host.empty() && host.front() == '[') return host.substr(1, host.find(']') - 1);
  return host.substr(0, host.rfind(':') == std::string::npos ? host.size() : host.rfind(':'));
}
}  // namespace

bool ManagerServer::Impl::authorised(const httplib::Request& req, httplib::Response& res) const {
  // Listening on loopback, only loopback names may be asked for: a page whose domain was made to
  // resolve to 127.0.0.1 (DNS rebinding) would send its own name.
  if (options.listen.loopback()) {
    const std::string h = host_name(req.get_header_value("Host"));
    if (h != "127.0.0.1" && h != "localhost" && h != "::1") {
      fail(res, 403, "this server answers to 127.0.0.1 and localhost only, not '" + h + "'");
      return false;
    }
  }
  // The web pages are public files (tools/manager/web); everything they do goes through the API,
  // which needs the token.
  if (req.path.rfind("/api/", 0) != 0 && req.path != "/api" && (req.method == "GET" || req.method == "HEAD")) return true;
  // No CORS: a page from another site may not drive the robot, whatever it knows. Same-origin
  // requests (the Manager's own pages) send no Origin or the server's own.
  if (req.has_header("Origin")) {
    const std::string origin = req.get_header_value("Origin");
    if (origin != "http://" + req.get_header_value("Host")) {
      fail(res, 403, "requests from other origins are refused (" + origin + ")");
      return false;
    }
  }
  if (!tokens_equal(given_token(req), options.token)) {
    res.set_header("WWW-Authenticate", "Bearer");
    fail(res, 401, "a valid token is needed: Authorization: Bearer TOKEN (printed at start), or ?token=TOKEN");
    return false;
  }
  return true;
}

void ManagerServer::Impl::post(const std::string& pattern, httplib::Server::Handler handler) {
  http.Post(pattern, [this, handler = std::move(handler)](const httplib::Request& req, httplib::Response& res,
                                                          const httplib::ContentReader& read) {
    httplib::Request with_body = req;  // `matches` still points into req.path, which outlives the call
    if (req.has_header("Content-Length") || req.has_header("Transfer-Encoding")) {
      // An over-long body is read to its end (up to 4 times the limit) and dropped before the
      // 413: a client still sending when the socket closed would see a reset, not the answer.
      const std::uint64_t length = req.get_header_value<std::uint64_t>("Content-Length");
      const bool too_long = length > options.max_body;
      std::uint64_t got = 0;
      bool over = false;
      const bool read_all = read([&](const char* data, std::size_t n) {
        got += n;
        if (!too_long) with_body.body.append(data, n);
        over = got > options.max_body;
        return !over || (too_long && got <= 4 * static_cast<std::uint64_t>(options.max_body));
      });
      if (too_long || over) return fail(res, 413, "the body is over the limit");
      if (!read_all) return fail(res, 400, "the body could not be read");
    }
    handler(with_body, res);
  });
}

ManagerServer::ManagerServer(ServerParts parts, ServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->parts = std::move(parts);
  impl_->options = std::move(options);
}

ManagerServer::~ManagerServer() { stop(); }

bool ManagerServer::start(std::string& error, std::string& note) {
  Impl& m = *impl_;
  if (!m.parts.channel) {
    error = "manager: no engine to serve";
    return false;
  }
  if (m.options.token.empty()) m.options.token = random_token();
  auto& http = m.http;
  const int threads = m.options.max_streams + m.options.workers;
  http.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  http.set_socket_options([](socket_t fd) {
    // SO_REUSEADDR only: a restart may take the port from a closing socket, but two servers
    // never share one (SO_REUSEPORT would let them).
    const int yes = 1;
    setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  http.set_read_timeout(m.options.read_timeout_ms / 1000, (m.options.read_timeout_ms % 1000) * 1000);
  http.set_write_timeout(m.options.write_timeout_ms / 1000, (m.options.write_timeout_ms % 1000) * 1000);
  http.set_keep_alive_timeout(m.options.keep_alive_s);
  http.set_keep_alive_max_count(100);
  http.set_payload_max_length(m.options.max_body);
  http.set_tcp_nodelay(true);
  http.set_pre_routing_handler([&m](const httplib::Request& req, httplib::Response& res) {
    return m.authorised(req, res) ? httplib::Server::HandlerResponse::Unhandled : httplib::Server::HandlerResponse::Handled;
  });
  http.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;  // a route said why already
    if (res.status == 413)
      fail(res, 413, "the body is over the limit");
    else if (res.status == 404)
      fail(res, 404, "no such endpoint: " + req.method + " " + req.path + " (see GET /api/v1)");
    else
      fail(res, res.status, "request refused");
    return httplib::Server::HandlerResponse::Handled;
  }));
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      if (ep) std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    fail(res, 500, what);
  });
  m.routes();

  const ListenAddress& a = m.options.listen;
  const int want = a.port;
  if (want != 0) {
    if (const int err = bind_error(a.host, want); err == EADDRINUSE) {
      note = "manager: port " + std::to_string(want) + " on " + a.host + " is in use; taking a free one";
    } else if (err != 0) {
      error = "manager: cannot listen on " + a.host + ":" + std::to_string(want) + ": " + std::strerror(err);
      return false;
    } else if (http.bind_to_port(a.host, want)) {
      m.port = want;
    } else {
      note = "manager: cannot listen on " + a.host + ":" + std::to_string(want) + "; taking a free port";
    }
  }
  if (m.port == 0) {
    m.port = http.bind_to_any_port(a.host);
    if (m.port <= 0) {
      error = "manager: cannot listen on " + a.host + ": " + std::strerror(errno);
      m.port = 0;
      return false;
    }
  }
  if (!a.loopback())
    note += std::string(note.empty() ? "" : "\n") + "manager: listening on " + a.host +
            ", not only loopback: anyone who can reach it with the token controls the robot";
  m.thread = std::thread([&m] { m.http.listen_after_bind(); });
  return true;
}

void ManagerServer::stop() {
  Impl& m = *impl_;
  if (!m.thread.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(m.wake_mutex);
    m.stopping = true;
  }
  m.wake.notify_all();
  // httplib's stop() does nothing before its accept loop runs: let it start first.
  for (int i = 0; i < 5000 && !m.http.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  m.http.stop();
  m.thread.join();
}

int ManagerServer::port() const { return impl_->port; }

std::string ManagerServer::url() const {
  const std::string& h = impl_->options.listen.host;
  const std::string host = h.find(':') != std::string::npos ? "[" + h + "]" : h;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

std::string ManagerServer::url_with_token() const { return url() + "?token=" + impl_->options.token; }

const std::string& ManagerServer::token() const { return impl_->options.token; }

}  // namespace activa::manager
