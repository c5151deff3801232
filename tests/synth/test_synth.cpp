// The synthetic RGB-D sequence (sw/synth): deterministic, in the TUM layout
// the dataset reader takes, with exact depth and ground truth that agrees with
// the rendering, rich enough for the golden extractor and matcher; and the
// exact in-plane rotation pairs that check RS-BRIEF's rotation invariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "camera/camera.h"
#include "dataset/tum_sequence.h"
#include "feature/extractor.h"
#include "feature/orientation.h"
#include "feature/smooth.h"
#include "match/brief_matcher.h"
#include "synth/plane_view.h"
#include "synth/renderer.h"
#include "synth/scene.h"
#include "synth/trajectory.h"
#include "synth/writer.h"
#include "support/temp_dir.h"

namespace eslam {
namespace {

namespace fs = std::filesystem;
using synth::Intrinsics;

constexpr double kPi = 3.14159265358979323846;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Every regular file under dir, relative, sorted.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

class SynthTest : public ::testing::Test {
 protected:
  static constexpr int kFrames = 6;
  static constexpr uint64_t kSeed = 3;

  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>("synth");
    synth::SequenceOptions o;
    o.frames = kFrames;
    o.seed = kSeed;
    synth::write_sequence(seq(), o);
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static fs::path root() { return dir_->path(); }
  static std::string seq() { return dir_->file("seq"); }
  static std::unique_ptr<test::TempDir> dir_;
};
std::unique_ptr<test::TempDir> SynthTest::dir_;

TEST_F(SynthTest, SameSeedGivesByteIdenticalFilesOtherSeedDiffers) {
  synth::SequenceOptions o;
  o.frames = 3;
  o.seed = 11;
  synth::write_sequence(dir_->file("a"), o);
  synth::write_sequence(dir_->file("b"), o);
  o.seed = 12;
  synth::write_sequence(dir_->file("c"), o);
  const std::vector<std::string> files = files_under(root() / "a");
  ASSERT_EQ(files.size(), 3u * 2 + 5);  // 3 rgb + 3 depth PNGs, 4 lists, settings.yaml
  EXPECT_EQ(files, files_under(root() / "b"));
  for (const std::string& f : files)
    EXPECT_EQ(read_all(root() / "a" / f), read_all(root() / "b" / f)) << f;
  const std::string first_rgb = "rgb/" + synth::frame_stamp(0, 30) + ".png";
  EXPECT_NE(read_all(root() / "a" / first_rgb), read_all(root() / "c" / first_rgb));
  EXPECT_NE(read_all(root() / "a" / "groundtruth.txt"), read_all(root() / "c" / "groundtruth.txt"));
}

TEST_F(SynthTest, StampsAre30HzWithSixDecimals) {
  EXPECT_EQ(synth::frame_stamp(0, 30), "1000000000.000000");
  EXPECT_EQ(synth::frame_stamp(1, 30), "1000000000.033333");
  EXPECT_EQ(synth::frame_stamp(2, 30), "1000000000.066667");
  EXPECT_EQ(synth::frame_stamp(30, 30), "1000000001.000000");
  EXPECT_EQ(synth::frame_stamp(31, 30), "1000000001.033333");
}

TEST_F(SynthTest, LayoutIsTumAndReadsOneToOne) {
  for (const char* list : {"rgb.txt", "depth.txt", "groundtruth.txt"}) {
    const std::vector<std::string> lines = lines_of(fs::path(seq()) / list);
    ASSERT_EQ(lines.size(), 3u + kFrames) << list;
    for (int i = 0; i < 3; ++i) EXPECT_EQ(lines[i][0], '#') << list;
    EXPECT_NE(lines[3][0], '#') << list;
  }
  const std::vector<std::string> assoc = lines_of(fs::path(seq()) / "associations.txt");
  ASSERT_EQ(assoc.size(), static_cast<size_t>(kFrames));
  const std::string s1 = synth::frame_stamp(1, 30);
  EXPECT_EQ(assoc[1], s1 + " rgb/" + s1 + ".png " + s1 + " depth/" + s1 + ".png");

  const TumSequence sequence(seq());
  EXPECT_EQ(sequence.rgb_count(), static_cast<size_t>(kFrames));
  ASSERT_EQ(sequence.frames().size(), static_cast<size_t>(kFrames));
  ASSERT_TRUE(sequence.has_groundtruth());
  ASSERT_EQ(sequence.groundtruth().size(), static_cast<size_t>(kFrames));
  for (int k = 0; k < kFrames; ++k) {
    const RgbdFrameInfo& f = sequence.frames()[k];
    EXPECT_EQ(f.timestamp_text, synth::frame_stamp(k, 30));
    EXPECT_NEAR(f.timestamp, 1e9 + k / 30.0, 1e-6);
    EXPECT_EQ(f.depth_timestamp, f.timestamp);
    EXPECT_EQ(sequence.groundtruth()[k].timestamp, f.timestamp);
    const cv::Mat rgb = cv::imread(f.rgb_path, cv::IMREAD_UNCHANGED);
    const cv::Mat depth = cv::imread(f.depth_path, cv::IMREAD_UNCHANGED);
    EXPECT_EQ(rgb.type(), CV_8UC3);
    EXPECT_EQ(depth.type(), CV_16UC1);
    EXPECT_EQ(rgb.cols, 640);
    EXPECT_EQ(rgb.rows, 480);
    EXPECT_EQ(depth.size(), rgb.size());
  }
}

TEST_F(SynthTest, SettingsLoadAsUndistortedFreiburg1) {
  const Camera c = load_camera_settings(seq() + "/settings.yaml");
  // The preset's intrinsics, size and depth scale, without its distortion.
  const Camera want = camera_preset("freiburg1");
  EXPECT_EQ(std::vector<double>({c.fx, c.fy, c.cx, c.cy, c.depth_factor}),
            std::vector<double>({want.fx, want.fy, want.cx, want.cy, want.depth_factor}));
  EXPECT_FALSE(c.distorted());
  EXPECT_EQ(std::make_pair(c.width, c.height), std::make_pair(want.width, want.height));
}

TEST_F(SynthTest, WrittenDepthIsTheRenderedDepthRounded) {
  const synth::Scene scene = synth::make_room_scene(kSeed);
  synth::TrajectoryOptions t;
  t.frames = kFrames;
  const std::vector<Eigen::Isometry3d> poses = synth::hand_held_trajectory(scene, kSeed, t);
  const TumSequence sequence(seq());
  const int k = kFrames - 1;
  const synth::View view = synth::render_view(scene, synth::freiburg1_intrinsics(), poses[k]);
  const RgbdFrame frame = load_rgbd_frame(sequence.frames()[k], 5000);
  int valid = 0;
  double lo = 1e9, hi = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const double d = view.depth_at(x, y);
      ASSERT_NEAR(frame.depth_m.at<float>(y, x), d, 0.5 / 5000 + 1e-6) << x << "," << y;
      ASSERT_EQ(frame.grey.at(x, y), view.grey.at(x, y));
      valid += d > 0;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  EXPECT_EQ(valid, 640 * 480);  // a closed room: every ray hits
  EXPECT_GT(lo, 0.5);
  EXPECT_LT(hi, 6.5);
}

// A camera at (4, 2.5, 1.5) in an empty room, yawed by `yaw` from +x: the
// wall x = 6 is 2 m ahead; the ray (xn, yn, 1) meets it at camera z
// 2 / (cos yaw + xn sin yaw), independent of yn.
TEST(SynthRender, DepthIsExactOnAKnownWall) {
  synth::SceneOptions options;
  options.min_boxes = options.max_boxes = 0;
  const synth::Scene scene = synth::make_room_scene(5, options);
  ASSERT_TRUE(scene.boxes.empty());
  const Intrinsics cam = synth::freiburg1_intrinsics();
  for (const double yaw_deg : {0.0, 20.0, -15.0}) {
    const double yaw = yaw_deg * kPi / 180;
    Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();
    T_w_c.linear() = synth::look_rotation(yaw, 0, 0);
    T_w_c.translation() = Eigen::Vector3d(4, 2.5, 1.5);
    const synth::View view = synth::render_view(scene, cam, T_w_c);
    for (const auto& [u, v] : std::vector<std::pair<int, int>>{
             {320, 240}, {100, 300}, {600, 200}, {318, 255}, {50, 400}}) {
      const double xn = (u - cam.cx) / cam.fx;
      const double expected = 2.0 / (std::cos(yaw) + xn * std::sin(yaw));
      EXPECT_NEAR(view.depth_at(u, v), expected, 1e-9)
          << "yaw " << yaw_deg << " at " << u << "," << v;
      if (yaw_deg == 0) {
        EXPECT_EQ(std::lround(view.depth_at(u, v) * 5000), 10000);
      }
    }
  }
}

// The 2-D convex hull (monotone chain) of points, as indices.
std::vector<int> hull(const std::vector<Eigen::Vector2d>& p) {
  std::vector<int> idx(p.size());
  for (size_t i = 0; i < p.size(); ++i) idx[i] = static_cast<int>(i);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y());
  });
  auto cross = [&](int o, int a, int b) {
    return (p[a] - p[o]).x() * (p[b] - p[o]).y() - (p[a] - p[o]).y() * (p[b] - p[o]).x();
  };
  std::vector<int> h(2 * idx.size());
  size_t k = 0;
  for (size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (size_t i = idx.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], idx[i - 1]) <= 0) --k;
    h[k++] = idx[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Ground truth as written (groundtruth.txt through TumSequence) projects every
// visible silhouette corner of a box onto a depth edge of the written depth
// map: within 1.5 px there is a pixel at the corner's depth or nearer (the
// box) and one at least 0.1 m farther (what lies behind it).
TEST_F(SynthTest, GroundTruthPutsBoxCornersOnDepthEdges) {
  const synth::Scene scene = synth::make_room_scene(kSeed);
  const TumSequence sequence(seq());
  const Intrinsics cam = synth::freiburg1_intrinsics();
  int checked = 0;
  for (int k = 0; k < kFrames; k += 2) {
    const StampedPose& gt = sequence.groundtruth()[k];
    Eigen::Isometry3d T_w_c = Eigen::Isometry3d::Identity();
    T_w_c.linear() = gt.q.toRotationMatrix();
    T_w_c.translation() = gt.t;
    const RgbdFrame frame = load_rgbd_frame(sequence.frames()[k], 5000);
    for (const synth::Box& box : scene.boxes) {
      std::vector<Eigen::Vector2d> px(8);
      std::vector<double> z(8);
      bool in_front = true;
      for (int c = 0; c < 8; ++c)
        in_front = synth::project(cam, T_w_c, synth::box_corner(box, c), &px[c], &z[c]) && in_front;
      if (!in_front) continue;
      for (const int c : hull(px)) {
        if (synth::box_corner(box, c).z() == 0) continue;  // on the floor: no edge below
        const int u = static_cast<int>(std::lround(px[c].x())),
                  v = static_cast<int>(std::lround(px[c].y()));
        if (u < 3 || v < 3 || u >= 637 || v >= 477) continue;
        double nearest = 1e9, farthest = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const double d = frame.depth_m.at<float>(v + dy, u + dx);
            nearest = std::min(nearest, d);
            farthest = std::max(farthest, d);
          }
        if (nearest < z[c] - 0.15) continue;  // hidden behind another box
        ++checked;
        // The box's own pixels next to the corner may be a little nearer (a
        // face seen at a grazing angle), never farther.
        EXPECT_LE(nearest, z[c] + 0.03)
            << "frame " << k << " corner " << c << " at " << px[c].transpose();
        EXPECT_GT(farthest, z[c] + 0.1)
            << "frame " << k << " corner " << c << " at " << px[c].transpose();
      }
    }
  }
  EXPECT_GE(checked, 3);
  std::cout << "box silhouette corners checked: " << checked << "\n";
}

