// eslam eval: how far an estimated trajectory is from the ground truth, with
// the rules of TUM's evaluate_ate.py and evaluate_rpe.py (sw/eval/).
#include <iomanip>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "common/parse_number.h"
#include "eval/ate.h"
#include "eval/rpe.h"
#include "eval/trajectory.h"

namespace eslam::cli {
namespace {

constexpr const char* kHelp =
    "usage: eslam eval --gt GROUNDTRUTH.txt --est TRAJECTORY.txt [--delta S]\n"
    "                  [--max-difference S]\n"
    "\n"
    "Scores an estimated camera trajectory against the ground truth. Both files\n"
    "are in the TUM format, 'timestamp tx ty tz qx qy qz qw' per line (T_w_c),\n"
    "'#' comments.\n"
    "\n"
    "  ATE  absolute trajectory error (evaluate_ate.py): estimate and ground-truth\n"
    "       stamps paired within --max-difference, the estimate aligned to the\n"
    "       ground truth by a rigid motion (no scale), position error per pair\n"
    "  RPE  relative pose error over --delta seconds (evaluate_rpe.py with\n"
    "       --fixed_delta): E = (G_i^-1 G_j)^-1 (P_i^-1 P_j), t_j closest to t_i + delta\n"
    "\n"
    "  --gt FILE             ground truth (a sequence's groundtruth.txt)\n"
    "  --est FILE            the estimated trajectory\n"
    "  --delta S             RPE time step in seconds (default 1)\n"
    "  --max-difference S    ATE stamp pairing window in seconds (default 0.02)\n"
    "\n"
    "Output: 'key: value' lines, metres and degrees; the last line is\n"
    "  ate_rmse_m: X\n";

double get_seconds(const Args& args, const std::string& name, double fallback) {
  const auto v = args.get(name);
  if (!v) return fallback;
  double x = 0;
  if (!parse_finite_double(*v, x) || x <= 0)
    throw UsageError("--" + name + " takes a positive number of seconds, not '" + *v + "'");
  return x;
}

}  // namespace

const char* eval_help() { return kHelp; }

int run_eval(const std::vector<std::string>& words) {
  const Args args(
      "eval", words,
      {{"gt", true}, {"est", true}, {"delta", true}, {"max-difference", true}});
  const std::string gt_path = args.require("gt");
  const std::string est_path = args.require("est");
  AteOptions ate_options;
  ate_options.max_difference = get_seconds(args, "max-difference", ate_options.max_difference);
  RpeOptions rpe_options;
  rpe_options.delta_s = get_seconds(args, "delta", rpe_options.delta_s);

  const std::vector<StampedPose> gt = read_trajectory(gt_path);
  const std::vector<StampedPose> est = read_trajectory(est_path);
  const AteResult ate = compute_ate(gt, est, ate_options);
  const RpeResult rpe = compute_rpe(gt, est, rpe_options);

  std::ostream& out = std::cout;
  out << "# eslam eval: " << est_path << " (" << est.size() << " poses) against " << gt_path << " ("
      << gt.size() << " poses)\n";
  out << std::fixed << std::setprecision(6);
  out << "ate.pairs: " << ate.count << "\n"
      << "ate.rmse_m: " << ate.rmse << "\n"
      << "ate.mean_m: " << ate.mean << "\n"
      << "ate.median_m: " << ate.median << "\n"
      << "ate.max_m: " << ate.max << "\n";
  out << "rpe.delta_s: " << rpe_options.delta_s << "\n"
      << "rpe.pairs: " << rpe.pairs << "\n";
  if (rpe.pairs == 0) {
    out << "# rpe: no pose pair " << rpe_options.delta_s
        << " s apart with ground truth at both ends (the estimate is too short)\n";
  } else {
    out << "rpe.trans_rmse_m: " << rpe.translation_m.rmse << "\n"
        << "rpe.trans_mean_m: " << rpe.translation_m.mean << "\n"
        << "rpe.rot_rmse_deg: " << rpe.rotation_deg.rmse << "\n"
        << "rpe.rot_mean_deg: " << rpe.rotation_deg.mean << "\n";
  }
  out << "ate_rmse_m: " << ate.rmse << "\n";
  out.flush();
  if (!out) throw std::runtime_error("write failed: stdout");
  return 0;
}

}  // namespace eslam::cli
