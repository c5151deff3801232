# Sourced by the yosys scripts (estimate.sh, timing.sh): the design files of
# a source list, one path a line relative to the repository root, '#'
# comments; the default list is rtl/sources.f, the one list lint, Vivado and
# the verilated top read too. And a yosys run that keeps its output in a log.
#   eslam_read_sources ROOT [LIST]   sets the array eslam_files (absolute paths)
#   eslam_yosys TOP LOG SCRIPT       runs SCRIPT quietly; on failure prints the
#                                    end of LOG and returns 1
#   eslam_params TOP                 sets eslam_chparam (the yosys commands that
#                                    set TOP's parameters from ESLAM_SYNTH_PARAMS,
#                                    "Name=value ...", e.g. "Lanes=2") and
#                                    eslam_tag (TOP, or TOP-Name2 with them: the
#                                    name of the run's output files)
eslam_read_sources() {
  local root=$1 list=${2:-$1/rtl/sources.f} f
  [ -f "$list" ] || { echo "source list $list not found" >&2; return 1; }
  eslam_files=()
  while read -r f; do
    [ -f "$root/$f" ] || { echo "$list names $f, which does not exist under $root" >&2; return 1; }
    eslam_files+=("$root/$f")
  done < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' -e '/^$/d' "$list")
  [ ${#eslam_files[@]} -gt 0 ] || { echo "source list $list names no file" >&2; return 1; }
  command -v yosys >/dev/null || { echo "yosys not found: run 'make setup'" >&2; return 1; }
}

eslam_yosys() {
  local top=$1 log=$2 script=$3
  yosys -q -l "$log" -p "$script" >/dev/null 2>&1 ||
    { echo "yosys failed on $top; the end of $log:" >&2; tail -20 "$log" >&2; return 1; }
}

eslam_params() {
  local top=$1 p
  eslam_chparam=""
  eslam_tag=$top
  for p in ${ESLAM_SYNTH_PARAMS:-}; do
    [[ $p =~ ^([A-Za-z_][A-Za-z0-9_]*)=([0-9]+)$ ]] ||
      { echo "SYNTH_PARAMS: '$p' is not Name=integer (e.g. Lanes=2)" >&2; return 1; }
    eslam_chparam+="chparam -set ${BASH_REMATCH[1]} ${BASH_REMATCH[2]} $top; "
    eslam_tag+="-${BASH_REMATCH[1]}${BASH_REMATCH[2]}"
  done
}
