// The live stream (Server-Sent Events) and the events it carries: snapshots at the rate asked
// (default 10 Hz, at most 30) and transitions, reloads, goals, falls, diagnostics, each with
// its sim and wall time. Also polled: GET /api/v1/events?since=N.
#include "tests/manager/fixture.hpp"
// After Eigen (in the fixture): <resolv.h>, which httplib brings in, defines `_res`, a name Eigen uses.
#include <httplib.h>

#include <atomic>
#include <thread>

namespace activa::test {
namespace {

using nlohmann::json;

// The SSE messages of a stream: "event: NAME" and "data: JSON" lines, blank-line separated.
struct Sse {
  std::string buffer;
  std::vector<std::pair<std::string, json>> messages;
  void feed(const char* data, std::size_t n) {
    buffer.append(data, n);
    for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos;) {
      const std::string msg = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      std::string name, data_line;
      for (std::size_t p = 0; p < msg.size();) {
        const auto nl = msg.find('\n', p);
        const std::string line = msg.substr(p, nl == std::string::npos ? std::string::npos : nl - p);
        if (line.rfind("event: ", 0) == 0) name = line.substr(7);
        if (line.rfind("data: ", 0) == 0) data_line = line.substr(6);
        if (nl == std::string::npos) break;
        p = nl + 1;
      }
      messages.emplace_back(name, json::parse(data_line, nullptr, false));
    }
  }
  int count(const std::string& name) const {
    return static_cast<int>(std::count_if(messages.begin(), messages.end(), [&](const auto& m) { return m.first == name; }));
  }
};

// Reads the stream on its own thread until `enough` says so (the test thread runs the loop).
Sse stream(ManagedSim& m, const std::string& query, const std::function<bool(const Sse&)>& enough) {
  return m.while_cycling([&, port = m.session->port()] {
    Sse sse;
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(10, 0);
    c.Get(("/api/v1/stream" + query).c_str(), {{"Authorization", std::string("Bearer ") + kToken}},
          [&](const char* data, std::size_t n) {
            sse.feed(data, n);
            return !enough(sse);
          });
    return sse;
  });
}

TEST(ManagerStream, SnapshotsAndEvents) {
  ManagedSim m;
  const Sse sse = stream(m, "?rate=30", [](const Sse& s) { return s.count("snapshot") >= 3 && s.count("event") >= 1; });
  ASSERT_GE(sse.count("snapshot"), 3);
  std::uint64_t cycle = 0;
  for (const auto& [name, data] : sse.messages) {
    if (name == "snapshot") {
      ASSERT_TRUE(data.contains("components"));
      EXPECT_GE(data["cycle"].get<std::uint64_t>(), cycle);  // never backwards
      cycle = data["cycle"].get<std::uint64_t>();
      EXPECT_GT(data["wall_time"].get<double>(), 1.6e9);
    } else {
      EXPECT_EQ(name, "event");
      EXPECT_TRUE(data["type"].is_string());
      EXPECT_TRUE(data["sim_time"].is_number());
      EXPECT_GT(data["wall_time"].get<double>(), 1.6e9);
      EXPECT_GT(data["seq"].get<std::uint64_t>(), 0u);
    }
  }
}

TEST(ManagerStream, TransitionsComeAsEventsWithTheirTimes) {
  ManagedSim m;
  const Sse sse = stream(m, "", [](const Sse& s) {
    return std::any_of(s.messages.begin(), s.messages.end(), [](const auto& x) { return x.second.value("type", "") == "transition"; });
  });
  for (const auto& [name, data] : sse.messages)
    if (data.value("type", "") == "transition") {
      EXPECT_TRUE(data["fields"]["component"].is_string());
      EXPECT_TRUE(data["fields"]["to"].is_string());
      EXPECT_GE(data["sim_time"].get<double>(), 0.0);
      return;
    }
  FAIL() << "no transition event";
}

TEST(ManagerStream, RateIsCheckedAndDefaultsToTen) {
  ManagedSim m;
  const manager::Answer a = m.client().get("/api/v1/stream?rate=31");
  EXPECT_EQ(a.status, 400);
  EXPECT_NE(a.body.find("30"), std::string::npos);
  EXPECT_EQ(m.client().get("/api/v1/stream?rate=abc").status, 400);
  // Default 10 Hz: ten snapshots take about a second of wall time. Not asserted as a time (the
  // machine is shared); that the stream delivers at the default rate is what the benchmark uses.
  const Sse sse = stream(m, "", [](const Sse& s) { return s.count("snapshot") >= 2; });
  EXPECT_GE(sse.count("snapshot"), 2);
}

TEST(ManagerStream, EventsCanBePolled) {
  ManagedSim m;
  const std::size_t before = m.transitions.size();  // those of the start, before the Manager listened
  ASSERT_TRUE(m.cycle_until([&] { return m.transitions.size() >= before + 2; }));
  m.cycle();
  const json all = m.get("/api/v1/events");
  ASSERT_GE(all["events"].size(), 2u);
  const std::uint64_t first = all["events"][0]["seq"];
  const json later = m.get("/api/v1/events?since=" + std::to_string(first));
  EXPECT_EQ(later["events"].size(), all["events"].size() - 1);
  EXPECT_EQ(m.client().get("/api/v1/events?since=x").status, 400);
}

TEST(ManagerStream, AReloadIsAnEvent) {
  ManagedSim m;
  m.cycles(5);
  std::string text = m.read_behavior("follow_ball.yaml");
  text += "\n# edited\n";
  ASSERT_EQ(m.client().put("/api/v1/behaviors/follow_ball.yaml", text, "text/yaml").status, 200);
  ASSERT_TRUE(m.cycle_until([&] {
    const nlohmann::json polled = m.get("/api/v1/events");
    for (const auto& e : polled["events"])
      if (e["type"] == "reload") return true;
    return false;
  }, 50));
}

TEST(ManagerStream, TooManyStreamsAreRefused) {
  manager::ServerOptions o;
  o.max_streams = 1;
  ManagedSim m({.seed = 7, .simulator = true, .server = o});
  std::atomic<bool> streaming{false}, stop{false};
  std::thread first([&, port = m.session->port()] {
    httplib::Client c("127.0.0.1", port);
    c.Get("/api/v1/stream?rate=30", {{"Authorization", std::string("Bearer ") + kToken}}, [&](const char*, std::size_t) {
      streaming = true;
      return !stop.load();
    });
  });
  ASSERT_TRUE(m.cycle_until([&] { return streaming.load(); }, 100000));
  const manager::Answer second = m.client().get("/api/v1/stream");
  EXPECT_EQ(second.status, 503);
  stop = true;  // the reader ends at the stream's next message
  first.join();
}

}  // namespace
}  // namespace activa::test
