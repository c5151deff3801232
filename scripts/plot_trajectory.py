#!/usr/bin/python3
"""Plots an estimated camera trajectory against the TUM ground truth.

    python3 scripts/plot_trajectory.py --gt groundtruth.txt --est trajectory.txt --out DIR [--title T]

Both files are in the TUM format, 'timestamp tx ty tz qx qy qz qw' per line
(T_w_c), '#' comments. As TUM's evaluate_ate.py and `eslam eval` do it, the
estimate's stamps are paired with the ground truth's (greedily by the smallest
difference, below --max-difference, 0.02 s by default), the estimated positions
are aligned to the ground truth by the rigid motion without scale that
minimises the squared distances (Horn / Umeyama), and the ATE RMSE is printed.

Writes DIR/trajectory_top.png (the plane with the most motion), DIR/trajectory_xyz.png
(x, y, z against time; our layout: the paper's Fig. 9 shows a piece of a fr1/desk trajectory) and DIR/translation_error.png
(the position error of every pair after the alignment). Needs python3-matplotlib
(Debian; `make setup` installs it). Exits non-zero with a message for a missing
or malformed file.
"""

import argparse
import bisect
import math
import os
import sys


class InputError(Exception):
    """A problem with the user's files or options: reported in one line."""


def read_trajectory(path):
    """[(stamp, (tx, ty, tz))] in file order; separators: spaces, tabs or commas."""
    if not os.path.isfile(path):
        raise InputError(f"cannot open {path}: no such file")
    poses = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, start=1):
            text = line.replace(",", " ").strip()
            if not text or text.startswith("#"):
                continue
            fields = text.split()
            try:
                values = [float(x) for x in fields]
            except ValueError:
                values = []
            if len(values) != 8 or not all(math.isfinite(v) for v in values):
                raise InputError(f"{path}:{number}: expected 8 numbers "
                                 f"'timestamp tx ty tz qx qy qz qw', got '{line.strip()}'")
            norm = math.sqrt(sum(v * v for v in values[4:8]))
            if abs(norm - 1) > 0.01:
                raise InputError(f"{path}:{number}: quaternion norm {norm:.4f} is not 1")
            poses.append((values[0], tuple(values[1:4])))
    if not poses:
        raise InputError(f"{path}: no poses (only comments or blank lines)")
    return poses


def associate(first, second, max_difference):
    """TUM associate.py, offset 0: index pairs sorted by the first list's stamp."""
    order_b = sorted(range(len(second)), key=lambda j: second[j])
    sorted_b = [second[j] for j in order_b]

    candidates = []
    for i, a in enumerate(first):
        lo = bisect.bisect_left(sorted_b, a - 2 * max_difference)
        hi = bisect.bisect_right(sorted_b, a + 2 * max_difference)
        for k in range(lo, hi):
            j = order_b[k]
            diff = abs(a - second[j])
            if diff < max_difference:
                candidates.append((diff, a, second[j], i, j))
    candidates.sort()
    used_a, used_b, pairs = set(), set(), []
    for _, _, _, i, j in candidates:
        if i in used_a or j in used_b:
            continue
        used_a.add(i)
        used_b.add(j)
        pairs.append((i, j))
    pairs.sort(key=lambda p: (first[p[0]], p[0]))
    return pairs


def align_rigid(est, gt, np):
    """R, t minimising sum |R est_i + t - gt_i|^2 (Umeyama 1991, no scale). est, gt: 3 x n."""
    mu_est = est.mean(axis=1, keepdims=True)
    mu_gt = gt.mean(axis=1, keepdims=True)
    cov = (gt - mu_gt) @ (est - mu_est).T / est.shape[1]
    u, _, vt = np.linalg.svd(cov)
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2, 2] = -1
    rotation = u @ s @ vt
    return rotation, mu_gt - rotation @ mu_est


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gt", required=True, help="ground truth, TUM format (groundtruth.txt)")
    parser.add_argument("--est", required=True, help="estimated trajectory, TUM format")
    parser.add_argument("--out", required=True, help="folder for the PNGs (created)")
    parser.add_argument("--title", default=None, help="title of the figures (default: the estimate's file name)")
    parser.add_argument("--max-difference", type=float, default=0.02,
                        help="stamp pairing window in seconds (default 0.02, as evaluate_ate.py)")
    args = parser.parse_args(argv)
    if not args.max_difference > 0:
        raise InputError(f"--max-difference must be > 0 s, not {args.max_difference}")

    gt = read_trajectory(args.gt)
    est = read_trajectory(args.est)
    pairs = associate([s for s, _ in gt], [s for s, _ in est], args.max_difference)
    if not pairs:
        raise InputError(f"no estimate stamp of {args.est} is within {args.max_difference} s of a "
                         f"ground-truth stamp of {args.gt}: wrong files, or other time stamps?")
    try:
        import numpy as np
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise InputError(f"{e}: install python3-matplotlib (apt-get install python3-matplotlib, or "
                         f"make setup); it serves /usr/bin/python3, and this is {sys.executable}")

    p_gt = np.array([gt[i][1] for i, _ in pairs]).T
    p_est = np.array([est[j][1] for _, j in pairs]).T
    stamps = np.array([gt[i][0] for i, _ in pairs])
    rotation, translation = align_rigid(p_est, p_gt, np)
    aligned = rotation @ p_est + translation
    errors = np.linalg.norm(aligned - p_gt, axis=0)
    rmse = math.sqrt(float(np.mean(errors ** 2)))

    os.makedirs(args.out, exist_ok=True)
    title = args.title or os.path.basename(args.est)
    t = stamps - stamps[0]
    names = ["x", "y", "z"]

    # Top view: the two axes along which the ground truth moves the most.
    spread = p_gt.std(axis=1)
    a, b = sorted(sorted(range(3), key=lambda k: -spread[k])[:2])
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(p_gt[a], p_gt[b], "k-", label="ground truth")
    ax.plot(aligned[a], aligned[b], "r-", label="estimate (aligned)")
    ax.plot(p_gt[a][0], p_gt[b][0], "ko", label="start")
    ax.set_xlabel(f"{names[a]} [m]")
    ax.set_ylabel(f"{names[b]} [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"{title}: {names[a]}-{names[b]} plane (most motion), ATE RMSE {rmse:.4f} m")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "trajectory_top.png"), dpi=120)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for k, ax in enumerate(axes):
        ax.plot(t, p_gt[k], "k-", label="ground truth")
        ax.plot(t, aligned[k], "r-", label="estimate (aligned)")
        ax.set_ylabel(f"{names[k]} [m]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best")
    axes[0].set_title(f"{title}: position against time")
    axes[-1].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "trajectory_xyz.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, errors, "b-")
    ax.axhline(rmse, color="r", linestyle="--", label=f"RMSE {rmse:.4f} m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("translation error [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(f"{title}: position error after rigid alignment")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "translation_error.png"), dpi=120)
    plt.close(fig)

    print(f"ate.pairs: {len(pairs)}")
    print(f"ate.mean_m: {float(np.mean(errors)):.6f}")
    print(f"ate.median_m: {float(np.median(errors)):.6f}")
    print(f"ate.max_m: {float(np.max(errors)):.6f}")
    print(f"plots: {os.path.join(args.out, 'trajectory_top.png')} trajectory_xyz.png translation_error.png")
    print(f"ate_rmse_m: {rmse:.6f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(f"plot_trajectory.py: error: {e}", file=sys.stderr)
        sys.exit(1)
    except OSError as e:
        print(f"plot_trajectory.py: error: {e}", file=sys.stderr)
        sys.exit(1)
