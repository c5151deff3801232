// What the RTL unit tests repeat around a Stream (stream.h): a pipeline
// checked output by output against the model, one output for each input in
// order; the window centres and 7x7 windows of an image they stream; and a
// frame of an image started on the image ports.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <utility>
#include <vector>

#include "common/image.h"
#include "sim/sim_ctrl.h"
#include "stream.h"

namespace eslam::test {

// A fresh model, reset with its stream pins idle, takes inputs 0 .. n-1 under
// `options` (put(top, i) sets the payload pins of input i) and gives one
// output for each, in order: check(top, i), the pins as sampled at the
// handshake of the output that answers input i, says whether it is right.
// The first 5 wrong outputs are reported with check's message, an output
// with no input before it fails, and the run fails after 50 cycles an input
// (+1000): a hang.
template <typename Model>
void expect_one_output_per_input(
    StreamOptions options, size_t n, const std::function<void(Model&, size_t)>& put,
    const std::function<::testing::AssertionResult(const Model&, size_t)>& check) {
  sim::SimCtrl<Model> sim;
  Model& top = sim.top();
  std::deque<size_t> waiting;  // inputs accepted, their outputs not yet taken
  int mismatches = 0;
  Stream<Model> stream(sim, options);
  stream.feed(
      n, [&](size_t i) { put(top, i); }, [&](size_t i) { waiting.push_back(i); });
  stream.take([&](size_t) {
    ASSERT_FALSE(waiting.empty()) << "an output before its input";
    const ::testing::AssertionResult right = check(top, waiting.front());
    waiting.pop_front();
    if (!right && ++mismatches <= 5) ADD_FAILURE() << right.message();
  });
  sim.reset();
  ASSERT_TRUE(stream.run(n, 50 * n + 1000));
  EXPECT_EQ(mismatches, 0);
}

// The centres (x, y) of the windows of a w x h image `margin` pixels from
// every edge (margin <= x < w - margin, likewise y), every `step`-th in x and
// in y, in raster order.
inline std::vector<std::pair<int, int>> window_centres(int w, int h, int margin, int step = 1) {
  std::vector<std::pair<int, int>> centres;
  for (int y = margin; y < h - margin; y += step)
    for (int x = margin; x < w - margin; x += step) centres.push_back({x, y});
  return centres;
}

// The 7x7 pixels around (x, y) of `img`, row by row: (dy + 3) * 7 + dx + 3.
inline std::array<uint8_t, 49> window_7x7(const GreyImage& img, int x, int y) {
  std::array<uint8_t, 49> px{};
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) px[(dy + 3) * 7 + dx + 3] = img.at(x + dx, y + dy);
  return px;
}

// Starts a frame of `img` on a model's image ports: width_i and height_i, a
// one-cycle start_i pulse; then `stream` feeds the pixels on in_data_i in
// raster order (`img` must outlive the stream's run).
template <typename Model>
void start_image_frame(sim::SimCtrl<Model>& sim, Stream<Model>& stream, const GreyImage& img) {
  Model& top = sim.top();
  top.width_i = static_cast<uint16_t>(img.width);
  top.height_i = static_cast<uint16_t>(img.height);
  top.start_i = 1;
  sim.tick();
  top.start_i = 0;
  stream.feed(img.pixels.size(), [&top, &img](size_t i) { top.in_data_i = img.pixels[i]; });
}

}  // namespace eslam::test
