// Bundle adjustment's cost: its residuals one by one (Ceres autodiff against
// the hand-written Jacobians of slam/analytic_costs.h) and whole adjustments
// of a synthetic map shaped like the fr1/rpy one (docs/performance.md).
//   build/eslam_bench_bundle [google benchmark flags]
// cost/*: one Evaluate with every Jacobian block, mean over 4,096 seeded
// poses and points. adjust/*: adjust_local_map on a copy of the map (the
// copy is not timed): points 1-4 m away, each found by half the key frames it
// projects into, key frames 5 cm and 6 degrees apart, 0.7 px and 1 % depth
// noise, the poses and points disturbed. local_window_10 is MU's local BA
// (40 key frames, the last 10 moving); whole_map_56 the whole-map BA of the
// 250 fr1/rpy frames (final_bundle: 56 key frames, about 1,700 points).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

#include "slam/analytic_costs.h"
#include "slam/local_bundle_adjuster.h"
#include "slam/tracker_config.h"

namespace {

using namespace eslam;
using namespace eslam::slam;

// The freiburg1 intrinsics without distortion.
const Camera kCamera{"synthetic", 640, 480, 517.3, 516.5, 318.6, 255.3};
const Intrinsics kK{kCamera.fx, kCamera.fy, kCamera.cx, kCamera.cy};

struct CostCase {
  Eigen::Vector4d q;
  Eigen::Vector3d t, g;
  Eigen::Vector2d c;
  double sigma, depth;
};

std::vector<CostCase> cost_cases() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<CostCase> out(4096);
  for (CostCase& k : out) {
    const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(unit(rng), axis));
    k.q = q.coeffs();
    k.t = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 0.2;
    const Eigen::Vector3d p_c(unit(rng), unit(rng), 2.5 + 1.5 * unit(rng));
    k.g = q.inverse() * (p_c - k.t);
    k.c = Eigen::Vector2d(320 + 300 * unit(rng), 240 + 220 * unit(rng));
    k.sigma = 1.2;
    k.depth = p_c.z();
  }
  return out;
}

// One cost per case, made by make(case); each iteration evaluates them all.
template <class Make>
void run_costs(benchmark::State& state, Make make) {
  const std::vector<CostCase> cases = cost_cases();
  std::vector<std::unique_ptr<ceres::CostFunction>> costs;
  for (const CostCase& k : cases) costs.emplace_back(make(k));
  double r[3], jq[12], jt[9], jg[9];
  double* jac[3] = {jq, jt, jg};
  for (auto _ : state) {
    for (size_t i = 0; i < cases.size(); ++i) {
      const double* params[3] = {cases[i].q.data(), cases[i].t.data(), cases[i].g.data()};
      costs[i]->Evaluate(params, r, jac);
    }
    benchmark::DoNotOptimize(jq[0]);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(cases.size()));
}

// The map of the header's adjust/* benchmarks, with `keyframes` key frames.
Map make_map(int keyframes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uu(0, 640), uv(0, 480), uz(1.0, 4.0);
  std::normal_distribution<double> px(0, 0.7), small(0, 1);
  std::uniform_int_distribution<int> level(0, 7);
  std::bernoulli_distribution found(0.5);
  std::vector<Pose> truth;
  for (int k = 0; k < keyframes; ++k) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitY()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.05 * k, 0.01 * std::sin(k), 0);
    truth.push_back(T);
  }
  // Points seeded in the views of every fourth key frame, so neighbours share
  // them and far key frames do not.
  Map map;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < keyframes; k += 4)
    for (int i = 0; i < 120; ++i) {
      const double z = uz(rng);
      const Eigen::Vector3d p_c((uu(rng) - kK.cx) / kK.fx * z, (uv(rng) - kK.cy) / kK.fy * z, z);
      points.push_back(truth[static_cast<size_t>(k)] * p_c);
      MapPoint p;
      p.p_w = points.back() + 0.01 * Eigen::Vector3d(small(rng), small(rng), small(rng));
      map.add_point(p);
    }
  for (int k = 0; k < keyframes; ++k) {
    KeyFrame kf;
    kf.frame_index = 4 * k;
    const Pose T_c_w = truth[static_cast<size_t>(k)].inverse();
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p_c = T_c_w * points[i];
      if (p_c.z() < 0.5) continue;
      const Eigen::Vector2d uv(kK.fx * p_c.x() / p_c.z() + kK.cx,
                               kK.fy * p_c.y() / p_c.z() + kK.cy);
      if (uv.x() < 0 || uv.y() < 0 || uv.x() >= 640 || uv.y() >= 480 || !found(rng)) continue;
      const int l = level(rng);
      const double sigma = std::pow(1.2, l);
      kf.observations.push_back({map.points()[i].id, uv + sigma * Eigen::Vector2d(px(rng), px(rng)),
                                 sigma, p_c.z() * (1 + 0.01 * small(rng)), l});
    }
    kf.T_w_c = truth[static_cast<size_t>(k)];
    if (k > 0) {
      kf.T_w_c.translation() += 0.01 * Eigen::Vector3d(small(rng), small(rng), small(rng));
      kf.T_w_c.linear() =
          kf.T_w_c.linear() *
          Eigen::AngleAxisd(0.005 * small(rng), Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    map.add_keyframe(kf);
  }
  return map;
}

void run_adjust(benchmark::State& state, int keyframes, const LocalBundleConfig& config) {
  const Map map = make_map(keyframes);
  LocalBundleStats stats;
  for (auto _ : state) {
    state.PauseTiming();
    Map copy = map;
    state.ResumeTiming();
    stats = adjust_local_map(copy, kCamera, config);
  }
  state.counters["observations"] = stats.observations;
  state.counters["points"] = stats.points;
}

void register_all() {
  const auto reg = [](const char* name, auto fn) {
    benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kMicrosecond);
  };
  const double fx_b = kK.fx * 0.08;
  reg("cost/point_observation/autodiff", [fx_b](benchmark::State& st) {
    run_costs(st, [fx_b](const CostCase& k) {
      return PointObservationError::Create(k.c, k.depth, k.sigma, kK, fx_b);
    });
  });
  reg("cost/point_observation/analytic", [fx_b](benchmark::State& st) {
    run_costs(st, [fx_b](const CostCase& k) {
      return new AnalyticPointObservationError(k.c, k.depth, k.sigma, kK, fx_b);
    });
  });
  reg("adjust/local_window_10",
      [](benchmark::State& st) { run_adjust(st, 40, TrackerConfig{}.bundle); });
  reg("adjust/whole_map_56", [](benchmark::State& st) {
    LocalBundleConfig whole = TrackerConfig{}.final_bundle;
    whole.window = 56;
    run_adjust(st, 56, whole);
  });
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
