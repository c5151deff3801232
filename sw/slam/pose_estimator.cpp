#include "slam/pose_estimator.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

namespace eslam::slam {

std::optional<PnpResult> estimate_pose_pnp(const std::vector<Eigen::Vector2d>& uv,
                                           const std::vector<Eigen::Vector3d>& p_w,
                                           const Camera& camera, const PnpConfig& config) {
  if (uv.size() != p_w.size())
    throw std::runtime_error("estimate_pose_pnp: " + std::to_string(uv.size()) + " pixels but " +
                             std::to_string(p_w.size()) + " points");
  if (uv.size() < 4 || static_cast<int>(uv.size()) < config.min_inliers) return std::nullopt;
  std::vector<cv::Point2d> image;
  std::vector<cv::Point3d> object;
  image.reserve(uv.size());
  object.reserve(uv.size());
  for (size_t i = 0; i < uv.size(); ++i) {
    image.emplace_back(uv[i].x(), uv[i].y());
    object.emplace_back(p_w[i].x(), p_w[i].y(), p_w[i].z());
  }
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  bool ok = false;
  try {
    ok = cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, config.iterations,
                            static_cast<float>(config.reprojection_px), config.confidence, inliers,
                            cv::SOLVEPNP_AP3P);
  } catch (const cv::Exception&) {
    ok = false;  // degenerate samples (all points collinear) count as a failed estimate
  }
  if (!ok || static_cast<int>(inliers.size()) < config.min_inliers) return std::nullopt;

  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(tvec, t);
  if (!R.allFinite() || !t.allFinite()) return std::nullopt;
  PnpResult out;
  out.T_c_w.linear() = R;
  out.T_c_w.translation() = t;
  out.inliers = std::move(inliers);
  return out;
}

}  // namespace eslam::slam
