// The frame prefetcher: every frame once, in order, never more than `depth`
// ahead of the consumer, a bad frame handed out as one and loading going on,
// another loading error at the frame that caused it, and a clean stop mid-run.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "slam/frame_prefetcher.h"

namespace eslam::slam {
namespace {

// Frame i has time stamp i; loads are counted (on the prefetching thread).
class CountingSource : public FrameSource {
 public:
  explicit CountingSource(size_t frames, size_t failing = static_cast<size_t>(-1),
                          std::set<size_t> bad = {})
      : frames_(frames), failing_(failing), bad_(std::move(bad)) {}
  size_t size() const override { return frames_; }
  SlamInput load(size_t index) override {
    loads_.fetch_add(1);
    if (index == failing_)
      throw std::runtime_error("frame " + std::to_string(index) + ": corrupt PNG");
    if (bad_.count(index))
      throw BadFrameError("cannot decode image " + std::to_string(index) + ".png",
                          "t" + std::to_string(index));
    SlamInput in;
    in.timestamp = static_cast<double>(index);
    in.timestamp_text = std::to_string(index);
    in.grey = GreyImage(8, 4, static_cast<uint8_t>(index));
    in.depth_m = cv::Mat(4, 8, CV_32F, cv::Scalar(1.0f));
    return in;
  }
  size_t loads() const { return loads_.load(); }

 private:
  size_t frames_, failing_;
  std::set<size_t> bad_;
  std::atomic<size_t> loads_{0};
};

// Waits (up to 2 s) until the source has loaded `n` frames; then gives the
// prefetcher time to load more if it wrongly would.
bool settle_at(const CountingSource& source, size_t n) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (source.loads() < n && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return source.loads() >= n;
}

TEST(FramePrefetcher, HandsOutEveryFrameOnceInOrder) {
  CountingSource source(20);
  FramePrefetcher frames(source, 3);
  for (size_t i = 0; i < 20; ++i) {
    const LoadedFrame f = frames.next();
    EXPECT_EQ(f.in.timestamp_text, std::to_string(i));
    ASSERT_EQ(f.in.grey.width, 8);
    EXPECT_EQ(f.in.grey.at(0, 0), static_cast<uint8_t>(i));
    EXPECT_GE(f.load_ms, 0.0);
  }
  EXPECT_EQ(frames.taken(), 20u);
  EXPECT_EQ(source.loads(), 20u);
  EXPECT_THROW(frames.next(), std::runtime_error);  // past the last frame
}

TEST(FramePrefetcher, LoadsAtMostDepthFramesAhead) {
  CountingSource source(50);
  FramePrefetcher frames(source, 3);
  ASSERT_TRUE(settle_at(source, 3));
  EXPECT_EQ(source.loads(), 3u);
  frames.next();
  frames.next();
  ASSERT_TRUE(settle_at(source, 5));
  EXPECT_EQ(source.loads(), 5u);
}

TEST(FramePrefetcher, AFailedLoadThrowsAtItsFrame) {
  CountingSource source(10, 4);
  FramePrefetcher frames(source, 8);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(frames.next().in.timestamp_text, std::to_string(i));
  try {
    frames.next();
    FAIL() << "frame 4 did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "frame 4: corrupt PNG");
  }
  EXPECT_EQ(source.loads(), 5u);  // nothing after the failed frame
}

TEST(FramePrefetcher, ABadFrameIsHandedOutAndLoadingGoesOn) {
  CountingSource source(10, static_cast<size_t>(-1), {0, 4, 5, 9});
  FramePrefetcher frames(source, 2);
  for (size_t i = 0; i < 10; ++i) {
    const LoadedFrame f = frames.next();
    if (i == 0 || i == 4 || i == 5 || i == 9) {
      EXPECT_EQ(f.bad, "cannot decode image " + std::to_string(i) + ".png");
      EXPECT_EQ(f.in.timestamp_text, "t" + std::to_string(i));
      EXPECT_EQ(f.in.grey.width, 0);
    } else {
      EXPECT_EQ(f.bad, "") << i;
      EXPECT_EQ(f.in.timestamp_text, std::to_string(i));
    }
  }
  EXPECT_EQ(source.loads(), 10u);
}

// Stopping right after a bad frame (as a strict run does) neither hangs nor
// loads the rest.
TEST(FramePrefetcher, StopsAfterABadFrame) {
  CountingSource source(1000, static_cast<size_t>(-1), {1});
  {
    FramePrefetcher frames(source, 2);
    frames.next();
    EXPECT_NE(frames.next().bad, "");
  }
  EXPECT_LE(source.loads(), 5u);
}

// The loader of both orders: a BadFrameError becomes `bad`, anything else passes.
TEST(FramePrefetcher, LoadFrameTurnsOnlyBadFrameErrorsIntoBadFrames) {
  CountingSource source(3, 2, {1});
  EXPECT_EQ(load_frame(source, 0).bad, "");
  EXPECT_EQ(load_frame(source, 0).in.grey.width, 8);
  const LoadedFrame bad = load_frame(source, 1);
  EXPECT_EQ(bad.bad, "cannot decode image 1.png");
  EXPECT_EQ(bad.in.timestamp_text, "t1");
  EXPECT_GE(bad.load_ms, 0.0);
  EXPECT_THROW(load_frame(source, 2), std::runtime_error);
}

TEST(FramePrefetcher, StopsMidRun) {
  CountingSource source(1000);
  {
    FramePrefetcher frames(source, 2);
    frames.next();
  }  // must not hang nor load the rest
  EXPECT_LE(source.loads(), 4u);
}

// References to a buffer besides `m`'s own.
int other_owners(const cv::Mat& m) { return m.u->refcount - 1; }

TEST(FramePrefetcher, RecycledImagesAreFreedAfterTheNextLoad) {
  CountingSource source(6);
  FramePrefetcher frames(source, 1);
  LoadedFrame first = frames.next();
  ASSERT_TRUE(settle_at(source, 2));  // frame 1 loaded; the loader waits for room
  const cv::Mat depth = first.in.depth_m;
  ASSERT_EQ(other_owners(depth), 1);
  frames.recycle(std::move(first.in));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(other_owners(depth), 1) << "freed before the next frame was decoded";
  frames.next();
  ASSERT_TRUE(settle_at(source, 3));
  EXPECT_EQ(other_owners(depth), 0) << "not freed after the next frame was decoded";
  while (frames.taken() < 6) frames.recycle(frames.next().in);
  frames.recycle(SlamInput{});  // after the last load: freed by the caller or the destructor
}

TEST(FramePrefetcher, DepthZeroIsAnError) {
  CountingSource source(3);
  EXPECT_THROW(FramePrefetcher(source, 0), std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
