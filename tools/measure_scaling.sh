#!/bin/sh
# Measures the speedup of 2 evaluation workers against 1 on an
# evaluation-dominated campaign: the Forrester benchmark with a fixed wall
# time per evaluation ("delay_ms", a sleep, so the figure does not depend on
# the CPU the machine's other users leave), BO with EI, batch q = 2. Setups:
# 1 and 2 worker processes, and when the build has MPI, `mpirun -n 2` (one
# evaluator rank) and `mpirun -n 3` (two). Per repeat it prints every
# setup's wall time and CPU time (user + sys of the process and its
# children; per rank under MPI) and the load average; at the end, per setup,
# the mean wall time, its spread (min-max) and the efficiencies:
#   workers:  T(1 worker) / (2 T(2 workers))
#   MPI:      T(mpirun -n 2) / (2 T(mpirun -n 3))  (both pay the launcher and the driver rank)
#   MPI end to end: T(1 worker) / (2 T(mpirun -n 3))
#
#   tools/measure_scaling.sh BUILD_DIR [DELAY_MS] [ITERATIONS] [REPEATS]
set -eu
build=${1:?usage: measure_scaling.sh BUILD_DIR [DELAY_MS] [ITERATIONS] [REPEATS]}
delay=${2:-400}
iterations=${3:-20}
repeats=${4:-3}
mfal="$build/bin/mfal"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/scaling.json" <<JSON
{
  "name": "scaling",
  "system": {
    "levels": [{"simulator": "forrester-low", "config": {"delay_ms": $delay}},
               {"simulator": "forrester-high", "config": {"delay_ms": $delay}}],
    "specification": {"formula": "always (y >= 0)"}
  },
  "method": {"name": "bo", "acquisition": "ei", "batch": 2},
  "initial": {"points": [2, 2]},
  "budget": {"iterations": $iterations},
  "seeds": [1]
}
JSON
mpi=0
command -v mpirun > /dev/null 2>&1 && mpi=1
# timed NAME COMMAND...: runs it, appends "NAME wall cpu" to $work/times;
# the CPU time is the sum over the files $work/cpu-NAME.* that /usr/bin/time
# wrote (one per process: one, or one per rank).
timed() {
  name=$1
  shift
  start=$(date +%s.%N)
  "$@" > /dev/null 2> "$work/err-$name" || { cat "$work/err-$name" >&2; exit 1; }
  end=$(date +%s.%N)
  cpu=$(cat "$work"/cpu-"$name".* | awk '{ s += $1 + $2 } END { printf "%.2f", s }')
  per_rank=$(for f in "$work"/cpu-"$name".*; do awk '{ printf "%.2f ", $1 + $2 }' "$f"; done)
  wall=$(echo "$end - $start" | bc)
  echo "$name $wall $cpu" >> "$work/times"
  printf '  %-14s wall %7.2f s  cpu %6.2f s (%s)\n' "$name" "$wall" "$cpu" "$per_rank"
}
echo "delay ${delay} ms x $((iterations + 2)) evaluations, q = 2; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$repeats"); do
  echo "repeat $r (load $(cut -d' ' -f1 /proc/loadavg)):"
  timed w1 /usr/bin/time -f '%U %S' -o "$work/cpu-w1.0" "$mfal" run "$work/scaling.json" --out "$work/w1-$r" --workers 1 -q
  timed w2 /usr/bin/time -f '%U %S' -o "$work/cpu-w2.0" "$mfal" run "$work/scaling.json" --out "$work/w2-$r" --workers 2 -q
  if [ "$mpi" = 1 ]; then
    for n in 2 3; do
      # shellcheck disable=SC2016 # expanded by each rank's shell
      timed "mpi$n" mpirun -n "$n" --oversubscribe --allow-run-as-root \
        sh -c 'exec /usr/bin/time -f "%U %S" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' "$work/cpu-mpi$n" \
        "$mfal" run "$work/scaling.json" --out "$work/m$n-$r" -q
    done
  fi
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
# mean, min, max of the wall and the mean CPU per setup; efficiencies of the means.
awk -v mpi="$mpi" '
  { n[$1]++; s[$1] += $2; c[$1] += $3
    if (!($1 in lo) || $2 < lo[$1]) lo[$1] = $2
    if (!($1 in hi) || $2 > hi[$1]) hi[$1] = $2 }
  END {
    split("w1 w2 mpi2 mpi3", order, " ")
    for (i = 1; i <= 4; i++) { k = order[i]; if (!(k in n)) continue
      m[k] = s[k] / n[k]
      printf "%-5s %d repeats: wall %.2f s (%.2f-%.2f), cpu %.2f s\n", k, n[k], m[k], lo[k], hi[k], c[k] / n[k] }
    printf "efficiency, 2 workers vs 1: %.1f %%\n", 100 * m["w1"] / (2 * m["w2"])
    if (mpi == 1) {
      printf "efficiency, mpirun -n 3 vs -n 2 (2 evaluator ranks vs 1): %.1f %%\n", 100 * m["mpi2"] / (2 * m["mpi3"])
      printf "efficiency, mpirun -n 3 vs 1 worker in one process: %.1f %%\n", 100 * m["w1"] / (2 * m["mpi3"]) } }
' "$work/times"
