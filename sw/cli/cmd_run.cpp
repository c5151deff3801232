// eslam run: the whole SLAM on a TUM RGB-D sequence (paper Fig. 1 and 7):
// FE and FM through a front end, PE, PO and, on key frames, MU on the host.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "camera/camera.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "cli/output.h"
#include "dataset/tum_sequence.h"
#include "eval/trajectory.h"
#include "slam/front_end.h"
#include "slam/runner.h"
#include "slam/stopwatch.h"
#include "slam/tum_frame_source.h"
#include "board/fpga_front_end.h"
#include "sim/rtl_front_end.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam run --dataset DIR [--backend golden|rtl|fpga|opencv] [--descriptor rsbrief|orb]\n"
    "                 [--frames N] [--out FILE] [--settings FILE.yaml] [--no-pipeline]\n"
    "                 [--ba-window K] [--no-final-ba] [--tiled-fm] [--strict]\n"
    "\n"
    "Tracks the camera through the TUM RGB-D sequence in DIR (rgb.txt, depth.txt):\n"
    "feature extraction (FE) and matching (FM) by the front end, pose estimation\n"
    "(PE: PnP + RANSAC; a rolling-shutter camera's features first moved to its\n"
    "middle row's time with the motion model's rotation rate, Camera.readout_s),\n"
    "pose optimisation (PO: Levenberg-Marquardt, Ceres) and,\n"
    "on key frames, map updating (MU, with a local bundle adjustment of the last\n"
    "key frames and their points); after the last frame, one bundle adjustment of\n"
    "every key frame of the map and its points. FE of the next frame runs beside\n"
    "PE, PO and MU of this one (a second thread) unless --no-pipeline, and FM\n"
    "follows MU: one matcher run a frame; the trajectory is the same either way.\n"
    "\n"
    "  --dataset DIR       TUM sequence folder\n"
    "  --backend B         golden (the bit-exact model; default), rtl (the verilated\n"
    "                      accelerator through the driver: the golden trajectory, plus\n"
    "                      its cycles; about 6 s a frame), fpga (the accelerator on a\n"
    "                      Zynq board through UIO and u-dma-buf, docs/fpga.md) or\n"
    "                      opencv (cv::ORB and brute-force matching)\n"
    "  --descriptor D      rsbrief (the paper's, default) or orb (steered BRIEF);\n"
    "                      golden back end only\n"
    "  --frames N          the first N frames (default: all)\n"
    "  --out FILE          the trajectory there instead of standard output\n"
    "  --settings F.yaml   ORB-SLAM-style camera settings (default: DIR/settings.yaml\n"
    "                      when there is one, as `eslam synth` writes, else the TUM\n"
    "                      preset the folder name tells, e.g. freiburg1, whose\n"
    "                      rolling shutter reads out in 17 ms (a copy of\n"
    "                      config/TUM1.yaml with Camera.readout_s: 0 treats it as\n"
    "                      a global shutter)\n"
    "  --no-pipeline       run the stages one after the other\n"
    "  --ba-window K       key frames whose poses local BA refines (default 10;\n"
    "                      0: no local BA)\n"
    "  --no-final-ba       no bundle adjustment of the whole map after the last\n"
    "                      frame: each frame's pose is then as tracking and local\n"
    "                      BA left it\n"
    "  --tiled-fm          FM as one matcher run per 80-pixel tile and pyramid level\n"
    "                      (about 190 a frame) instead of the one guided run a\n"
    "                      frame (docs/spec.md 9.1: each feature against the map\n"
    "                      points predicted in its window, at most 1024 of them,\n"
    "                      the most often found first); opencv always uses tiles\n"
    "  --strict            stop at the first frame whose files are bad (see below),\n"
    "                      after writing the trajectory of the frames before it,\n"
    "                      and exit 1\n"
    "\n"
    "A frame whose files are bad (an RGB or depth image missing, corrupt or\n"
    "truncated, an 8-bit depth map, an RGB image of another size than the\n"
    "camera's, a depth image of another size than its RGB image) is skipped with\n"
    "a warning naming the file: it has no pose, and the summary lists it. Errors\n"
    "that are not about one frame (no DIR, no rgb.txt, no frames, a bad camera,\n"
    "every frame bad) stop the run.\n"
    "\n"
    "Output: the trajectory in TUM format, one line per frame (T_w_c, each frame\n"
    "held to its reference key frame as local BA and the final bundle adjustment\n"
    "left it, as ORB-SLAM writes it:\n"
    "'timestamp tx ty tz qx qy qz qw'; a skipped frame has none); progress,\n"
    "warnings, the skipped frames and a table of mean milliseconds per stage\n"
    "for normal and key frames on standard error; with the rtl and fpga back\n"
    "ends also the accelerator's cycles, runs and register accesses per frame.\n";

