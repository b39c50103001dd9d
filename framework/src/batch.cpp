#include "forcedist/batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

namespace forcedist {

std::vector<BatchOutcome> runBatch(size_t jobs, int threads, const std::function<Stack()>& make_stack,
                                   const std::function<void(Stack& stack, size_t job)>& job) {
  std::vector<BatchOutcome> outcomes(jobs);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < jobs; k = next++) {
      try {
        Stack stack = make_stack();
        job(stack, k);
      } catch (const std::exception& e) {
        outcomes[k].error = e.what();
      }
    }
  };
  const size_t workers = std::min(jobs, static_cast<size_t>(std::max(1, threads)));
  std::vector<std::thread> pool;
  for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();  // this thread is a worker too
  for (std::thread& t : pool) t.join();
  return outcomes;
}

}  // namespace forcedist
