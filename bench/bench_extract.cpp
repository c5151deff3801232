// Golden-model extraction time per 640x480 frame against cv::ORB (1000
// features) on the same real fr1/rpy frames, single thread, Release build.
//   build/eslam_bench [--frames N] [google benchmark flags]
// Registers one benchmark per frame and method, then prints the per-frame
// ratio golden / cv::ORB and its median (the bar of docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "bench/bench_frames.h"
#include "feature/extractor.h"
#include "io/data_root.h"
#include "io/image_io.h"

namespace {

struct Frame {
  std::string name;
  eslam::GreyImage grey;
  cv::Mat mat;
};

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const std::string name = r.benchmark_name();
      const auto slash = name.find('/');
      times_[name.substr(slash + 1)][name.substr(0, slash)] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::vector<double> ratios, golden, orb;
    for (const auto& [frame, t] : times_) {
      if (!t.count("golden_extract") || !t.count("cv_orb_1000")) continue;
      golden.push_back(t.at("golden_extract"));
      orb.push_back(t.at("cv_orb_1000"));
      ratios.push_back(t.at("golden_extract") / t.at("cv_orb_1000"));
    }
    if (ratios.empty()) return;
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    };
    std::cout << "frames: " << ratios.size() << ", golden median: " << median(golden)
              << " ms, cv::ORB median: " << median(orb)
              << " ms, ratio golden/cv::ORB median: " << median(ratios)
              << " (min " << *std::min_element(ratios.begin(), ratios.end()) << ", max "
              << *std::max_element(ratios.begin(), ratios.end()) << ")\n";
  }

 private:
  std::map<std::string, std::map<std::string, double>> times_;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  const int frames_wanted = eslam::bench::take_frames_flag(argc, argv, 25, rest);
  cv::setNumThreads(1);
  const std::string seq = eslam::sequence_dir("rgbd_dataset_freiburg1_rpy");
  const std::vector<std::string> paths = eslam::bench::spaced_frames(seq, frames_wanted);
  if (paths.empty()) {
    std::cerr << "eslam_bench: no frames under " << seq << "/rgb (set ESLAM_DATA)\n";
    return 1;
  }
  static std::vector<Frame> frames;
  for (const std::string& p : paths) {
    Frame f;
    f.name = p.substr(p.find_last_of('/') + 1);
    f.grey = eslam::load_grey_image(p);
    cv::cvtColor(cv::imread(p, cv::IMREAD_COLOR), f.mat, cv::COLOR_BGR2GRAY);
    frames.push_back(std::move(f));
  }
  for (const Frame& f : frames) {
    benchmark::RegisterBenchmark(("golden_extract/" + f.name).c_str(), [&f](benchmark::State& st) {
      const eslam::ExtractorConfig cfg;
      for (auto _ : st) benchmark::DoNotOptimize(eslam::extract_features(f.grey, cfg));
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("cv_orb_1000/" + f.name).c_str(), [&f](benchmark::State& st) {
      cv::Ptr<cv::ORB> orb = cv::ORB::create(1000);
      std::vector<cv::KeyPoint> kps;
      cv::Mat desc;
      for (auto _ : st) {
        orb->detectAndCompute(f.mat, cv::noArray(), kps, desc);
        benchmark::DoNotOptimize(desc.data);
      }
    })->Unit(benchmark::kMillisecond);
  }
  int rargc = static_cast<int>(rest.size());
  benchmark::Initialize(&rargc, rest.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
