#!/usr/bin/env bash
# The table of current figures in bench/README.md: runs a fast subset of the benchmarks (and the
# LAMMPS comparison when LAMMPS is installed) and prints one Markdown table headed by the commit,
# date, CPU, thread count and load average it was measured at. About 4 minutes on 2 idle cores.
#
#   ./mixdem.sh bench --summary [options]      (builds what it needs first)
#   bench/summary.sh [options]                 (uses build/release as it is)
#
# Options:
#   --repetitions N   runs of each Google Benchmark, medians reported (default 3)
#   --rounds N        alternating rounds of each code in the LAMMPS comparison (default 3)
#   --lammps-bed CSV  x,y,z,d file for the comparison (default: a resting 26^3 column of
#                     11.5 mm balls, written here); --box X Y Z goes with it (default 0.3 0.3 0.4)
#   --cycles N        cycles of the comparison (default 2000)
#   --no-lammps       skip the comparison
#   --law-bed CSV     also run dem_bench BM_LawBed on this settled bed and give each contact law's
#                     rate per the Hertz-Mindlin bed's; a missing file is written first
#                     (MIXDEM_BENCH_SETTLE: the bench bed grown until it jams, minutes)
#   --out DIR         raw results (Google Benchmark JSON, comparison.json); default build/bench-summary
# Threads: OMP_NUM_THREADS (default: all cores); the comparison gives LAMMPS as many MPI ranks.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${MIXDEM_BENCH_DIR:-$root/build/release/bench}"
mixdem="${MIXDEM:-$root/build/release/mixdem}"

repetitions=3 rounds=3 cycles=2000 lammps=1 bed="" law_bed="" box=(0.3 0.3 0.4) out="$root/build/bench-summary"
die() { echo "bench/summary.sh: $*" >&2; exit 2; }
positive() { [[ $2 =~ ^[1-9][0-9]*$ ]] || die "$1 needs a positive whole number, not '$2'"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) positive "$1" "${2:-}"; repetitions=$2; shift 2 ;;
    --rounds) positive "$1" "${2:-}"; rounds=$2; shift 2 ;;
    --cycles) positive "$1" "${2:-}"; cycles=$2; shift 2 ;;
    --lammps-bed) [ -r "${2:-}" ] || die "--lammps-bed: cannot read '${2:-}'"; bed=$(realpath "$2"); shift 2 ;;
    --box) [ $# -ge 4 ] || die "--box needs three lengths in metres"; box=("$2" "$3" "$4"); shift 4 ;;
    --no-lammps) lammps=0; shift ;;
    --law-bed) [ -n "${2:-}" ] || die "--law-bed needs a file"; law_bed=$(realpath -m "$2"); shift 2 ;;
    --out) [ -n "${2:-}" ] || die "--out needs a folder"; out=$2; shift 2 ;;
    -h | --help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
for p in dem_bench lanes_bench vma_bench design_bench; do
  [ -x "$bin/$p" ] || die "$p is not built in $bin (./mixdem.sh bench --summary builds it)"
done
command -v jq >/dev/null || die "jq is missing (scripts/setup-deps.sh installs it)"
threads="${OMP_NUM_THREADS:-$(nproc)}"
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
mkdir -p "$out"
load() { cut -d' ' -f1 /proc/loadavg; }
load_start=$(load)

