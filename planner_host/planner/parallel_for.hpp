// DP3's one thread pool: body(t) for t = 0 .. threads - 1, t = 0 on the calling thread. The body
// splits its work by t in a fixed way, so that which of two equal results a thread keeps does not
// depend on scheduling, and the plan not on the run.
#pragma once

#include <thread>
#include <vector>

namespace cograsp::planner {

template <class Body>
void parallel_for(int threads, const Body& body) {
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back([&body, t] { body(t); });
  body(0);
  for (std::thread& th : pool) th.join();
}

}  // namespace cograsp::planner
