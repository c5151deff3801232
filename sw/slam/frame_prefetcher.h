// Loads the frames of a FrameSource in order, 0 to size() - 1, on a thread of
// its own and at most `depth` frames ahead of the consumer. PNG decoding is
// the largest single cost of a frame (docs/performance.md, SLAM speed), so
// the pipeline lets it fill whatever time the tracker and the FE/FM thread
// leave on the two cores instead of running it on one of them.
//
// next() hands the frames out in order, waiting for the one it needs. A frame
// whose files are bad (load() threw BadFrameError) is handed out in its place
// with `bad` set, and loading goes on; if loading frame i threw anything
// else, the i-th next() rethrows that exception (and nothing after it is
// loaded). The destructor stops the thread, also mid-run.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "slam/frame_source.h"

namespace eslam::slam {

struct LoadedFrame {
  SlamInput in;
  double load_ms = 0;  // time source.load() took, on the loading thread
  // The BadFrameError's message when the frame's files could not be used
  // ("" when they could); `in` is empty then but for in.timestamp_text (the
  // error's, "" if it had none).
  std::string bad;
};

// source.load(index), timed, with a BadFrameError turned into `bad`; any
// other exception passes. The one way a frame is loaded, with the prefetcher
// or without it, so both skip the same frames.
LoadedFrame load_frame(FrameSource& source, size_t index);

class FramePrefetcher {
 public:
  // depth >= 1: frames loaded but not yet taken. Throws std::runtime_error for 0.
  FramePrefetcher(FrameSource& source, size_t depth);
  ~FramePrefetcher();
  FramePrefetcher(const FramePrefetcher&) = delete;
  FramePrefetcher& operator=(const FramePrefetcher&) = delete;

  // Frame number taken() (then taken() grows by one). Throws std::runtime_error
  // past the last frame, or what loading this frame threw.
  LoadedFrame next();
  size_t taken() const { return taken_; }
  // Gives a frame's images back once they are used: the loading thread frees
  // them after it has decoded the next frame, so the decoder's fresh buffers
  // land where the spent ones were instead of in memory the allocator has
  // just returned to the system (page faults were a tenth of the run's CPU).
  void recycle(SlamInput spent);

 private:
  void run();       // the loading thread: load_all(), then finished_
  void load_all();

  FrameSource& source_;
  const size_t size_;
  const size_t depth_;
  size_t taken_ = 0;  // consumer side only
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LoadedFrame> ready_;  // frames taken_ .. taken_ + ready_.size() - 1
  std::vector<SlamInput> spent_;   // recycle()d, freed by the loading thread
  std::exception_ptr error_;       // of the frame after the last in ready_
  bool stop_ = false;              // set by the destructor
  bool finished_ = false;          // the loading thread is done (or stopped)
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace eslam::slam
