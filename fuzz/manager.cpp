// Fuzz target: requests to the Manager, as a laptop on the network would send them, to a robot
// that plays. One process holds the forward player in the simulator under the simulated
// GameController (root Game) with its Manager on a loopback port, made once; every input is a
// sequence of up to eight requests, each one sent by a real HTTP client with the token and
// followed by control-loop cycles, so that what a request queued is applied to the engine too:
//
//   METHOD TARGET          e.g. "PUT /api/v1/components/Turn/inputs/speed"
//   body...                the rest, up to a line "%%" that starts the next request
//
// Whatever the requests are (paths, bodies, behaviour and movement files, forced transitions,
// breakpoints, pauses), the server must answer and the loop must go on. State carries over from
// input to input as it does on a robot; each input starts resumed, without breakpoints. The
// stream (a response that never ends) is left to the Manager's tests.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "engine/core/engine.hpp"
#include "fuzz/fuzz_input.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/motion_library.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/engine_host.hpp"
#include "tools/runner/game_session.hpp"
// After Eigen (in the headers above): <resolv.h>, which httplib brings in, defines `_res`, a name
// Eigen uses.
#include <httplib.h>

namespace {

using namespace activa;
namespace fs = std::filesystem;

constexpr const char* kToken = "fuzz-token-0123456789abcdef";

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "fuzz_manager: %s\n", why.c_str());
  std::abort();
}

// The robot, made once per process and never destroyed (the server's threads run until exit).
struct Robot {
  fs::path dir;
  std::unique_ptr<primitives::MotionLibrary> motions;
  std::unique_ptr<platform::sim::Simulator> sim;
  std::unique_ptr<tools::GameSession> game;
  tools::EngineHost host{EngineOptions{100.0}};
  manager::ManagerSession* session = nullptr;
  std::unique_ptr<httplib::Client> client;
  const bool verbose = std::getenv("ACTIVA_FUZZ_VERBOSE") != nullptr;  // each request's answer, for writing seeds

  Robot() {
    // Its own copies of behaviors/ and motions/: the requests write them.
    std::string tmpl = (fs::temp_directory_path() / "activa-fuzz-manager-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) die("no temporary folder");
    dir = tmpl;
    fs::copy(ACTIVA_SOURCE_DIR "/behaviors", dir / "behaviors", fs::copy_options::recursive);
    fs::copy(ACTIVA_SOURCE_DIR "/motions", dir / "motions", fs::copy_options::recursive);
    motions = std::make_unique<primitives::MotionLibrary>((dir / "motions").string());
    Engine& engine = host.engine();
    engine.provide(motions.get());
    if (has_errors(host.load_behaviors({(dir / "behaviors").string()}))) die("the shipped behaviours do not load");
    auto made = platform::sim::Simulator::from_scenario(platform::random_start(7, 600));
    if (!made.ok()) die(made.message());
    sim = std::move(*made.value);
    host.attach(sim->robot());
    gamecontroller::LinkConfig player;
    player.team_number = 5;
    player.player_number = 2;
    auto opened = tools::GameSession::open(tools::GameMode::Sim, player);
    if (!opened.ok()) die(opened.message());
    game = std::move(*opened.value);
    game->attach(engine);
    host.start(*engine.find("Game"), 0);
    manager::ManagerOptions m;
    m.listen.port = 0;
    m.token = kToken;
    m.server.frame_wait_ms = 0;  // a camera request answers with what it has: the loop waits on this thread
    m.server.web_root = "";
    std::string error, note;
    session = host.serve_manager(m, sim.get(), "sim", error, note);
    if (!session) die(error);
    client = std::make_unique<httplib::Client>("127.0.0.1", session->port());
    client->set_bearer_token_auth(kToken);
    client->set_read_timeout(5, 0);  // a request that takes longer is a finding: send() aborts
  }

  // One cycle of the control loop as activa sim runs it.
  void cycle() {
    if (!session->may_step()) {
      session->boundary();
      return;
    }
    game->before_cycle(*sim, nullptr);
    host.cycle(seconds_to_nanos(sim->time()));
    sim->step(0.01);
  }

  void send(std::string_view method, const std::string& target, const std::string& body) {
    const char* type = target.find(".yaml") != std::string::npos ? "text/yaml" : "application/json";
    httplib::Result r = method == "POST"     ? client->Post(target, body, type)
                        : method == "PUT"    ? client->Put(target, body, type)
                        : method == "DELETE" ? client->Delete(target, body, type)
                                             : client->Get(target);
    // No answer within the time-out is a finding (a connection per request, so a closed idle one
    // cannot be mistaken for it); a target httplib refuses to send never reached the server. A 500 is an exception that escaped a route: a finding too.
    if (!r && r.error() == httplib::Error::Read) die("no answer to " + std::string(method) + " " + target);
    if (r && r->status == 500) die(std::string(method) + " " + target + ": " + r->body);
    if (verbose) std::fprintf(stderr, "%.*s %s: %d\n", static_cast<int>(method.size()), method.data(), target.c_str(), r ? r->status : -1);
    for (int i = 0; i < 3; ++i) cycle();
  }
};

Robot& robot() {
  static Robot* r = new Robot();  // never destroyed, see above
  return *r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Robot& r = robot();
  r.send("DELETE", "/api/v1/breakpoints", "");
  r.send("POST", "/api/v1/sim/resume", "");
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  for (int n = 0; n < 8 && !rest.empty(); ++n) {
    std::size_t end = rest.find("\n%%\n");
    std::string_view request = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 4);
    const std::size_t eol = request.find('\n');
    const std::string_view line = request.substr(0, eol);
    const std::string body(eol == std::string_view::npos ? std::string_view() : request.substr(eol + 1));
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos) continue;
    const std::string_view method = line.substr(0, space);
    std::string target(line.substr(space + 1));
    if (target.empty() || target[0] != '/' || target.find("/stream") != std::string::npos) continue;
    r.send(method, target, body);
  }
  return 0;
}
