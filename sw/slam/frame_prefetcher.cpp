#include "slam/frame_prefetcher.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "slam/stopwatch.h"

namespace eslam::slam {

LoadedFrame load_frame(FrameSource& source, size_t index) {
  LoadedFrame frame;
  const Stopwatch load;
  try {
    frame.in = source.load(index);
  } catch (const BadFrameError& e) {
    frame.in = SlamInput{};
    frame.in.timestamp_text = e.timestamp_text();
    frame.bad = e.what();
    if (frame.bad.empty()) frame.bad = "the frame's files cannot be used";
  }
  frame.load_ms = load.ms();
  return frame;
}

FramePrefetcher::FramePrefetcher(FrameSource& source, size_t depth)
    : source_(source), size_(source.size()), depth_(depth) {
  if (depth_ == 0)
    throw std::runtime_error("FramePrefetcher: depth 0 would never load a frame; use 1 or more");
  thread_ = std::thread([this] { run(); });
}

FramePrefetcher::~FramePrefetcher() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FramePrefetcher::run() {
  load_all();
  const std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
  changed_.notify_all();
}

void FramePrefetcher::load_all() {
  for (size_t index = 0; index < size_; ++index) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || ready_.size() < depth_; });
      if (stop_) return;
    }
    LoadedFrame frame;
    try {
      frame = load_frame(source_, index);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      return;
    }
    std::vector<SlamInput> spent;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(frame));
      spent.swap(spent_);
    }
    changed_.notify_all();
  }  // `spent` freed here, after the new frame's buffers were taken
}

void FramePrefetcher::recycle(SlamInput spent) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!finished_) spent_.push_back(std::move(spent));
}

LoadedFrame FramePrefetcher::next() {
  if (taken_ >= size_)
    throw std::runtime_error("FramePrefetcher: frame " + std::to_string(taken_) +
                             " asked for, but the source has " + std::to_string(size_));
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !ready_.empty() || finished_; });
  if (ready_.empty()) {
    if (error_) std::rethrow_exception(error_);
    throw std::runtime_error("FramePrefetcher: the loading thread ended before frame " +
                             std::to_string(taken_));
  }
  LoadedFrame frame = std::move(ready_.front());
  ready_.pop_front();
  ++taken_;
  lock.unlock();
  changed_.notify_all();
  return frame;
}

}  // namespace eslam::slam
