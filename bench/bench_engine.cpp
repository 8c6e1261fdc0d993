// Engine cycle cost for trees of trivial components, and the cost of an introspection snapshot.
// Anchor (issue 2): BehaviorTree.CPP 4.10 ticks a comparable 12-node tree in ~2.05 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/introspection.hpp"

namespace {

using namespace activa;

// A trivial body: reads its input, writes its output, activates its children once.
class Node : public Component {
 public:
  Node(std::string name, std::vector<Node*> kids) : Component(std::move(name), 100.0), kids_(std::move(kids)) {}
  NumberIn in = number_in("in", 0, -1, 1);
  NumberOut out = number_out("out");
  void on_start(const Context&) override {
    for (std::size_t i = 0; i < kids_.size(); ++i) activate(*kids_[i], i % 2 ? Role::Modulated : Role::Provider);
  }
  void step(const Context&) override {
    out.set(in + 1.0);
    for (Node* k : kids_) k->in.set(out * 0.5);
  }

 private:
  std::vector<Node*> kids_;
};

// n components in three levels: one root, about n^(1/2) middles, the rest leaves.
struct Tree {
  SimClock clock;
  Engine engine;
  explicit Tree(int n, bool profile) : engine(clock, EngineOptions{100.0, profile}) {
    const int middles = n <= 12 ? 3 : static_cast<int>(std::sqrt(n));
    const int leaves = n - 1 - middles;
    std::vector<std::vector<Node*>> leaf_sets(static_cast<std::size_t>(middles));
    for (int i = 0; i < leaves; ++i) {
      auto* leaf = static_cast<Node*>(&engine.add(std::make_unique<Node>(std::string(1, 'L').append(std::to_string(i)), std::vector<Node*>{})));
      leaf_sets[static_cast<std::size_t>(i % middles)].push_back(leaf);
    }
    std::vector<Node*> mids;
    for (int m = 0; m < middles; ++m)
      mids.push_back(static_cast<Node*>(
          &engine.add(std::make_unique<Node>(std::string(1, 'M').append(std::to_string(m)), leaf_sets[static_cast<std::size_t>(m)]))));
    engine.activate(engine.add(std::make_unique<Node>("Root", mids)));
    engine.cycle();
  }
};

void BM_EngineCycle(benchmark::State& state) {
  Tree t(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) {
    t.clock.advance(10'000'000);
    t.engine.cycle();
  }
  state.counters["components"] = static_cast<double>(t.engine.step_order().size());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
// Args: {components, profiling}. Profiling on is the default (per-component CPU statistics).
BENCHMARK(BM_EngineCycle)->ArgsProduct({{12, 100, 1000}, {0, 1}})->ArgNames({"n", "profile"});

void BM_Snapshot12(benchmark::State& state) {
  Tree t(12, true);
  Snapshot s;
  for (auto _ : state) {
    t.engine.snapshot(s);
    benchmark::DoNotOptimize(s.components.data());
  }
}
BENCHMARK(BM_Snapshot12);

}  // namespace
