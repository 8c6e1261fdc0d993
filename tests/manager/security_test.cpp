// The Manager's security, one case a test: the token (missing, wrong, in the query; compared
// in constant time), the body limit, file names confined to the behaviours folder, no CORS for
// other origins, idle and slow connections timed out without starving the server, the listen
// address (loopback by default, a port in use replaced).
#include "tests/manager/fixture.hpp"
#include "tools/manager/access.hpp"
// After Eigen (in the fixture): <resolv.h>, which these bring in, defines `_res`, a name Eigen uses.
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>

namespace activa::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Whatever a refused request might have done did not happen: no command was queued.
void expect_nothing_changed(ManagedSim& m, std::uint64_t last_command) {
  m.cycle();
  EXPECT_EQ(m.last_command(), last_command);
  EXPECT_FALSE(m.engine.manager_holds(*m.engine.find("Turn")));
}

TEST(ManagerSecurity, NoTokenIs401AndChangesNothing) {
  ManagedSim m;
  m.cycle();
  const std::uint64_t cmd = m.last_command();
  httplib::Client c("127.0.0.1", m.session->port());
  const auto r = c.Post("/api/v1/components/Turn/activate", "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(r->get_header_value("WWW-Authenticate"), "Bearer");
  EXPECT_EQ(c.Get("/api/v1/components")->status, 401);
  expect_nothing_changed(m, cmd);
}

TEST(ManagerSecurity, AWrongTokenIs401AndChangesNothing) {
  ManagedSim m;
  m.cycle();
  const std::uint64_t cmd = m.last_command();
  for (const std::string t : {"test-token-0123456789abcdeX", "test-token-0123456789abcde", "test-token-0123456789abcdef0", ""}) {
    const manager::Answer a = m.client(t).post("/api/v1/components/Turn/activate", "");
    EXPECT_EQ(a.status, 401) << "'" << t << "'";
  }
  const manager::Answer a = manager::ManagerClient(m.target("x")).put("/api/v1/behaviors/player.yaml", "junk", "text/yaml");
  EXPECT_EQ(a.status, 401);
  EXPECT_NE(m.read_behavior("player.yaml"), "junk");
  expect_nothing_changed(m, cmd);
}

TEST(ManagerSecurity, TheTokenMayComeInTheQuery) {
  ManagedSim m;
  httplib::Client c("127.0.0.1", m.session->port());
  EXPECT_EQ(c.Get((std::string("/api/v1/components?token=") + kToken).c_str())->status, 200);
  EXPECT_EQ(c.Get("/api/v1/components?token=nope")->status, 401);
}

TEST(ManagerSecurity, TokensAreComparedWholly) {
  EXPECT_TRUE(manager::tokens_equal("abcdef0123456789", "abcdef0123456789"));
  EXPECT_FALSE(manager::tokens_equal("abcdef012345678", "abcdef0123456789"));   // a prefix
  EXPECT_FALSE(manager::tokens_equal("abcdef01234567890", "abcdef0123456789"));  // longer
  EXPECT_FALSE(manager::tokens_equal("bbcdef0123456789", "abcdef0123456789"));   // first byte
  EXPECT_FALSE(manager::tokens_equal("", ""));                                   // no token is no access
  const std::string t = manager::random_token();
  EXPECT_EQ(t.size(), 32u);
  EXPECT_NE(t, manager::random_token());
}

TEST(ManagerSecurity, ATokenFile) {
  TempDir d;
  const auto good = manager::read_token_file(d.write("t", "  0123456789abcdefXYZ \n"));
  ASSERT_TRUE(good.ok()) << good.message();
  EXPECT_EQ(*good, "0123456789abcdefXYZ");
  const std::string short_file = d.write("short", "abc\n");
  const auto short_token = manager::read_token_file(short_file);
  EXPECT_FALSE(short_token);
  EXPECT_EQ(short_token.message(), short_file + ":1:1: error: the manager token must be at least 16 characters\n");
  const auto missing = manager::read_token_file(d.file("missing"));
  EXPECT_FALSE(missing);
  EXPECT_EQ(missing.message(), d.file("missing") + ": error: cannot read the manager token\n");
}

TEST(ManagerSecurity, ABodyOverOneMebibyteIs413AndChangesNothing) {
  ManagedSim m;
  m.cycle();
  const std::string before = m.read_behavior("player.yaml");
  const std::string big = before + "\n#" + std::string(1 << 20, 'x') + "\n";
  const manager::Answer a = m.client().put("/api/v1/behaviors/player.yaml", big, "text/yaml");
  EXPECT_EQ(a.status, 413);
  EXPECT_EQ(m.read_behavior("player.yaml"), before);
  const manager::Answer b = m.client().post("/api/v1/behaviors", json{{"files", {{{"name", "player.yaml"}, {"text", big}}}}}.dump());
  EXPECT_EQ(b.status, 413);
  EXPECT_EQ(m.read_behavior("player.yaml"), before);
  // Just under the limit is read (and checked: a comment changes nothing).
  const std::string fits = before + "\n#" + std::string((1 << 20) - before.size() - 8, 'x') + "\n";
  EXPECT_EQ(m.client().put("/api/v1/behaviors/player.yaml", fits, "text/yaml").status, 200);
}

TEST(ManagerSecurity, FileNamesStayInTheBehavioursFolder) {
  ManagedSim m;
  const std::string outside = m.dir.write("outside.yaml", "component: X\n");
  const std::string good = m.read_behavior("face_ball.yaml");
  httplib::Client c("127.0.0.1", m.session->port());
  c.set_bearer_token_auth(kToken);
  for (const std::string name : {"..%2Foutside.yaml", "%2E%2E%2Foutside.yaml", "..", ".hidden.yaml", "x.txt",
                                 "a%2Fb.yaml", "%2Fetc%2Fpasswd", "face_ball.yaml%00.txt"}) {
    const auto r = c.Put(("/api/v1/behaviors/" + name).c_str(), good, "text/yaml");
    ASSERT_TRUE(r) << name;
    EXPECT_TRUE(r->status == 400 || r->status == 404) << name << ": " << r->status << " " << r->body;
    const auto g = c.Get(("/api/v1/behaviors/" + name).c_str());
    EXPECT_TRUE(g->status == 400 || g->status == 404) << name;
  }
  EXPECT_EQ(m.read_behavior("../outside.yaml"), "component: X\n");
  for (const auto& e : fs::directory_iterator(m.behaviors)) EXPECT_NE(e.path().extension(), ".txt") << e.path();
}

TEST(ManagerSecurity, ALinkLeadingOutIsRefused) {
  ManagedSim m;
  const std::string outside = m.dir.write("secret.yaml", "component: Secret\n");
  fs::create_symlink(outside, m.behaviors + "/leak.yaml");
  const manager::Answer r = m.client().get("/api/v1/behaviors/leak.yaml");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(r.body.find("Secret"), std::string::npos);
  const manager::Answer w = m.client().put("/api/v1/behaviors/leak.yaml", m.read_behavior("face_ball.yaml"), "text/yaml");
  EXPECT_EQ(w.status, 400);
  std::ifstream in(outside);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "component: Secret\n");
  const nlohmann::json list = m.get("/api/v1/behaviors");
  for (const auto& f : list["files"]) EXPECT_NE(f["name"], "leak.yaml");
}

