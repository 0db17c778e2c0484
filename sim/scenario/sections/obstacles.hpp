#pragma once
// The `obstacles:` section's tables: an obstacle, its script's steps and each step's keys.

#include "sim/scenario/key.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scenario/sections/robot.hpp"
#include "sim/scenario/sections/shape.hpp"

namespace ramp::sim::format {

inline const TextRule kObstacleName{"[A-Za-z0-9_-]+", 64,
                                    "must match [A-Za-z0-9_-]+ (at most 64 characters) and not be 'robot'",
                                    "`[A-Za-z0-9_-]+`, 1 to 64 characters, not `robot`", "robot"};

template <>
struct Table<ObstacleSpec> {
  static constexpr const char* name = "obstacle";
  static constexpr const char* what = "an obstacle (a map with name, start, ...)";
  template <class F>
  static void keys(ObstacleSpec& o, F&& f) {
    f(Key("name", "", "unique among obstacles; it names the body in traces").required().must(kObstacleName), o.name);
    f(Key("shape", "", "footprint").shows("the robot's shape"), o.shape);
    f(Key("start", "m, m, rad", "start pose").required(), o.start);
    f(Key("static", "", "a static body: never moves, has no `script`"), o.is_static);
    f(Key("limits", "", "limits of the obstacle's own drive; keys as `robot.limits`; a partial map overrides only "
                        "the keys it gives")
          .shows("the robot's limits"),
      o.limits);
    f(Key("script", "", "steps, run in order; after the last step the obstacle stands still"), o.script);
    f(Key("repeat", "", "start the script again after its last step"), o.repeat);
  }
};

// The keys of each kind of step, as views of the one ScriptStep they fill (Target: what a
// view refers to, for describe.hpp's samples). Every key of a step's map is required.

struct StraightStep {
  using Target = ScriptStep;
  ScriptStep& step;
};
struct TurnStep {
  using Target = ScriptStep;
  ScriptStep& step;
};
struct ArcStep {
  using Target = ScriptStep;
  ScriptStep& step;
};
struct SMotionStep {
  using Target = ScriptStep;
  ScriptStep& step;
};
struct GotoStep {
  using Target = ScriptStep;
  ScriptStep& step;
};

inline Key speed_key() { return Key("speed", "m/s", "forward speed; negative drives backwards").required(); }
inline Key rate_key() { return Key("rate", "rad/s", "turn rate; positive is counter-clockwise").required(); }
inline Key time_key() { return Key("time", "s", "how long the step lasts").required().positive(); }

template <>
struct Table<StraightStep> {
  static constexpr const char* name = "straight";
  static constexpr const char* what = nullptr;
  template <class F>
  static void keys(StraightStep v, F&& f) {
    f(speed_key(), v.step.speed);
    f(time_key(), v.step.time);
  }
};

template <>
struct Table<TurnStep> {
  static constexpr const char* name = "turn";
  static constexpr const char* what = nullptr;
  template <class F>
  static void keys(TurnStep v, F&& f) {
    f(rate_key(), v.step.rate);
    f(time_key(), v.step.time);
  }
};

template <>
struct Table<ArcStep> {
  static constexpr const char* name = "arc";
  static constexpr const char* what = nullptr;
  template <class F>
  static void keys(ArcStep v, F&& f) {
    f(speed_key(), v.step.speed);
    f(rate_key(), v.step.rate);
    f(time_key(), v.step.time);
  }
};

template <>
struct Table<SMotionStep> {
  static constexpr const char* name = "s_motion";
  static constexpr const char* what = nullptr;
  template <class F>
  static void keys(SMotionStep v, F&& f) {
    f(Key("speed", "m/s", "range of the legs' speeds").required().range().as("a speed range [V1, V2]").type("`[V1, V2]`"),
      v.step.speed_range);
    f(Key("rate", "rad/s", "range of the magnitudes of the legs' turn rates")
          .required().range().non_negative().as("a turn-rate range [W1, W2]").type("`[W1, W2]`"),
      v.step.rate_range);
    f(Key("switch", "s", "range of the legs' lengths")
          .required().range().positive().as("a leg-length range [T1, T2]").type("`[T1, T2]`"),
      v.step.switch_range);
    f(time_key(), v.step.time);
  }
};

template <>
struct Table<GotoStep> {
  static constexpr const char* name = "goto";
  static constexpr const char* what = nullptr;
  template <class F>
  static void keys(GotoStep v, F&& f) {
    f(Key("points", "m", "one or more points [x, y], driven through in order").required().type("`[[x, y], ...]`"),
      v.step.points);
    f(Key("speed", "m/s", "speed at most").required().positive(), v.step.speed);
  }
};

template <>
struct OneOf<ScriptStep> {
  static constexpr const char* name = "step";
  static constexpr const char* what = "a step";
  template <class F>
  static void alternatives(ScriptStep& st, F&& f) {
    using K = ScriptStep::Kind;
    f(Key("wait", "s", "stand still for T").positive(), K::wait, st.time);
    f(Key("straight", "", "translation only"), K::straight, StraightStep{st});
    f(Key("turn", "", "self-rotation in place"), K::turn, TurnStep{st});
    f(Key("arc", "", "translation and rotation together (global rotation)"), K::arc, ArcStep{st});
    f(Key("s_motion", "",
          "S-like motion for `time`: legs of length drawn from `switch`, each with a speed drawn from `speed` and a "
          "turn rate of magnitude drawn from `rate`, its sign alternating from leg to leg (first leg positive); "
          "drawn from the scenario seed and the obstacle's index, so the same seed gives the same motion"),
      K::s_motion, SMotionStep{st});
    f(Key("goto", "", "drive through the points in order"), K::go_to, GotoStep{st});
    f(Key("stop", "s", "stand still for T > 0, or `forever`: for the rest of the run (the script ends there, even "
                       "with `repeat`)")
          .positive(),
      K::stop, TimeOrForever{st.time});
  }
};

}  // namespace ramp::sim::format
