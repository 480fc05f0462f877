#pragma once
// A small fixed pool of worker threads for the designer's parallel loops
// (the scenarios of one objective evaluation, the Jacobian chunks of one
// refinement step). ParallelFor() hands out task indices; every task writes
// only its own output slot and the caller reduces the slots in index order,
// so results never depend on the number of threads or on scheduling.

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vic::design {

class ThreadPool {
 public:
  /// `threads` workers in total, the calling thread included (it runs tasks
  /// too while it waits); 0 = std::thread::hardware_concurrency(). 1 runs
  /// everything on the caller.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs task(i) for i = 0..n-1 and returns when all have finished. The
  /// first exception a task throws is rethrown here (after every task has
  /// stopped). Not reentrant: a task must not call ParallelFor.
  void ParallelFor(int n, const std::function<void(int)>& task);

 private:
  void WorkerLoop();
  void RunTasks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_, work_done_;
  const std::function<void(int)>* task_ = nullptr;
  int task_count_ = 0;
  int next_task_ = 0;
  int unfinished_ = 0;
  long generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace vic::design
