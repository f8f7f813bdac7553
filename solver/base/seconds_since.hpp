#pragma once
// Wall-clock seconds since a time point of the steady clock: the timings runs report.
#include <chrono>

namespace ft::base {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ft::base
