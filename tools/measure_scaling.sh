#!/bin/sh
# Measures the speedup of 2 evaluation workers (threads, and MPI ranks when
# the build has MPI) against 1 on an evaluation-dominated campaign: the
# Forrester benchmark with a fixed wall time per evaluation ("delay_ms"),
# BO with EI, batch q = 2. Prints one line per repeat and the load average,
# so a figure on a shared machine says how loaded it was.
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
# seconds of wall time of one run
timed() {
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
echo "delay ${delay} ms x $((iterations + 2)) evaluations; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$repeats"); do
  t1=$(timed "$mfal" run "$work/scaling.json" --out "$work/w1-$r" --workers 1 -q)
  t2=$(timed "$mfal" run "$work/scaling.json" --out "$work/w2-$r" --workers 2 -q)
  line="repeat $r: 1 worker ${t1}s, 2 workers ${t2}s, speedup $(echo "scale=3; $t1 / $t2" | bc), efficiency $(echo "scale=3; $t1 / (2 * $t2)" | bc)"
  if command -v mpirun > /dev/null 2>&1; then
    tm=$(timed mpirun -n 3 --oversubscribe --allow-run-as-root "$mfal" run "$work/scaling.json" --out "$work/m2-$r" -q)
    line="$line; mpirun -n 3 (2 evaluator ranks) ${tm}s, efficiency $(echo "scale=3; $t1 / (2 * $tm)" | bc)"
  fi
  echo "$line; load $(cut -d' ' -f1 /proc/loadavg)"
done
# Engine time per proposal (GP fit + acquisition optimisation) from the last
# journal, by iteration: the input to the scaling model in docs/scale-out.md.
echo "engine seconds per proposal (fit + acquisition), by iteration:"
grep '"type":"evaluation"' "$work/w2-$repeats/runs/bo/seed-1/journal.jsonl" |
  sed -n 's/.*"acq_time":\([^,]*\),.*"fit_time":\([^,]*\),.*"iteration":\([0-9]*\).*/\3 \1 \2/p' |
  awk '$1 > 0 { printf "  %d: %.4f\n", $1, $2 + $3 }'
