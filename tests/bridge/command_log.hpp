#pragma once
// The velocity commands a test's own node receives from the bridge, whichever ROS carries them
// (ros_fixture.hpp's CommandWatch for ROS 1, dds_fixture.hpp's for ROS 2), and what the
// bridge's safety tests ask of them.

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "bridge/base.hpp"

namespace ramp::test {

inline bool is_zero(const Twist& c) { return c.v == 0.0 && c.w == 0.0; }

class CommandLog {
 public:
  struct Received {
    double t{0.0};  ///< arrival [s, steady clock]
    Twist cmd;
  };

  /// A command arrived now (any thread).
  void add(const Twist& cmd) {
    const double now = bridge::steady_seconds();
    std::lock_guard<std::mutex> l(m_);
    got_.push_back({now, cmd});
  }

  std::vector<Received> received() const {
    std::lock_guard<std::mutex> l(m_);
    return got_;
  }

  /// Wait until pred(received()) holds, at most `timeout` [s]; true if it did.
  template <class Pred>
  bool wait_until(Pred pred, double timeout) const {
    const double until = bridge::steady_seconds() + timeout;
    while (bridge::steady_seconds() < until) {
      if (pred(received())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pred(received());
  }

 private:
  mutable std::mutex m_;
  std::vector<Received> got_;
};

/// Received commands after time t0 [s, steady].
inline std::vector<CommandLog::Received> after(const std::vector<CommandLog::Received>& all, double t0) {
  std::vector<CommandLog::Received> out;
  for (const auto& r : all)
    if (r.t >= t0) out.push_back(r);
  return out;
}

/// Arrival of the first zero command from which on every command is zero; -1 if none.
inline double settled_zero(const std::vector<CommandLog::Received>& cmds) {
  double t = -1.0;
  for (const auto& r : cmds) {
    if (!is_zero(r.cmd)) t = -1.0;
    else if (t < 0.0) t = r.t;
  }
  return t;
}

inline bool moving(const std::vector<CommandLog::Received>& cmds) {
  return !cmds.empty() && !is_zero(cmds.back().cmd);
}

}  // namespace ramp::test
