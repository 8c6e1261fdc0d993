// A test component whose body is a lambda and which records when it started, stepped, stopped.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/core/component.hpp"

namespace activa::test {

struct Journal {
  std::vector<std::string> lines;
  void add(const std::string& s) { lines.push_back(s); }
};

class Probe : public Component {
 public:
  Probe(std::string name, double hz, Journal* journal = nullptr) : Component(std::move(name), hz), journal_(journal) {}
  NumberIn in = number_in("in", 0, -1, 1);
  NumberOut out = number_out("out");
  int starts = 0, stops = 0, steps = 0;
  std::function<void(Probe&, const Context&)> body;
  std::function<void(Probe&, const Context&)> start_hook;

  void on_start(const Context& ctx) override {
    ++starts;
    note("start");
    if (start_hook) start_hook(*this, ctx);
  }
  void on_stop(const Context&) override {
    ++stops;
    note("stop");
  }
  void step(const Context& ctx) override {
    ++steps;
    note("step");
    if (body) body(*this, ctx);
  }
  // Lets tests activate children through the protected API as a component would.
  using Component::activate;
  using Component::release;

 private:
  void note(const char* what) {
    if (journal_) journal_->add(name() + ":" + what);
  }
  Journal* journal_;
};

}  // namespace activa::test
