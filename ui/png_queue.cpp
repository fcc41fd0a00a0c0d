#include "ui/png_queue.h"

#include <stdexcept>

namespace balance::ui {

PngQueue::PngQueue() : worker_([this] { run(); }) {}

PngQueue::~PngQueue() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void PngQueue::rethrow() {
  if (!error_.empty()) throw std::runtime_error(error_);
}

void PngQueue::push(std::string path, Image img) {
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return q_.size() < kMaxPending || !error_.empty(); });
  rethrow();
  q_.emplace_back(std::move(path), std::move(img));
  lock.unlock();
  cv_.notify_all();
}

void PngQueue::finish() {
  std::unique_lock lock(m_);
  cv_.wait(lock, [&] { return (q_.empty() && !busy_) || !error_.empty(); });
  rethrow();
}

void PngQueue::run() {
  std::unique_lock lock(m_);
  for (;;) {
    cv_.wait(lock, [&] { return !q_.empty() || stop_; });
    if (q_.empty()) return;  // stop_ and nothing left
    auto job = std::move(q_.front());
    q_.pop_front();
    busy_ = true;
    lock.unlock();
    cv_.notify_all();
    std::string err;
    try {
      writePng(job.first, job.second);
    } catch (const std::exception& e) {
      err = e.what();
    }
    lock.lock();
    busy_ = false;
    if (!err.empty() && error_.empty()) error_ = err;
    cv_.notify_all();
  }
}

}  // namespace balance::ui
