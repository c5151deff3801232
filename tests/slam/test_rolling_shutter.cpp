// Rolling-shutter rectification: a feature seen on raw row v, tau(v) after the
// middle row, by a camera turning at omega is moved to where the middle row's
// camera saw it; exactly, for a turn about the camera's centre.
#include <gtest/gtest.h>

#include <random>

#include "slam/rolling_shutter.h"
#include "synthetic.h"

namespace eslam::slam {
namespace {

struct Seen {
  Frame frame;                          // uv as the rolling shutter saw them
  std::vector<Eigen::Vector2d> middle;  // uv of the same points at the middle row's time
};

// Points 1-4 m away seen by `cam` turning at omega: each on the raw row its
// own exposure time puts it on (fixed-point iteration over tau).
Seen rolling_view(const Camera& cam, const Eigen::Vector3d& omega, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(40, cam.width - 40), v(40, cam.height - 40), z(1, 4);
  Seen s;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d m(u(rng), v(rng));
    const double depth = z(rng);
    const Eigen::Vector3d p((m.x() - cam.cx) / cam.fx * depth, (m.y() - cam.cy) / cam.fy * depth,
                            depth);
    Eigen::Vector2d uv = m;
    for (int it = 0; it < 50; ++it) {
      const double tau = row_time_s(cam, cam.distort(uv.x(), uv.y()).y);
      const Eigen::Vector3d q = test::rotation_pose(omega * tau) * p;
      uv = {cam.fx * q.x() / q.z() + cam.cx, cam.fy * q.y() / q.z() + cam.cy};
    }
    s.frame.uv.push_back(uv);
    s.middle.push_back(m);
  }
  return s;
}

double worst_px(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

TEST(RollingShutter, RectifiedFeaturesAreWhereTheMiddleRowSawThem) {
  const Eigen::Vector3d omega(0.4, -1.5, 0.9);  // rad/s
  for (Camera cam : {test::pinhole_camera(), camera_preset("freiburg1")}) {
    cam.readout_s = 0.030;
    Seen s = rolling_view(cam, omega, 200, 3);
    EXPECT_GT(worst_px(s.frame.uv, s.middle), 8.0) << cam.name << ": the shutter should matter";
    rectify_rolling_shutter(s.frame, cam, omega);
    EXPECT_LT(worst_px(s.frame.uv, s.middle), 1e-6) << cam.name;
  }
}

TEST(RollingShutter, TheTopRowIsSeenFirst) {
  // Turning about y at 1 rad/s with a 20 ms readout: the top row was seen
  // 10 ms before the middle one, when the camera was 0.01 rad behind, so its
  // features are turned on by +0.01 rad about y (x grows), the bottom row's
  // back by -0.01 rad.
  Camera cam = test::pinhole_camera();
  cam.readout_s = 0.02;
  Frame f;
  f.uv = {{cam.cx, 0}, {cam.cx, cam.height - 1.0}};
  rectify_rolling_shutter(f, cam, {0, 1.0, 0});
  EXPECT_NEAR(f.uv[0].x() - cam.cx, cam.fx * std::tan(0.01), 1e-9);
  EXPECT_NEAR(f.uv[1].x() - cam.cx, -cam.fx * std::tan(0.01), 1e-9);
}

TEST(RollingShutter, AGlobalShutterOrAStillCameraMovesNothing) {
  Camera cam = camera_preset("freiburg1");
  Seen s = rolling_view(cam, {0.4, -1.5, 0.9}, 50, 4);
  const std::vector<Eigen::Vector2d> before = s.frame.uv;
  cam.readout_s = 0;
  rectify_rolling_shutter(s.frame, cam, {0.4, -1.5, 0.9});
  EXPECT_EQ(s.frame.uv, before);
  cam.readout_s = 0.03;
  rectify_rolling_shutter(s.frame, cam, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.frame.uv, before);
}

TEST(RollingShutter, AngularVelocityOfTheMotionModelsVelocity) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -1).normalized();
  const Pose V = test::make_pose(0.05, axis, {0.01, 0, 0});
  const Eigen::Vector3d omega = angular_velocity(V, 1.0 / 30);
  EXPECT_LT((omega - 1.5 * axis).norm(), 1e-12);
  EXPECT_EQ(angular_velocity(Pose::Identity(), 0.03), Eigen::Vector3d::Zero());
  EXPECT_THROW(angular_velocity(V, 0), std::runtime_error);
  EXPECT_THROW(angular_velocity(V, -0.03), std::runtime_error);
}

}  // namespace
}  // namespace eslam::slam
