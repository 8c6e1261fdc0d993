#include "tools/runner/engine_host.hpp"

#include <ctime>

#include "engine/language/behavior_library.hpp"
#include "platform/robot.hpp"
#include "tools/manager/manager_session.hpp"

namespace activa::tools {
namespace {

Nanos thread_cpu_nanos() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

EngineHost::EngineHost(EngineOptions options) : engine_(clock_, options) { engine_.add_registered(); }

EngineHost::~EngineHost() {
  manager_.reset();  // its server stops and its holds go while the robot still exists
  stop();
}

Diagnostics EngineHost::load_behaviors(std::vector<std::string> paths, LuaSandbox::Limits lua_limits) {
  library_ = std::make_unique<BehaviorLibrary>(engine_, std::move(paths), lua_limits);
  return library_->load();
}

void EngineHost::watch_behaviors(std::function<void(const Diagnostics&, bool)> report) {
  if (library_) library_->watch(std::move(report));
}

void EngineHost::attach(platform::Robot& robot) { engine_.provide<platform::Robot>(&robot); }

void EngineHost::start(Component& c, Nanos now) {
  clock_.set(now);
  engine_.prepare();
  engine_.activate(c);
  started_.push_back(&c);
}

void EngineHost::stop() {
  for (; !started_.empty(); started_.pop_back()) engine_.release(*started_.back());
}

void EngineHost::cycle(Nanos now) {
  clock_.set(now);
  if (library_) library_->apply_pending();  // at the cycle boundary
  const Nanos t0 = thread_cpu_nanos();
  engine_.cycle();
  last_cpu_ = thread_cpu_nanos() - t0;
  for (const auto& hook : hooks_) hook(*this);
}

manager::ManagerSession* EngineHost::serve_manager(const manager::ManagerOptions& options,
                                                   platform::sim::Simulator* simulator, const std::string& backend,
                                                   std::string& error, std::string& note) {
  auto* robot = engine_.services().find<platform::Robot>();
  manager_ = std::make_unique<manager::ManagerSession>(
      manager::ManagedEngine{engine_, library_.get(), robot, simulator, backend}, options);
  if (!manager_->start(error, note)) {
    manager_.reset();
    return nullptr;
  }
  if (!hooked_) {  // one hook for the host's life: a later session takes the place of this one
    hooked_ = true;
    add_cycle_hook([](EngineHost& h) {
      if (h.manager_) h.manager_->boundary();  // the Manager's commands in, the state out
    });
  }
  return manager_.get();
}

void EngineHost::close_manager() { manager_.reset(); }

const Snapshot& EngineHost::snapshot() {
  engine_.snapshot(snapshot_);
  return snapshot_;
}

}  // namespace activa::tools
