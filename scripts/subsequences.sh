#!/usr/bin/env bash
# Cuts a TUM RGB-D sequence into variants that share its images and ground
# truth (symbolic links, nothing copied), to judge a SLAM change on more than one
# run of the same frames (docs/accuracy.md, "variants"):
#
#   scripts/subsequences.sh [--held-out] SEQUENCE_DIR OUT_DIR
#
# makes OUT_DIR/NAME_V for V in
#   even, odd          every second frame (half the frame rate, twice the motion)
#   from25, from50, from100, to150   a later start or an earlier end
# or, with --held-out, the six cuts kept out of every choice of a rule and
# used only to check it afterwards:
#   from10, from75, from150, to100, to200   other starts and ends
#   third              every third frame (a third of the frame rate)
# where NAME is the sequence folder's name (so `eslam run` still finds its
# camera). Each variant has its own rgb.txt; depth.txt, groundtruth.txt and
# the rgb/ and depth/ folders are links to SEQUENCE_DIR's.
set -euo pipefail

die() {
  echo "subsequences.sh: error: $*" >&2
  exit 1
}

variants="even odd from25 from50 from100 to150"
if [[ "${1:-}" == "--held-out" ]]; then
  variants="from10 from75 from150 to100 to200 third"
  shift
fi
[[ $# -eq 2 ]] || die "usage: scripts/subsequences.sh [--held-out] SEQUENCE_DIR OUT_DIR"
src=$(cd "$1" 2>/dev/null && pwd) || die "no such folder: $1"
out=$2
for f in rgb.txt depth.txt groundtruth.txt; do
  [[ -f "$src/$f" ]] || die "$src has no $f: not a TUM RGB-D sequence"
done
[[ -d "$src/rgb" && -d "$src/depth" ]] || die "$src has no rgb/ or depth/ folder"
name=$(basename "$src")
mkdir -p "$out"

for v in $variants; do
  d="$out/${name}_$v"
  rm -rf "$d"
  mkdir -p "$d"
  ln -s "$src/rgb" "$d/rgb"
  ln -s "$src/depth" "$d/depth"
  ln -s "$src/depth.txt" "$d/depth.txt"
  ln -s "$src/groundtruth.txt" "$d/groundtruth.txt"
  {
    grep '^#' "$src/rgb.txt" || true
    grep -v '^#' "$src/rgb.txt" | awk -v v="$v" '
      { n = NR - 1 }
      (v == "even" && n % 2 == 0) || (v == "odd" && n % 2 == 1) ||
      (v == "from25" && n >= 25) || (v == "from50" && n >= 50) ||
      (v == "from100" && n >= 100) || (v == "to150" && n < 150) ||
      (v == "from10" && n >= 10) || (v == "from75" && n >= 75) ||
      (v == "from150" && n >= 150) || (v == "to100" && n < 100) ||
      (v == "to200" && n < 200) || (v == "third" && n % 3 == 0)'
  } >"$d/rgb.txt"
  frames=$(grep -vc '^#' "$d/rgb.txt" || true)
  [[ "$frames" -gt 0 ]] || die "variant $v of $src has no frames"
  echo "$d $frames"
done
