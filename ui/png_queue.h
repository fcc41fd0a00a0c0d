#pragma once
// PNG files written by a worker thread, so rendering the next frame overlaps encoding the
// last (encoding is the slower half: ~9 ms vs ~3 ms per 1280x720 frame, ui_bench). The
// queue is bounded: push() waits when kMaxPending frames are queued, so memory stays small.

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "ui/image.h"

namespace balance::ui {

class PngQueue {
 public:
  static constexpr std::size_t kMaxPending = 4;

  PngQueue();
  ~PngQueue();  // finishes what is queued
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  // Queues one file. Throws the first write error of an earlier frame, if any.
  void push(std::string path, Image img);
  // Waits until everything queued is written; throws the first write error, if any.
  void finish();

 private:
  void run();
  void rethrow();

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, Image>> q_;
  bool busy_ = false;
  bool stop_ = false;
  std::string error_;
  std::thread worker_;
};

}  // namespace balance::ui
