#pragma once
// Many independent series at once (many robots, many recorded motions): each
// job runs on one of `threads` worker threads with a stack of its own, built
// for it by `make_stack`, so that warm starts, previous answers and switching
// state never cross from one series to another and every job's answers are
// those of a run on its own, whichever worker ran it and in whatever order.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "forcedist/stack.hpp"

namespace forcedist {

/// What became of one job: empty `error` when it ran to the end, else the
/// message of what it threw (the other jobs still run).
struct BatchOutcome {
  std::string error;
};

/// Runs job(stack, k) for k in [0, jobs) on min(threads, jobs) threads (at
/// least one), each with make_stack()'s fresh stack; returns each job's
/// outcome, in job order. `make_stack` and `job` are called from the worker
/// threads: they must be safe to call concurrently (loadStack is).
std::vector<BatchOutcome> runBatch(size_t jobs, int threads, const std::function<Stack()>& make_stack,
                                   const std::function<void(Stack& stack, size_t job)>& job);

}  // namespace forcedist
