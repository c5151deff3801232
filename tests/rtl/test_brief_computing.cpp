// eslam_brief_computing against rsbrief_raw (docs/spec.md, 7) on the 31x31
// windows of smoothed noise, flat (all ties: every bit 0) and real images,
// under random gaps and stalls.
#include <gtest/gtest.h>


#include "Veslam_brief_computing.h"
#include "feature/descriptor.h"
#include "feature/smooth.h"
#include "io/image_io.h"
#include "sim/sim_ctrl.h"
#include "pipeline.h"
#include "support/images.h"
#include "support/tum_data.h"

namespace {

void run(const eslam::GreyImage& s, int step, uint32_t seed, double p_valid, double p_ready) {
  const std::vector<std::pair<int, int>> centres =
      eslam::test::window_centres(s.width, s.height, 15, step);
  eslam::test::expect_one_output_per_input<Veslam_brief_computing>(
      {p_valid, p_ready, seed}, centres.size(),
      [&](Veslam_brief_computing& top, size_t k) {
        const auto [x, y] = centres[k];
        for (int i = 0; i < 31 * 31; ++i) {
          if (i % 4 == 0) top.win_i[i / 4] = 0;
          top.win_i[i / 4] |= uint32_t{s.at(x + i % 31 - 15, y + i / 31 - 15)} << (8 * (i % 4));
        }
      },
      [&](const Veslam_brief_computing& top, size_t k) {
        const auto [x, y] = centres[k];
        eslam::Descriptor got{};
        for (int i = 0; i < 32; ++i)
          got[i] = static_cast<uint8_t>(top.raw_o[i / 4] >> (8 * (i % 4)));
        if (got == eslam::rsbrief_raw(s, x, y)) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "window " << k << " differs, seed " << seed;
      });
}

TEST(BriefComputingRtl, NoiseFlatAndSaturated) {
  run(eslam::smooth_image(eslam::test::noise_image(80, 60, 1)), 1, 1, 1.0, 1.0);
  run(eslam::test::noise_image(50, 40, 2, 0, 1), 1, 2, 0.7, 0.5);  // many ties
  run(eslam::GreyImage(40, 40, 77), 1, 3, 1.0, 0.8);             // all ties
}

TEST(BriefComputingRtl, RealSmoothedFrame) {
  ESLAM_REQUIRE_FRAMES(frames, "rgbd_dataset_freiburg1_desk");
  run(eslam::smooth_image(eslam::load_grey_image(frames[2])), 3, 4, 0.9, 0.9);
}

}  // namespace
