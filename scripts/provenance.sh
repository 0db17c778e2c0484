# Sourced by the scripts that regenerate a folder of results/: run_recorded OUT COMMAND...
# runs the command and writes OUT/provenance.txt (the command, the commit the binary was built
# from, the machine, its load before and the wall time). RAMP_COMMIT names the commit (default:
# this tree's before the run, with -dirty if it had uncommitted changes); RECORD_AS, if set,
# is the command line written (for a script that runs several commands as one function).
run_recorded() {
  local out="$1"
  shift
  local load start end commit
  load="$(cut -d' ' -f1-3 /proc/loadavg)"
  # before the run: the run's own output would make the tree dirty
  commit="${RAMP_COMMIT:-$(git describe --always --dirty 2>/dev/null || echo unknown)}"
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  {
    echo "command: ${RECORD_AS:-$*}"
    echo "commit: $commit"
    echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'), $(nproc) cores"
    echo "load average before: $load"
    awk -v a="$start" -v b="$end" 'BEGIN { printf "wall time: %.1f s (the command above)\n", b - a }'
  } > "$out/provenance.txt"
  cat "$out/provenance.txt"
}
