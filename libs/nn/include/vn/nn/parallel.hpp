// The threads the toolkit runs on. Products are split across OpenMP threads here rather
// than by Eigen (built with EIGEN_DONT_PARALLELIZE): Eigen's threaded product allocates
// its packing buffer on every call, while each thread's own sequential product packs on
// the stack (EIGEN_STACK_ALLOCATION_LIMIT), so a training step allocates nothing.
#pragma once

#include <omp.h>

#include <algorithm>

namespace vn::nn {

// Threads for this plugin's network work; 0 takes OpenMP's default (OMP_NUM_THREADS, or
// one per core).
void set_threads(int threads);
int threads();

// f(task, thread) for every task in [0, tasks), on up to threads() threads. Tasks go to
// threads in fixed contiguous blocks, so a result never depends on timing.
template <class F>
void parallel_for(int tasks, F&& f) {
  const int team = std::min(tasks, threads());
  if (team <= 1) {
    for (int task = 0; task < tasks; ++task) f(task, 0);
    return;
  }
#pragma omp parallel for num_threads(team) schedule(static)
  for (int task = 0; task < tasks; ++task) f(task, omp_get_thread_num());
}

}  // namespace vn::nn