TEST(ManagerSecurity, OtherOriginsAreRefusedAndNoCorsIsOffered) {
  ManagedSim m;
  m.cycle();
  const std::uint64_t cmd = m.last_command();
  httplib::Client c("127.0.0.1", m.session->port());
  const httplib::Headers evil = {{"Authorization", std::string("Bearer ") + kToken}, {"Origin", "http://evil.example"}};
  const auto r = c.Post("/api/v1/components/Turn/activate", evil, "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_FALSE(r->has_header("Access-Control-Allow-Origin"));
  const auto pre = c.Options("/api/v1/components/Turn/activate", evil);
  ASSERT_TRUE(pre);
  EXPECT_FALSE(pre->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(pre->has_header("Access-Control-Allow-Methods"));
  // The Manager's own pages (same origin) are served.
  const std::string self = "http://127.0.0.1:" + std::to_string(m.session->port());
  const auto ok = c.Get("/api/v1/components", {{"Authorization", std::string("Bearer ") + kToken}, {"Origin", self}});
  EXPECT_EQ(ok->status, 200);
  EXPECT_FALSE(ok->has_header("Access-Control-Allow-Origin"));
  expect_nothing_changed(m, cmd);
}

TEST(ManagerSecurity, AnotherHostNameIsRefused) {
  ManagedSim m;
  m.cycle();
  const std::uint64_t cmd = m.last_command();
  httplib::Client c("127.0.0.1", m.session->port());
  // A page whose domain was made to resolve to 127.0.0.1 (DNS rebinding) sends its own name.
  const httplib::Headers rebound = {{"Authorization", std::string("Bearer ") + kToken}, {"Host", "evil.example:7070"}};
  const auto r = c.Post("/api/v1/components/Turn/activate", rebound, "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  const httplib::Headers local = {{"Authorization", std::string("Bearer ") + kToken}, {"Host", "localhost:1"}};
  EXPECT_EQ(c.Get("/api/v1", local)->status, 200);
  expect_nothing_changed(m, cmd);
}

// A raw TCP connection to the server.
int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  timeval tv{10, 0};  // a bound on the test, never reached when the server times out as it should
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

// Blocks until the server closes the connection (read gives 0) or the 10 s bound passes.
bool closed_by_server(int fd) {
  char buf[512];
  for (;;) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n == 0) return true;
    if (n < 0) return false;  // the bound passed
  }
}

manager::ServerOptions short_timeouts() {
  manager::ServerOptions o;
  o.read_timeout_ms = 300;
  o.keep_alive_s = 1;
  o.workers = 4;
  o.max_streams = 2;
  return o;
}

TEST(ManagerSecurity, IdleConnectionsTimeOutAndDoNotStarveTheServer) {
  ManagedSim m({.seed = 7, .simulator = true, .server = short_timeouts()});
  // As many silent connections as the server has threads: each is dropped after its time-out,
  // so a real request coming behind them is served, never stuck behind them for good.
  std::vector<int> idle;
  for (int i = 0; i < 6; ++i) idle.push_back(connect_to(m.session->port()));
  const manager::Answer a = m.client().get("/api/v1");
  EXPECT_EQ(a.status, 200);
  for (int fd : idle) {
    EXPECT_TRUE(closed_by_server(fd)) << "an idle connection is closed by the server";
    ::close(fd);
  }
}

TEST(ManagerSecurity, ASlowRequestTimesOut) {
  ManagedSim m({.seed = 7, .simulator = true, .server = short_timeouts()});
  const int fd = connect_to(m.session->port());
  const std::string part = "GET /api/v1 HTTP/1.1\r\nHost: x\r\n";  // and then nothing more
  ASSERT_EQ(::send(fd, part.data(), part.size(), 0), static_cast<ssize_t>(part.size()));
  EXPECT_TRUE(closed_by_server(fd));
  ::close(fd);
  EXPECT_EQ(m.client().get("/api/v1").status, 200);
}

TEST(ManagerSecurity, LoopbackByDefault) {
  manager::ListenAddress a;
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 7070);
  EXPECT_TRUE(a.loopback());
  std::string error;
  const auto any = manager::parse_listen_address("0.0.0.0:8080", error);
  ASSERT_TRUE(any);
  EXPECT_FALSE(any->loopback());
  EXPECT_EQ(any->port, 8080);
  EXPECT_TRUE(manager::parse_listen_address("off", error)->off);
  EXPECT_EQ(manager::parse_listen_address("9000", error)->host, "127.0.0.1");
  EXPECT_EQ(manager::parse_listen_address("127.0.0.1:0", error)->port, 0);
  EXPECT_FALSE(manager::parse_listen_address("127.0.0.1:http", error));
  EXPECT_FALSE(manager::parse_listen_address("127.0.0.1:70000", error));
}

TEST(ManagerSecurity, APortInUseIsSaidAndAFreeOneTaken) {
  ManagedSim first;
  ManagerChannel channel;
  manager::ServerOptions o;
  o.listen.port = first.session->port();  // taken
  manager::ServerParts parts;
  parts.channel = &channel;
  manager::ManagerServer second(parts, o);
  std::string error, note;
  ASSERT_TRUE(second.start(error, note)) << error;
  EXPECT_NE(note.find("in use"), std::string::npos) << note;
  EXPECT_NE(second.port(), first.session->port());
  EXPECT_GT(second.port(), 0);
  second.stop();
}

}  // namespace
}  // namespace activa::test
