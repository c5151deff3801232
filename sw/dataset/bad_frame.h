// A frame whose own files cannot be used: an image missing, undecodable
// (corrupt, truncated), of the wrong kind (an 8-bit depth map) or of the
// wrong size. A std::runtime_error whose message names the file. The SLAM
// runner skips such a frame (no pose, a warning), or with RunOptions::strict
// stops at it, where every other error (no sequence folder, no rgb.txt, a bad
// camera) stops the run at once (slam/runner.h).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace eslam {

class BadFrameError : public std::runtime_error {
 public:
  // `timestamp_text`: the frame's time stamp as its list writes it ("" if unknown).
  explicit BadFrameError(const std::string& message, std::string timestamp_text = "")
      : std::runtime_error(message), timestamp_text_(std::move(timestamp_text)) {}
  const std::string& timestamp_text() const { return timestamp_text_; }

 private:
  std::string timestamp_text_;
};

}  // namespace eslam