// The golden extractor finds its 1024 features on every synthetic frame, and
// consecutive frames match: a feature of frame k reprojected into frame k + 1
// with the exact depth and poses lands on a feature of k + 1 (same level,
// within 1.5 px) whose descriptor is close; the nearest-neighbour matches of
// the golden matcher are mostly those.
TEST_F(SynthTest, FeaturesAreFoundAndMatchBetweenConsecutiveFrames) {
  const TumSequence sequence(seq());
  const Intrinsics cam = synth::freiburg1_intrinsics();
  const ExtractorConfig config;
  std::vector<std::vector<Feature>> features;
  std::vector<RgbdFrame> frames;
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 3; ++k) {
    frames.push_back(load_rgbd_frame(sequence.frames()[k], 5000));
    features.push_back(extract_features(frames.back().grey, config));
    EXPECT_EQ(features.back().size(), 1024u) << "frame " << k;
    int strong = 0;
    for (const Feature& f : features.back()) strong += f.strong;
    std::cout << "frame " << k << ": " << features.back().size() << " features, " << strong
              << " at the main threshold\n";
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = sequence.groundtruth()[k].q.toRotationMatrix();
    T.translation() = sequence.groundtruth()[k].t;
    poses.push_back(T);
  }
  for (int k = 0; k + 1 < 3; ++k) {
    const std::vector<Feature>& a = features[k];
    const std::vector<Feature>& b = features[k + 1];
    const Eigen::Isometry3d T_b_a = poses[k + 1].inverse() * poses[k];
    std::vector<int> geometric, correspondence(a.size(), -1);
    std::vector<Eigen::Vector2d> predicted(a.size());  // in frame k + 1, level-0 pixels
    for (size_t i = 0; i < a.size(); ++i) {
      const double s = level_scale(a[i].level);
      const double u = a[i].x * s, v = a[i].y * s;
      const double d = frames[k].depth_m.at<float>(static_cast<int>(std::lround(v)),
                                                   static_cast<int>(std::lround(u)));
      const Eigen::Vector3d p_a((u - cam.cx) / cam.fx * d, (v - cam.cy) / cam.fy * d, d);
      const Eigen::Vector3d p_b = T_b_a * p_a;
      predicted[i] =
          Eigen::Vector2d(cam.fx * p_b.x() / p_b.z() + cam.cx, cam.fy * p_b.y() / p_b.z() + cam.cy);
      const double ub = predicted[i].x() / s, vb = predicted[i].y() / s;
      int best = -1;
      double best_r = 1.5;
      for (size_t j = 0; j < b.size(); ++j) {
        if (b[j].level != a[i].level) continue;
        const double r = std::hypot(b[j].x - ub, b[j].y - vb);
        if (r <= best_r) {
          best_r = r;
          best = static_cast<int>(j);
        }
      }
      if (best < 0) continue;
      correspondence[i] = best;
      geometric.push_back(hamming_distance(a[i].descriptor, b[best].descriptor));
    }
    std::vector<Descriptor> qa, mb;
    for (const Feature& f : a) qa.push_back(f.descriptor);
    for (const Feature& f : b) mb.push_back(f.descriptor);
    const std::vector<MatchResult> nn = match_descriptors(qa, mb);
    // Accepted as ORB-SLAM accepts a match: close, and clearly closer than the second best.
    int accepted = 0, correct = 0;
    std::vector<int> unrelated;
    for (size_t i = 0; i < nn.size(); ++i) {
      unrelated.push_back(hamming_distance(qa[i], mb[(i * 7919 + 13) % mb.size()]));
      if (nn[i].best_distance > 30 || nn[i].best_distance >= 0.8 * nn[i].second_distance) continue;
      ++accepted;
      const Feature& m = b[nn[i].best_index];
      const double sm = level_scale(m.level);
      correct += std::hypot(m.x * sm - predicted[i].x(), m.y * sm - predicted[i].y()) <= 3;
    }
    std::sort(geometric.begin(), geometric.end());
    std::sort(unrelated.begin(), unrelated.end());
    ASSERT_GT(geometric.size(), 300u);
    const int median = geometric[geometric.size() / 2];
    const int p90 = geometric[geometric.size() * 9 / 10];
    std::cout << "frames " << k << "->" << k + 1 << ": " << geometric.size()
              << " reprojected pairs, Hamming median " << median << ", 90% " << p90
              << "; unrelated median " << unrelated[unrelated.size() / 2]
              << "; NN matches <= 30 passing the 0.8 ratio: " << accepted << ", " << correct
              << " within 3 px of the reprojection\n";
    // RS-BRIEF's 256 bits are 8 seed pairs at 32 rotations: unrelated
    // descriptors are nearer than 128 (about 71 on real fr1/rpy frames).
    EXPECT_LE(median, 25);
    EXPECT_GT(unrelated[unrelated.size() / 2], 70);
    EXPECT_GT(accepted, 200);
    EXPECT_GT(correct, 0.9 * accepted);
  }
}

