#include "serve_worker.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace orfield::pipeline {

ServeWorker::ServeWorker(CycleCompute compute)
    : compute_(std::move(compute)), thread_([this] { loop(); }) {}

ServeWorker::~ServeWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void ServeWorker::submit(std::shared_ptr<const core::Frame> frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(frame);
    pending_ = true;
    done_ = false;
  }
  wake_.notify_all();
}

bool ServeWorker::waitUntil(Clock::time_point until, const std::atomic<bool>* stop) {
  constexpr auto kPoll = std::chrono::milliseconds(20);  // how soon a stop request is seen
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (done_) return true;
    if (stop && stop->load()) return false;
    const auto now = Clock::now();
    if (now >= until) return false;
    done_cv_.wait_until(lock, std::min(until, now + kPoll));
  }
}

bool ServeWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_ || running_ || done_;
}

CycleOutput ServeWorker::take(double* compute_ms) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = false;
  if (compute_ms) *compute_ms = compute_ms_;
  return std::move(output_);
}

void ServeWorker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return quit_ || pending_; });
    if (!pending_) return;  // quit with nothing to do
    pending_ = false;
    running_ = true;
    std::shared_ptr<const core::Frame> frame = std::move(job_);
    lock.unlock();
    const auto t0 = Clock::now();
    CycleOutput out;
    try {
      out = compute_(frame);
    } catch (const std::exception& e) {
      out = CycleOutput{};
      out.status =
          core::internalError(std::string("serve: the cycle's compute threw: ") + e.what());
    } catch (...) {
      out = CycleOutput{};
      out.status = core::internalError("serve: the cycle's compute threw an unknown exception");
    }
    const double ms = msSince(t0);
    lock.lock();
    output_ = std::move(out);
    compute_ms_ = ms;
    running_ = false;
    done_ = true;
    done_cv_.notify_all();
  }
}

}  // namespace orfield::pipeline
