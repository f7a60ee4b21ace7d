#pragma once
// Runs one graph's queries from several threads at once (the thread-safety contract of
// the subgoal graphs: a const graph, one workspace per thread).
#include <cstddef>
#include <thread>
#include <vector>

#include "sgrl/grid_path.h"

namespace sgrl::test {

/// findPath(starts[i], goals[i]) for every i from each of 4 threads at once, each with
/// its own Workspace and its own visiting order (strides 7, 11, 13, 17: every query is
/// visited once when they are coprime to the query count). Result: [thread][i].
template <class Workspace, class Graph>
std::vector<std::vector<GridPath>> findPathsConcurrently(const Graph& graph, const std::vector<Cell>& starts,
                                                         const std::vector<Cell>& goals) {
  static constexpr std::size_t kStrides[] = {7, 11, 13, 17};
  constexpr std::size_t kThreads = sizeof(kStrides) / sizeof(kStrides[0]);
  std::vector<std::vector<GridPath>> results(kThreads, std::vector<GridPath>(starts.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      Workspace own;
      for (std::size_t k = 0; k < starts.size(); ++k) {
        const std::size_t i = (k * kStrides[t] + t) % starts.size();
        results[t][i] = graph.findPath(starts[i], goals[i], own);
      }
    });
  for (auto& thread : threads) thread.join();
  return results;
}

}  // namespace sgrl::test