void print_trajectory(std::ostream& os, const std::vector<StampedPose>& poses) {
  os << "# timestamp tx ty tz qx qy qz qw (T_w_c), eslam run\n";
  os << std::fixed << std::setprecision(7);
  for (const StampedPose& p : poses) {
    os << p.timestamp_text << ' ' << p.t.x() << ' ' << p.t.y() << ' ' << p.t.z() << ' ' << p.q.x()
       << ' ' << p.q.y() << ' ' << p.q.z() << ' ' << p.q.w() << '\n';
  }
}

void print_summary(std::ostream& os, const slam::RunResult& run, const std::string& front_end,
                   bool pipeline) {
  const slam::StageSummary normal = slam::summarize(run.frames, false);
  const slam::StageSummary key = slam::summarize(run.frames, true);
  int tracked = 0, relocalised = 0, lost = 0;
  for (const slam::FrameResult& f : run.frames) {
    tracked += f.state == slam::TrackState::kTracked ? 1 : 0;
    relocalised += f.state == slam::TrackState::kRelocalised ? 1 : 0;
    lost += f.state == slam::TrackState::kLost ? 1 : 0;
  }
  const size_t handled = run.frames.size() + run.skipped.size();
  os << std::fixed << std::setprecision(2);
  os << "\nfront end " << front_end << ", pipeline " << (pipeline ? "on" : "off") << ": "
     << handled << " frames (" << tracked << " tracked, " << relocalised << " relocalised, "
     << lost << " lost";
  if (!run.skipped.empty()) os << ", " << run.skipped.size() << " skipped: bad files, no pose";
  os << "), map " << (run.frames.empty() ? 0 : run.frames.back().map_points) << " points\n";
  for (const slam::FrameResult& f : run.skipped) os << "  " << f.warning << '\n';
  os << "stage           N-frame ms   K-frame ms\n";
  const auto row = [&](const std::string& name, double n, double k) {
    os << std::left << std::setw(14) << name << std::right << std::setw(12) << n << std::setw(13)
       << k << '\n';
  };
  for (int s = 0; s < slam::kStages; ++s) row(slam::stage_name(s), normal.ms[s], key.ms[s]);
  row("PE+PO+MU", normal.ms[slam::kPe] + normal.ms[slam::kPo] + normal.ms[slam::kMu],
      key.ms[slam::kPe] + key.ms[slam::kPo] + key.ms[slam::kMu]);
  os << std::left << std::setw(14) << "frames" << std::right << std::setw(12) << normal.frames
     << std::setw(13) << key.frames << '\n';
  const slam::LocalBundleStats& ba = run.final_bundle;
  if (ba.keyframes > 0)
    os << "final bundle adjustment: " << ba.keyframes << " key frames (" << ba.fixed_keyframes
       << " held), " << ba.points << " points, " << ba.observations << " observations ("
       << ba.outliers << " removed as outliers), " << run.final_bundle_ms << " ms\n";
  const double fps = run.wall_s > 0 ? handled / run.wall_s : 0;
  os << "frame rate: " << fps << " fps (" << handled << " frames in " << run.wall_s
     << " s, loading included)\n";
}

