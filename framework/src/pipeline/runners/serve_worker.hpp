// ServeWorker: the worker thread of `orfield serve` (private to framework/src/pipeline). It runs
// one CycleCompute job at a time; the loop thread submits a frame and waits for the result with
// a deadline, so a compute that hangs is noticed while it runs. An exception from the compute
// becomes the job's kInternal status.
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "orfield/pipeline/runners/serve_loop.hpp"

#include "../stages/elapsed.hpp"

namespace orfield::pipeline {

class ServeWorker {
 public:
  explicit ServeWorker(CycleCompute compute);
  ~ServeWorker();  // waits for a running job, then ends the thread
  ServeWorker(const ServeWorker&) = delete;
  ServeWorker& operator=(const ServeWorker&) = delete;

  // Starts the compute of `frame`; the worker must be idle (!busy()).
  void submit(std::shared_ptr<const core::Frame> frame);
  // Waits until the job is done, `until` passes or *stop is set; true when the job is done.
  bool waitUntil(Clock::time_point until, const std::atomic<bool>* stop);
  // A job submitted and not yet taken, done or not.
  bool busy() const;
  // The finished job's output and its compute time [ms]; the worker is idle again.
  CycleOutput take(double* compute_ms);

 private:
  void loop();

  CycleCompute compute_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;  // the thread: a job or quit
  std::condition_variable done_cv_;
  std::shared_ptr<const core::Frame> job_;
  bool pending_ = false, running_ = false, done_ = false, quit_ = false;
  CycleOutput output_;
  double compute_ms_ = 0.0;
  std::thread thread_;
};

}  // namespace orfield::pipeline
