// eslam_level_sizes against next_level_extent and the driver's scratch
// layout (docs/spec.md, 1): the extents of levels 1..3 for every 11-bit size,
// each level's padded bytes, the offsets and the scratch need, frames one
// after another and a start in the middle of a computation.
#include <gtest/gtest.h>

#include <cstdint>

#include "Veslam_level_sizes.h"
#include "driver/buffers.h"
#include "feature/pyramid.h"
#include "sim/sim_ctrl.h"

namespace {

using Sim = eslam::sim::SimCtrl<Veslam_level_sizes>;

constexpr int kDoneCycles = 3 * 8 + 1;  // the header's latency

uint32_t field(uint64_t v, int bits, int k) {
  return static_cast<uint32_t>((v >> (bits * k)) & ((uint64_t{1} << bits) - 1));
}

void start(Sim& sim, int width, int height) {
  auto& top = sim.top();
  top.start_i = 1;
  top.width_i = static_cast<uint16_t>(width);
  top.height_i = static_cast<uint16_t>(height);
  sim.tick();
  top.start_i = 0;
  top.width_i = 0;  // sampled at start_i only
  top.height_i = 0;
}

// Runs one frame and checks every output against the model.
void expect_sizes(Sim& sim, int width, int height) {
  auto& top = sim.top();
  start(sim, width, height);
  int cycles = 1;
  while (!top.done_o) {
    ASSERT_LT(cycles, 100) << width << "x" << height << ": done_o never rose";
    sim.tick();
    ++cycles;
  }
  ASSERT_EQ(cycles, kDoneCycles) << width << "x" << height;
  int w = width, h = height;
  uint32_t off = 0;
  for (int l = 0; l < 4; ++l) {
    const uint32_t bytes = l == 0 ? 0 : eslam::driver::padded_stride(w) * static_cast<uint32_t>(h);
    ASSERT_EQ(field(top.width_o, 11, l), static_cast<uint32_t>(w)) << width << " level " << l;
    ASSERT_EQ(field(top.height_o, 11, l), static_cast<uint32_t>(h)) << height << " level " << l;
    const uint32_t stride = l == 0 ? 0 : eslam::driver::padded_stride(w);
    ASSERT_EQ(field(top.stride_o, 11, l), stride) << width << " level " << l;
    ASSERT_EQ(top.bytes_o[l], bytes) << width << "x" << height << " level " << l;
    ASSERT_EQ(top.offset_o[l], off) << width << "x" << height << " level " << l;
    off += bytes;
    w = eslam::next_level_extent(w);
    h = eslam::next_level_extent(h);
  }
  ASSERT_EQ(top.need_o, eslam::driver::scratch_bytes(width, height)) << width << "x" << height;
}

// Each test on a freshly reset module.
class LevelSizesRtl : public ::testing::Test {
 protected:
  LevelSizesRtl() { sim.reset(); }

  Sim sim;
};

TEST_F(LevelSizesRtl, EverySizeOfElevenBits) {
  for (int n = 1; n < 2048; ++n) expect_sizes(sim, n, 2048 - n);
}

TEST_F(LevelSizesRtl, CommonSizesAndHolding) {
  expect_sizes(sim, 640, 480);
  // The outputs hold until the next start.
  for (int i = 0; i < 50; ++i) sim.tick();
  ASSERT_TRUE(sim.top().done_o);
  EXPECT_EQ(sim.top().need_o, eslam::driver::scratch_bytes(640, 480));
  expect_sizes(sim, 1280, 1024);
  expect_sizes(sim, 37, 37);
}

TEST_F(LevelSizesRtl, StartDuringAComputationRestarts) {
  start(sim, 1024, 768);
  for (int i = 0; i < 9; ++i) sim.tick();
  EXPECT_FALSE(sim.top().done_o);
  expect_sizes(sim, 320, 240);
}

}  // namespace