// The median of the calls' cycles (the upper one of an even count); 0 for none.
uint64_t median_of(std::vector<uint32_t> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

const char* run_help() { return kHelp; }

int run_run(const std::vector<std::string>& words) {
  const Args args("run", words,
                  {{"dataset", true},
                   {"backend", true},
                   {"descriptor", true},
                   {"frames", true},
                   {"out", true},
                   {"settings", true},
                   {"no-pipeline", false},
                   {"ba-window", true},
                   {"no-final-ba", false},
                   {"tiled-fm", false},
                   {"strict", false}});
  const std::string dir = args.require("dataset");
  const std::string backend =
      args.get_choice("backend", "golden", {"golden", "rtl", "fpga", "opencv"});
  const std::string descriptor = args.get_choice("descriptor", "rsbrief", {"rsbrief", "orb"});
  if (backend == "opencv" && args.has("descriptor"))
    throw UsageError("--descriptor is for the golden back end; opencv uses cv::ORB's own");
  if ((backend == "rtl" || backend == "fpga") && descriptor != "rsbrief")
    throw UsageError("the accelerator computes RS-BRIEF only: drop --descriptor orb");
  const int limit = args.get_int("frames", 0, 1, 1 << 30);
  const bool pipeline = !args.has("no-pipeline");
  slam::TrackerConfig tracker;
  tracker.bundle.window = args.get_int("ba-window", tracker.bundle.window, 0, 1000);
  tracker.final_bundle_enabled = !args.has("no-final-ba");
  if (args.has("tiled-fm") || backend == "opencv") slam::use_tiled_fm(tracker);

  const TumSequence sequence(dir);
  const std::string own_settings = dir + "/settings.yaml";
  const Camera camera = args.has("settings")         ? load_camera_settings(*args.get("settings"))
                        : std::ifstream(own_settings) ? load_camera_settings(own_settings)
                                                      : camera_for_sequence(sequence);
  ExtractorConfig extractor;
  extractor.descriptor =
      descriptor == "orb" ? DescriptorKind::kSteeredBrief : DescriptorKind::kRsBrief;
  std::unique_ptr<slam::FrontEnd> front_end;
  if (backend == "rtl") {
    front_end = std::make_unique<sim::RtlFrontEnd>(extractor, sim::RtlOptions{});
  } else if (backend == "fpga") {
    front_end = std::make_unique<board::FpgaFrontEnd>(extractor, board::BoardOptions{});
  } else {
    front_end = slam::make_front_end(backend, extractor);
  }
  slam::TumFrameSource source(sequence, camera, static_cast<size_t>(limit));
  if (source.size() == 0) throw std::runtime_error(dir + " has no RGB frame with depth");
  Output out(args.get("out"));  // opened first: a bad path fails before the run

  slam::RunOptions options;
  options.pipeline = pipeline;
  options.strict = args.has("strict");
  slam::Stopwatch clock;
  double shown_s = 0;  // when progress was last shown
  options.on_frame = [&](const slam::FrameResult& f, size_t done, size_t total) {
    if (!f.warning.empty()) std::cerr << "\nwarning: " << f.warning << "\n";
    const double s = clock.ms() / 1000.0;
    // Every 10th frame, and at least once a second for slow back ends (rtl).
    if (done % 10 != 0 && done != total && s - shown_s < 1.0) return;
    shown_s = s;
    const double fps = s > 0 ? done / s : 0;
    const double eta = fps > 0 ? (total - done) / fps : 0;
    std::ostringstream line;
    line << "\rframe " << done << "/" << total << "  " << std::fixed << std::setprecision(1) << fps
         << " fps  ETA " << eta << " s   ";
    std::cerr << line.str() << std::flush;
  };
  const slam::RunResult run =
      slam::run_slam(source, *front_end, camera, tracker, options);
  std::cerr << "\n";
  if (run.frames.empty() && run.stopped.empty())
    throw std::runtime_error("none of the " + std::to_string(run.skipped.size()) + " frames of " +
                             dir + " could be used (each was skipped, see the warnings): " +
                             "nothing to track");

  // The trajectory so far is written also when --strict stopped the run.
  const std::vector<StampedPose> poses = slam::trajectory_of(run);
  if (args.get("out")) {
    write_trajectory(*args.get("out"), poses);
  } else {
    print_trajectory(out.stream(), poses);
    out.close();
  }
  print_summary(std::cerr, run, front_end->name(), pipeline);
  const slam::CycleTotals cycles = front_end->cycle_totals();
  if (cycles.fe_calls > 0) {
    const double fe = static_cast<double>(cycles.fe_cycles) / cycles.fe_calls;
    const double fm = cycles.fm_calls ? static_cast<double>(cycles.fm_cycles) / cycles.fm_calls : 0;
    const double frames = static_cast<double>(run.frames.size());
    const double per_frame = (cycles.fe_cycles + cycles.fm_cycles) / frames;
    std::cerr << std::fixed << std::setprecision(0) << "accelerator: FE " << fe
              << " cycles a call (" << std::setprecision(2) << fe / 1e5 << " ms at 100 MHz), FM "
              << std::setprecision(0) << fm << " cycles a call (" << std::setprecision(2)
              << fm / 1e5 << " ms), " << std::setprecision(0) << per_frame << " cycles a frame ("
              << std::setprecision(2) << per_frame / 1e5 << " ms at 100 MHz: "
              << std::setprecision(1) << (per_frame > 0 ? 1e8 / per_frame : 0)
              << " frames/s for FE+FM)\n"
              << std::setprecision(1) << "accelerator runs a frame: FE " << cycles.fe_calls / frames
              << ", FM " << cycles.fm_calls / frames << "; FM " << std::setprecision(0)
              << cycles.fm_cycles / frames << " cycles a frame (a call's median "
              << median_of(cycles.fm_call_cycles) << "); " << cycles.register_accesses / frames
              << " register accesses a frame (and " << cycles.status_polls / frames
              << " status polls while waiting)\n";
  }
  if (!run.stopped.empty())
    throw std::runtime_error(run.stopped + " (--strict: stopped there; the trajectory of the " +
                             std::to_string(run.frames.size()) + " frames before it was written" +
                             (args.get("out") ? " to " + *args.get("out") : "") + ")");
  return 0;
}

}  // namespace eslam::cli
