// Field: the field's geometry as outputs, so a behaviour can place itself from the field config
// (platform/config/field_spl2009.yaml) instead of numbers written into its file: where each
// goal's line is, which follows from which colour stands at which end, how wide the goals are,
// where the penalty mark is. The Keeper defends the goal of the colour it is given with these.
// It reads the field Perception reads and touches nothing.
#include <stdexcept>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/field_config.hpp"
#include "platform/paths.hpp"
#include "primitives/perception_settings.hpp"

namespace activa::primitives {

struct Field : Component {
  // The field does not change while the robot plays; the outputs are set when it starts.
  Field() : Component(1.0) {}

  NumberOut length = number_out("length", "m, between the goal lines' centres");
  NumberOut width = number_out("width", "m, between the side lines' centres");
  NumberOut goal_width = number_out("goal_width", "m, between the posts' inner edges");
  NumberOut penalty_mark = number_out("penalty_mark_m", "m, from the goal line to the penalty mark");
  NumberOut blue_goal_x = number_out("blue_goal_x", "m, field frame: the blue goal's line centre (+-length/2)");
  NumberOut yellow_goal_x = number_out("yellow_goal_x", "m, field frame: the yellow goal's line centre");

  void on_prepare(const Context& ctx) override { load(ctx); }
  void on_start(const Context& ctx) override { load(ctx); }
  void step(const Context& ctx) override { load(ctx); }  // a failed start retries, so its error is reported

 private:
  void load(const Context& ctx) {
    if (loaded_) return;
    const auto* settings = ctx.find<perception::PerceptionSettings>();
    auto f = platform::load_field_config(settings && !settings->field.empty() ? settings->field
                                                                              : platform::default_field_config_path());
    if (!f) throw std::runtime_error(f.message());
    const platform::FieldConfig& c = *f.value;
    // In the robot's own frame, as Perception's: a robot attacking -x sees the field turned round.
    const bool blue_plus_x = (c.plus_x_goal == platform::GoalColour::SkyBlue) != (settings && settings->attacks_minus_x);
    length.set(c.length);
    width.set(c.width);
    goal_width.set(c.goal_width);
    penalty_mark.set(c.penalty_mark_distance);
    blue_goal_x.set(blue_plus_x ? c.half_length() : -c.half_length());
    yellow_goal_x.set(blue_plus_x ? -c.half_length() : c.half_length());
    loaded_ = true;
  }

  bool loaded_ = false;
};

ACTIVA_REGISTER_COMPONENT(Field);

}  // namespace activa::primitives
