#pragma once
// H-time (conventions 4.6): the median wall time of one path query on a warm workspace,
// shared by `sgrl path` and `sgrl run`.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace sgrl::cli {

struct HTime {
  double medianMicroseconds = 0.0;
  std::size_t queries = 0;  ///< how many were timed
};

/// Times query (already run once, so its workspace is warm) at least 5 and at most 101
/// times, stopping after 200 ms; the median of those times.
template <class Query>
HTime measureHTime(Query&& query) {
  std::vector<double> times;
  const auto budgetStart = std::chrono::steady_clock::now();
  const auto elapsedMs = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - budgetStart).count();
  };
  while (times.size() < 101 && (times.size() < 5 || elapsedMs() < 200.0)) {
    const auto t0 = std::chrono::steady_clock::now();
    query();
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  return {times[times.size() / 2], times.size()};
}

}  // namespace sgrl::cli
