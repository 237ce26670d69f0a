# Sourced by the long-run scripts: sweep_rows LOG ARGS... runs `$punchkit sweep ARGS` (punchkit: the binary, default
# ./build/punchkit) and prints its CSV rows without the '#' header lines. Exit status 3 (some cases failed: their rows
# hold null, which scripts/true_error.awk reports as nan) is accepted; any other failure stops the script, its
# messages in LOG.
sweep_rows() {
  local log=$1 rc=0 rows
  shift
  rows=$(mktemp)
  "${punchkit:-./build/punchkit}" sweep "$@" > "$rows" 2>> "$log" || rc=$?
  if [ "$rc" != 0 ] && [ "$rc" != 3 ]; then
    echo "punchkit sweep failed (exit $rc): see $log" >&2
    rm -f "$rows"
    exit 1
  fi
  grep -v '^#' "$rows"
  rm -f "$rows"
}
