#!/usr/bin/env bash
# Downloads one TUM RGB-D sequence (Sturm et al., IROS 2012; CC BY 4.0) from the
# official server and unpacks it, for users with internet access.
#
#   scripts/get-tum.sh [--dry-run] SEQUENCE [DEST]
#
# SEQUENCE: rgbd_dataset_freiburgN_NAME, freiburgN_NAME, frN_NAME or frN/NAME
#   (N = 1, 2 or 3). The paper's five: fr1/xyz fr1/desk fr1/room fr2/xyz fr2/rpy.
# DEST: the folder that receives DEST/rgbd_dataset_freiburgN_NAME/ (default
#   $ESLAM_DATA when set, else ./data/tum). Never unpack into the repository's
#   tracked tree.
# --dry-run: print the URL and the destination, download nothing.
set -euo pipefail

readonly BASE_URL="${TUM_BASE_URL:-https://cvg.cit.tum.de/rgbd/dataset}"
readonly PAPER_SEQUENCES="fr1/xyz fr1/desk fr1/room fr2/xyz fr2/rpy"

die() {
  echo "get-tum.sh: error: $*" >&2
  exit 1
}

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'
}

dry_run=0
args=()
for a in "$@"; do
  case "$a" in
    --dry-run) dry_run=1 ;;
    -h | --help) usage; exit 0 ;;
    -*) echo "get-tum.sh: unknown option '$a'" >&2; usage >&2; exit 2 ;;
    *) args+=("$a") ;;
  esac
done
if [[ ${#args[@]} -lt 1 || ${#args[@]} -gt 2 ]]; then
  usage >&2
  exit 2
fi

# The canonical name rgbd_dataset_freiburgN_NAME.
spec="${args[0]}"
spec="${spec%/}"
spec="${spec%.tgz}"
case "$spec" in
  rgbd_dataset_freiburg[123]_*) name="$spec" ;;
  freiburg[123]_*) name="rgbd_dataset_$spec" ;;
  fr[123]_* | fr[123]/*) name="rgbd_dataset_freiburg${spec:2:1}_${spec:4}" ;;
  *) die "unknown sequence '${args[0]}': give rgbd_dataset_freiburgN_NAME, frN_NAME or frN/NAME with N = 1, 2 or 3 (the paper's: $PAPER_SEQUENCES)" ;;
esac
suffix="${name#rgbd_dataset_freiburg?_}"
if [[ -z "$suffix" || ! "$suffix" =~ ^[a-z0-9_]+$ ]]; then
  die "unknown sequence '${args[0]}': the name after freiburgN_ may hold only a-z, 0-9 and _ (e.g. fr1/xyz)"
fi
camera="freiburg${name:21:1}"
url="$BASE_URL/$camera/$name.tgz"

dest="${args[1]:-${ESLAM_DATA:-./data/tum}}"
target="$dest/$name"

if [[ $dry_run -eq 1 ]]; then
  echo "sequence: $name"
  echo "url: $url"
  echo "destination: $target"
  exit 0
fi

[[ -e "$target/rgb.txt" ]] && die "$target already holds a sequence: remove it first to download again"
# fetch URL FILE: 0 on success, 2 when the server answered with an error
# (404: no such sequence), 1 for any other failure (no network, ...).
if command -v curl > /dev/null; then
  fetch() {
    local rc=0
    curl --fail --location --show-error --progress-bar --connect-timeout 20 -o "$2" "$1" || rc=$?
    case $rc in 0) return 0 ;; 22) return 2 ;; *) return 1 ;; esac
  }
elif command -v wget > /dev/null; then
  fetch() {
    local rc=0
    wget --timeout=20 -O "$2" "$1" || rc=$?
    case $rc in 0) return 0 ;; 8) return 2 ;; *) return 1 ;; esac
  }
else
  die "neither curl nor wget is installed: apt-get install curl"
fi

mkdir -p "$dest" || die "cannot create $dest"
archive="$dest/.$name.tgz.part"
trap 'rm -f "$archive"' EXIT
echo "get-tum.sh: downloading $url"
rc=0
fetch "$url" "$archive" || rc=$?
if [[ $rc -eq 2 ]]; then
  die "the server has no $name (HTTP error, e.g. 404): check the name against https://cvg.cit.tum.de/data/datasets/rgbd-dataset/download"
elif [[ $rc -ne 0 ]]; then
  die "download of $url failed: no network or the server is unreachable (behind a proxy? set https_proxy)"
fi
gzip -t "$archive" 2> /dev/null || die "$url did not give a gzip archive (an error page?): check the sequence name"
listing="$(tar -tzf "$archive")" || die "cannot list the archive from $url"
for f in rgb.txt depth.txt groundtruth.txt; do
  grep -qx "$name/$f" <<< "$listing" || die "the archive from $url has no $name/$f"
done
tar -xzf "$archive" -C "$dest" || die "cannot unpack into $dest (disk full?)"
for f in rgb.txt depth.txt groundtruth.txt; do
  [[ -f "$target/$f" ]] || die "after unpacking, $target/$f is missing"
done
echo "get-tum.sh: $target ($(grep -vc '^#' "$target/rgb.txt") RGB frames)"
echo "next: build/eslam run --dataset $target --out $target/trajectory.txt"
echo "      build/eslam eval --gt $target/groundtruth.txt --est $target/trajectory.txt"
echo "      python3 scripts/plot_trajectory.py --gt $target/groundtruth.txt --est $target/trajectory.txt --out $target/plots"
