// A state machine from a behaviour file, run as a component like any C++ one: its params are
// its modulation inputs, its outputs (plus state and state_time) are read like any outputs.
// Each step: bind the frozen snapshot the file reads, evaluate the any-state transitions and
// then the current state's, in order (the first true one fires, at most one per step), then
// apply the current state's modulations and compute the outputs.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "engine/core/component.hpp"
#include "engine/language/internal/fsm_program.hpp"

namespace activa {

class FsmComponent : public Component {
 public:
  explicit FsmComponent(std::shared_ptr<FsmProgram> program);

  // Swaps in a recompiled program (linked to this engine) at a cycle boundary. The current
  // state is kept, with its time, if it still exists; components active in both the old and
  // the new state keep running untouched; only the difference is started or stopped.
  // Two steps, so that every program of a reloaded set can be linked against the new ports of
  // all the others: first adopt_ports() on each component, then link, then swap().
  void adopt_ports(const FsmProgram& program);
  // Returns the old program, so its Lua state can be closed off the control loop.
  std::shared_ptr<FsmProgram> swap(std::shared_ptr<FsmProgram> program);

  const FsmProgram& program() const { return *program_; }
  const std::shared_ptr<FsmProgram>& program_ptr() const { return program_; }
  int state() const { return state_; }
  const std::string& state_name() const;
  // The vars' values, in the order of the program's vars (a bool is 0/1, an enum its index).
  const std::vector<double>& vars() const { return vars_; }

  void on_start(const Context& ctx) override;
  void on_stop(const Context& ctx) override;
  void step(const Context& ctx) override;

  bool machine_structure(MachineStructure& out) const override;
  bool machine_status(MachineStatus& out) const override;
  bool force_state(const std::string& state) override;

 private:
  void declare_ports(const FsmProgram& program, const std::vector<double>* keep_params);
  void bind(const Context& ctx);
  void bind_state(const Context& ctx);
  // What native expressions read now (the values bind() would give Lua).
  NativeFrame frame(const Context& ctx) const;
  // Evaluates `e` natively if it can; false when Lua must (then the Lua tables are bound).
  bool native(const FsmProgram::Expr& e, const Context& ctx, NativeValue& out);
  bool guard(const FsmProgram::Expr& e, const Context& ctx);
  bool fires(const FsmProgram::Transition& t, Nanos& since, signed char& value, const Context& ctx);
  void enter(int s, const Context& ctx, const FsmProgram::Transition* via = nullptr);
  // `exits`, `via`: the actions run before the state changes (the old state's on_exit, the
  // transition's do:); the new state's on_enter runs after.
  void enter_from(const FsmProgram::State* from, const std::string& from_name, int s, const Context& ctx,
                  const std::vector<FsmProgram::Action>* exits, const std::vector<FsmProgram::Action>* via);
  void run_actions(const std::vector<FsmProgram::Action>& actions, const Context& ctx);
  void set_var(std::size_t i, double v, const Context* ctx);
  // After a reload: each var of the new program keeps the value of the old one of its name and
  // type (an enum by the name of its choice); a new var, or one whose type changed, starts at
  // its default.
  void carry_vars(const FsmProgram& old);
  void apply_modulations(const Context& ctx);
  void report(const FsmProgram::Expr& e, const std::string& what, const Context& ctx,
              const char* effect = "counts as false");
  // Releases what `from` activates and `to` does not, then activates `to`'s components.
  // `entering`: a state transition (not a reload), where $restart entries start afresh.
  void transfer(const FsmProgram::State* from, const FsmProgram::State& to, bool entering);

  std::shared_ptr<FsmProgram> program_;
  int state_ = -1;
  int forced_ = -1;  // a state the Manager forced, entered at the next step
  Nanos entered_at_ = 0;
  std::vector<Nanos> hold_any_, hold_state_;  // since when each held guard has been true, -1 if not
  std::vector<signed char> any_values_, state_values_;  // each guard's value in the last step
  static constexpr std::size_t kRecent = 8;
  std::array<MachineStatus::Record, kRecent> recent_;  // the last transitions, a ring
  std::size_t recent_count_ = 0;
  int state_out_ = -1, state_time_out_ = -1, var_out_ = -1;  // var_out_: the first var's output
  std::vector<double> vars_;
  const FsmProgram* ports_of_ = nullptr;  // the program whose ports are declared
  std::string error_;  // reused buffer for Lua error messages
  bool lua_stale_ = true;  // this step did not bind the Lua tables (every expression ran natively so far)
};

}  // namespace activa
