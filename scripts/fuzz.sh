#!/usr/bin/env bash
# Fuzzes the engine's file loaders with libFuzzer (fuzz/, docs/fuzzing.md).
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# Builds the preset fuzz (clang-14, ASan + UBSan) if needed, then runs each target (default: all)
# for SECONDS (default 60) on a working corpus in a temporary folder, seeded from the repository's
# own files (robots/, resources/params/, experiments/, docs/results/, tests/data/) and from
# fuzz/corpus/<target>/; nothing in the repository is written. Prints per target the executions,
# the coverage (cov: edges, ft: features, from libFuzzer's last status line) and the findings, and
# exits 1 if any target found a crash, a leak, a timeout (-timeout=10 s per input) or an
# out-of-memory (-rss_limit_mb=2048), leaving the input in build/fuzz/findings/<target>/ and the
# log in build/fuzz/findings/<target>.log. Extra libFuzzer flags: FUZZ_ARGS="-seed=1 ...".
set -euo pipefail
cd "$(dirname "$0")/.."

all=(robot params set_override genome champion run_folder experiment_set worker_protocol world)
seconds=60
if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "unknown target '$t' (targets: ${all[*]})" >&2; exit 2; }
done

build=build/fuzz
jobs=$(nproc 2>/dev/null || echo 2)
started=$SECONDS
[ -f $build/build.ninja ] || cmake --preset fuzz > /dev/null
cmake --build $build -j "$jobs" --target "${targets[@]/%/_fuzzer}"
echo "build: $((SECONDS - started)) s"

work=$(mktemp -d "${TMPDIR:-/tmp}/leggen-fuzz.XXXXXX")
# The targets' own scratch files (inputs written as files for the loaders that read paths), in
# memory when there is /dev/shm.
if [ -d /dev/shm ] && [ -w /dev/shm ]; then
  scratch=$(mktemp -d /dev/shm/leggen-fuzz.XXXXXX)
else
  scratch=$work/scratch
  mkdir -p "$scratch"
fi
trap 'rm -rf "$work" "$scratch"' EXIT
export LEGGEN_FUZZ_SCRATCH=$scratch
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

# seed TARGET: copies the repository's files of that format into the working corpus.
seed() {
  local t=$1 corpus=$work/corpus/$1 f
  mkdir -p "$corpus"
  local -a files=()
  case $t in
    robot) files=(robots/*.json tests/data/bad_robot.json tests/data/not_json.json) ;;
    params) files=(resources/params/*.json tests/data/bad_params.json tests/data/not_json.json) ;;
    world) files=(resources/worlds/*.json tests/data/not_json.json) ;;
    champion) mapfile -t files < <(find docs/results -name champion.json | sort) ;;
    experiment_set) mapfile -t files < <(ls experiments/*.json; find docs/results -name batch.json | sort) ;;
    # A setup line is JSON with the robot, the parameters, the method and pattern: a config.json is one.
    worker_protocol) mapfile -t files < <(find docs/results -name config.json | sort | head -n 4) ;;
  esac
  for f in "${files[@]}"; do cp "$f" "$corpus/$(echo "$f" | tr '/' '_')"; done
  if [ "$t" = run_folder ]; then
    # The published run folders: config.json, no checkpoint, the generation log's first lines, no
    # walk log (0x1E cuts the files; fuzz/run_folder_fuzzer.cpp).
    local dir
    while read -r dir; do
      {
        cat "$dir/config.json"
        printf '\x1e\x1e'
        [ -f "$dir/generations.csv" ] && head -n 6 "$dir/generations.csv"
      } > "$corpus/$(echo "$dir" | tr '/' '_')"
    done < <(find docs/results -name config.json -printf '%h\n' | sort)
  fi
}

# The dictionaries of each target's format (fuzz/dict/).
dicts() {
  case $1 in
    robot) echo json robot ;;
    params) echo json params ;;
    set_override) echo set_override params ;;
    genome) echo json genome ;;
    champion) echo json champion result robot params genome ;;
    run_folder) echo json run_folder result robot params ;;
    experiment_set) echo json experiment_set ;;
    worker_protocol) echo json protocol result robot params ;;
    world) echo json world ;;
  esac
}

failed=()
summary=$(printf '%-16s %10s %6s %7s %8s %8s' target execs cov ft findings seconds)
for t in "${targets[@]}"; do
  findings=$build/findings/$t
  log=$build/findings/$t.log
  rm -rf "$findings"
  mkdir -p "$findings"
  seed "$t"
  for d in $(dicts "$t"); do cat "fuzz/dict/$d.dict"; done > "$work/$t.dict"
  corpora=("$work/corpus/$t")
  [ -d "fuzz/corpus/$t" ] && corpora+=("fuzz/corpus/$t")
  echo "== $t: ${seconds} s"
  begin=$SECONDS
  status=0
  # shellcheck disable=SC2086 # FUZZ_ARGS is a list of flags
  "$build/fuzz/${t}_fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -dict="$work/$t.dict" -artifact_prefix="$findings/" -print_final_stats=1 ${FUZZ_ARGS:-} \
    "${corpora[@]}" > "$log" 2>&1 || status=$?
  took=$((SECONDS - begin))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  last=$(grep -E '^#[0-9]+.* cov: ' "$log" | tail -n 1 || true)
  [ -n "$execs" ] || execs=$(sed -n 's/^#\([0-9]*\).*/\1/p' <<< "$last")
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<< "$last")
  mapfile -t found < <(find "$findings" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' \) | sort)
  summary+=$(printf '\n%-16s %10s %6s %7s %8s %8s' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "${#found[@]}" "$took")
  if [ "$status" -ne 0 ] || [ ${#found[@]} -gt 0 ]; then
    failed+=("$t")
    echo "   FAILED (exit status $status); log: $log"
    grep -E -m 3 '^(==[0-9]+==ERROR|SUMMARY|fuzz target:)|runtime error:' "$log" | sed 's/^/   /' || true
    for f in "${found[@]}"; do echo "   reproduce: $build/fuzz/${t}_fuzzer $f"; done
  else
    echo "   $execs executions, cov $cov, ft $ft, no findings"
  fi
done

echo
echo "$summary"
if [ ${#failed[@]} -gt 0 ]; then
  echo "findings in: ${failed[*]} (inputs in $build/findings/<target>/; docs/fuzzing.md says how to reproduce)" >&2
  exit 1
fi
echo "no findings ($((SECONDS - started)) s in all)"
