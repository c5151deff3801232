// Hand-made poses for the tests of the trajectory metrics (ATE, RPE).
#pragma once

#include <Eigen/Geometry>

#include "eval/trajectory.h"

namespace eslam::test {

// The pose at time t (seconds, no stamp text) at position p with orientation q.
inline StampedPose pose(double t, const Eigen::Vector3d& p,
                        const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  StampedPose s;
  s.timestamp = t;
  s.t = p;
  s.q = q;
  return s;
}

}  // namespace eslam::test
