#pragma once
// Before a transport shuts down: zero velocity a few times, so that it reaches every
// subscriber before the connections close.

#include <chrono>
#include <thread>

#include "planner/types.hpp"

namespace ramp::bridge {

constexpr double kLingerS = 0.2;         ///< how long zero velocity is repeated [s]
constexpr double kLingerPeriodS = 0.05;  ///< [s]

/// Call send(zero) every kLingerPeriodS for kLingerS.
template <class Send>
void linger_zero(Send&& send) {
  for (double t = 0.0; t < kLingerS; t += kLingerPeriodS) {
    send(Twist{});
    std::this_thread::sleep_for(std::chrono::duration<double>(kLingerPeriodS));
  }
}

}  // namespace ramp::bridge