// Distance of the centroid angle to the nearest orientation bin boundary, deg.
double bin_margin_deg(const Moments& m) {
  const double deg = std::atan2(static_cast<double>(m.m01), static_cast<double>(m.m10)) * 180 / kPi;
  const double in_bin = std::fmod(deg + 360 + 5.625, 11.25);  // 0 .. 11.25 within the bin
  return std::min(in_bin, 11.25 - in_bin);
}

// In-plane rotation by k x 11.25 degrees about a corner found in the reference
// view: the feature at the centre keeps its place, its orientation bin moves
// by exactly k and its RS-BRIEF descriptor stays nearly equal; so do the other
// features near the centre whose orientation is not at a bin boundary.
TEST(SynthPlaneView, RsBriefFollowsRotationsByMultiplesOfTheBin) {
  synth::PlaneViewOptions options;
  options.seed = 7;
  const GreyImage reference = synth::render_rotated_plane(options, 320, 240, 0).reference;
  const ExtractorConfig config;
  const std::vector<Feature> ref = extract_features(reference, config);
  const GreyImage smoothed = smooth_image(reference);
  // The centre: the strongest level-0 feature near the middle with a clear orientation.
  int centre = -1;
  for (size_t i = 0; i < ref.size() && centre < 0; ++i)
    if (ref[i].level == 0 && std::hypot(ref[i].x - 320, ref[i].y - 240) < 80 &&
        bin_margin_deg(centroid_moments(smoothed, ref[i].x, ref[i].y)) > 2.5)
      centre = static_cast<int>(i);
  int near_middle = 0;
  for (const Feature& f : ref) near_middle += f.level == 0 && std::hypot(f.x - 320, f.y - 240) < 80;
  ASSERT_GE(centre, 0) << ref.size() << " features, " << near_middle
                       << " at level 0 near the middle";
  const double cx = ref[centre].x, cy = ref[centre].y;
  for (int k = 1; k <= 4; ++k) {
    const double angle = k * 11.25;
    const synth::PlaneViewPair pair = synth::render_rotated_plane(options, cx, cy, angle);
    ASSERT_EQ(pair.reference.pixels, reference.pixels)
        << "the reference must not depend on the centre";
    const std::vector<Feature> rot = extract_features(pair.rotated, config);
    int pairs = 0, shifted = 0, centre_found = 0;
    std::vector<int> same, unrelated;
    for (size_t i = 0; i < ref.size(); ++i) {
      const Feature& f = ref[i];
      if (f.level != 0 || std::hypot(f.x - cx, f.y - cy) > 100) continue;
      if (bin_margin_deg(centroid_moments(smoothed, f.x, f.y)) < 2.5) continue;
      const double a = angle * kPi / 180, dx = f.x - cx, dy = f.y - cy;
      const double ux = cx + std::cos(a) * dx - std::sin(a) * dy,
                   uy = cy + std::sin(a) * dx + std::cos(a) * dy;
      const Feature* g = nullptr;
      for (const Feature& h : rot)
        if (h.level == 0 && std::hypot(h.x - ux, h.y - uy) <= 1.5) g = &h;
      if (g == nullptr) continue;
      ++pairs;
      const bool ok = g->orientation == (f.orientation + k) % 32;
      shifted += ok;
      same.push_back(hamming_distance(f.descriptor, g->descriptor));
      if (static_cast<int>(i) == centre) {
        centre_found = 1;
        EXPECT_TRUE(ok) << "k " << k << ": centre bin " << f.orientation << " -> "
                        << g->orientation;
        EXPECT_LE(same.back(), 35) << "k " << k << ": centre descriptor distance";
      }
    }
    for (size_t i = 0; i < std::min<size_t>(200, rot.size()); ++i)
      unrelated.push_back(
          hamming_distance(ref[i].descriptor, rot[(i * 131 + 17) % rot.size()].descriptor));
    std::sort(same.begin(), same.end());
    std::sort(unrelated.begin(), unrelated.end());
    ASSERT_EQ(centre_found, 1) << "k " << k << ": no feature at the rotation centre";
    ASSERT_GE(pairs, 3) << "k " << k;
    std::cout << "rotation " << angle << " deg: " << pairs << " pairs near the centre, " << shifted
              << " with bin + " << k << "; Hamming median " << same[same.size() / 2] << ", max "
              << same.back() << "; unrelated median " << unrelated[unrelated.size() / 2] << "\n";
    EXPECT_GE(shifted, pairs * 0.75) << "k " << k;
    EXPECT_LE(same[same.size() / 2], 25) << "k " << k;
    EXPECT_GT(unrelated[unrelated.size() / 2], 2 * same[same.size() / 2] + 20) << "k " << k;
  }
}

}  // namespace
}  // namespace eslam