# name program filter [threads]: Google Benchmark JSON of the filtered benchmarks in $out/name.json.
bench() {
  local name=$1 program=$2 filter=$3 n=${4:-$threads}
  echo "summary: $name ($program $filter, $n threads)" >&2
  OMP_NUM_THREADS=$n "$bin/$program" --benchmark_filter="$filter" \
    --benchmark_repetitions="$repetitions" --benchmark_report_aggregates_only=true \
    --benchmark_format=json --benchmark_out_format=json --benchmark_out="$out/$name.json" >/dev/null
}
# file benchmark-name-prefix field [aggregate]: the median (or the only run) of one field, or
# another aggregate of the repetitions (cv: standard deviation / mean).
value() {
  jq -r --arg p "$2" --arg f "$3" --arg a "${4:-median}" '[.benchmarks[] | select(.name | startswith($p))
    | select((.aggregate_name // "median") == $a)][0][$f] // empty' "$out/$1.json"
}
# printf with a number that may be missing.
fmt() { if [ -n "$2" ]; then LC_ALL=C printf "$1" "$2"; else printf 'n/a'; fi; }
mega() { fmt '%.2f M' "$(awk -v x="$1" 'BEGIN { if (x != "") print x / 1e6 }')"; }

bench lattice dem_bench 'BM_RestingLattice/'
bench lattice1 dem_bench 'BM_RestingLattice/100000/' 1
bench lanes lanes_bench 'BM_ContactLanes'
bench vma vma_bench 'BM_VmaPrediction/65536'
bench design design_bench 'BM_'
if [ -n "$law_bed" ] && [ ! -e "$law_bed" ]; then
  echo "summary: growing the law bed into $law_bed" >&2
  MIXDEM_BENCH_SETTLE="$law_bed" "$bin/dem_bench" || die "writing the law bed $law_bed failed"
fi
[ -z "$law_bed" ] || MIXDEM_BENCH_BED="$law_bed" bench laws dem_bench 'BM_LawBed/'

rate=() bytes=()
for n in 10000 100000 1000000; do
  rate+=("$(value lattice "BM_RestingLattice/$n/" particle_steps_per_s)")
  bytes+=("$(value lattice "BM_RestingLattice/$n/" bytes_per_ball)")
done
rate1=$(value lattice1 'BM_RestingLattice/100000/' particle_steps_per_s)
flat=$(awk -v a="${rate[0]}" -v b="${rate[1]}" -v c="${rate[2]}" 'BEGIN {
  if (a == "" || b == "" || c == "") exit
  lo = a; hi = a; if (b < lo) lo = b; if (c < lo) lo = c; if (b > hi) hi = b; if (c > hi) hi = c
  print lo / hi }')
speedup=$(awk -v a="${rate[1]}" -v b="$rate1" 'BEGIN { if (a != "" && b > 0) print a / b }')
lanes_base=$(value lanes BM_ContactLanesBaseline contacts_per_s)
lanes_avx2=$(value lanes BM_ContactLanesAvx2 contacts_per_s)
lanes_one=$(value lanes BM_ContactLanes contacts_per_s) # hosts without the AVX2 variant
vma=$(value vma 'BM_VmaPrediction/65536' 'gradations/s')
design_ms=$(value design BM_DesignAppendixC real_time)
optimize_ms=$(value design BM_OptimizeAppendixC real_time)
law_row=""
if [ -n "$law_bed" ]; then
  law_rate=()
  law_spread=0
  for k in 0 1 2 4 3; do
    law_rate+=("$(value laws "BM_LawBed/law:$k/" particle_steps_per_s)")
    law_spread=$(awk -v s="$law_spread" -v c="$(value laws "BM_LawBed/law:$k/" particle_steps_per_s cv)" \
      'BEGIN { print (c != "" && c > s) ? c : s }')
  done
  law_contacts=$(value laws "BM_LawBed/law:0/" contacts_per_ball)
  per_hertz() { fmt '%.2f' "$(awk -v x="$1" -v h="${law_rate[0]}" 'BEGIN { if (x != "" && h > 0) print x / h }')"; }
  law_row="| contact laws on the settled bed ${law_bed##*/} ($(fmt '%.1f' "$law_contacts") contacts per ball), per Hertz-Mindlin's $(mega "${law_rate[0]}") particle-steps/s: Burger's / contact bond / parallel bond / Hertz-Mindlin through the mixed pass, $threads threads | $(per_hertz "${law_rate[1]}") / $(per_hertz "${law_rate[2]}") / $(per_hertz "${law_rate[3]}") / $(per_hertz "${law_rate[4]}") (largest spread of a law's rate over the repetitions: $(fmt '%.0f' "$(awk -v c="$law_spread" 'BEGIN { print 100 * c }')") %) | \`dem_bench BM_LawBed\` |"
fi

lammps_row=""
if [ "$lammps" = 1 ] && command -v lmp >/dev/null && command -v mpirun >/dev/null; then
  if [ -n "$bed" ]; then
    bed_name="the packing file ${bed##*/}"
  else
    bed="$out/column26.csv"
    awk 'BEGIN { d = 0.0115; print "x,y,z,d"
      for (z = 0; z < 26; z++) for (y = 0; y < 26; y++) for (x = 0; x < 26; x++)
        printf "%.17g,%.17g,%.17g,%.17g\n", (x + 0.5) * d, (y + 0.5) * d, (z + 0.5) * d, d }' >"$bed"
    bed_name="resting 26^3 column of 11.5 mm balls"
  fi
  echo "summary: LAMMPS comparison ($rounds rounds of $cycles cycles)" >&2
  python3 "$root/bench/lammps/compare.py" "$bed" --cycles "$cycles" --box "${box[@]}" \
    --repeat "$rounds" --threads "$threads" --ranks "$threads" --mixdem "$mixdem" \
    --workdir "$out/lammps" >"$out/lammps.txt" 2>&1 || { cat "$out/lammps.txt" >&2; die "the LAMMPS comparison failed"; }
  c="$out/lammps/comparison.json"
  lammps_row=$(jq -r --arg bed "$bed_name" --arg t "$threads" '
    "| MixDEM / LAMMPS, \($bed), \(.balls) balls, \(.cycles) cycles, \($t) threads / \($t) ranks | "
    + "\(.ratio * 100 | round / 100)x (medians \(.mixdem.particle_steps_per_s / 1e4 | round / 100) M / "
    + "\(.lammps.particle_steps_per_s / 1e4 | round / 100) M; rounds \([.rounds[].ratio] | min * 100 | round / 100)-"
    + "\([.rounds[].ratio] | max * 100 | round / 100)x) | `bench/lammps/compare.sh` |"' "$c")
elif [ "$lammps" = 1 ]; then
  lammps_row="| MixDEM / LAMMPS | not measured: LAMMPS is not installed (\`bench/lammps/compare.sh\` installs it) | \`bench/lammps/compare.sh\` |"
fi

commit="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
[ -z "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ] || commit="$commit (with local changes)"
cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)"
pages=off
[[ "${GLIBC_TUNABLES:-}" == *glibc.malloc.hugetlb=1* ]] && pages=on

echo "Commit $commit, $(date -u '+%Y-%m-%d %H:%M UTC'), ${cpu:-unknown CPU} ($(nproc) cores),"
echo "$threads threads, huge pages $pages, load average $load_start at the start and $(load) at the end,"
echo "$repetitions repetitions per benchmark (medians)."
echo
echo "| figure | value | measured by |"
echo "| --- | --- | --- |"
for i in 0 1 2; do
  n=(1e4 1e5 1e6)
  echo "| rate, resting lattice of ${n[$i]} balls, $threads threads | $(mega "${rate[$i]}") particle-steps/s | \`dem_bench BM_RestingLattice\` |"
done
echo "| scaling: slowest / fastest of the three lattices | $(fmt '%.2f' "$flat") | \`dem_bench BM_RestingLattice\` |"
echo "| $threads threads / 1 thread, lattice of 1e5 balls | $(fmt '%.2f' "$speedup")x ($(mega "$rate1") on 1 thread) | \`dem_bench BM_RestingLattice/100000\` |"
echo "| bytes per ball, lattices of 1e4 / 1e5 / 1e6 | $(fmt '%.0f' "${bytes[0]}") / $(fmt '%.0f' "${bytes[1]}") / $(fmt '%.0f' "${bytes[2]}") | \`dem_bench BM_RestingLattice\` |"
if [ -n "$lanes_base$lanes_avx2" ]; then
  echo "| contact lanes, 64 Hertz-Mindlin contacts in L1, baseline / AVX2 | $(mega "$lanes_base") / $(mega "$lanes_avx2") contacts/s | \`lanes_bench\` |"
else
  echo "| contact lanes, 64 Hertz-Mindlin contacts in L1 | $(mega "$lanes_one") contacts/s | \`lanes_bench\` |"
fi
[ -z "$law_row" ] || echo "$law_row"
[ -z "$lammps_row" ] || echo "$lammps_row"
echo "| VMA prediction (eq. 5.12), one thread | $(mega "$vma") gradations/s | \`vma_bench BM_VmaPrediction/65536\` |"
echo "| appendix-C design, deck to JSON and text report | $(fmt '%.2f' "$design_ms") ms | \`design_bench BM_DesignAppendixC\` |"
echo "| gradation optimizer, infeasible appendix-C deck (worst case) | $(fmt '%.0f' "$optimize_ms") ms | \`design_bench BM_OptimizeAppendixC\` |"
