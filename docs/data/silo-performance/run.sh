#!/usr/bin/env bash
# The silo default's wall time per phase, CPU, memory, and the two-thread speed-up
# (docs/silo.md, "Performance"). Run on an otherwise idle machine, from the repository root:
#
#   bash docs/data/silo-performance/run.sh [OUT]      (OUT default /tmp/hygrobond-silo-perf)
#
# 1. `hygrobond silo` on its embedded default (all cores) under /usr/bin/time -v;
# 2. from its stored checkpoint, 0.05 s of discharge with 1 and 2 threads, alternating, twice
#    (the engine's parallel passes are above numerics.parallel_min_particles = 5000).
# The load average (`uptime`) is recorded before and after every run. Prints one line per run
# and writes OUT/runs.csv.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../../.." && pwd)"
OUT="${1:-/tmp/hygrobond-silo-perf}"
HB="${HYGROBOND:-$ROOT/target/release/hygrobond}"
[ -x "$HB" ] || (cd "$ROOT" && cargo build --release -q -p hygrobond)
mkdir -p "$OUT"
load() { cut -d' ' -f1 /proc/loadavg; }
echo "run,threads,load_start,load_end,wall_s,user_s,sys_s,max_rss_kb,json" > "$OUT/runs.csv"
one() { # NAME THREADS ARGS...
    local name="$1" threads="$2"; shift 2
    local l0 l1; l0=$(load)
    /usr/bin/time -v -o "$OUT/$name.time" "$HB" silo --json --overwrite --quiet "$@" > "$OUT/$name.json"
    l1=$(load)
    local wall user sys rss
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$OUT/$name.time")
    user=$(awk -F': ' '/User time/ {print $2}' "$OUT/$name.time")
    sys=$(awk -F': ' '/System time/ {print $2}' "$OUT/$name.time")
    rss=$(awk -F': ' '/Maximum resident/ {print $2}' "$OUT/$name.time")
    echo "$name,$threads,$l0,$l1,$wall,$user,$sys,$rss,$OUT/$name.json" >> "$OUT/runs.csv"
    echo "$name: threads $threads, load $l0 -> $l1, wall $wall s, user $user s, sys $sys s, RSS $rss kB"
}
one default all --out "$OUT/default"
CP="$OUT/default/checkpoint_stored.json"
for k in 1 2; do
    for t in 1 2; do
        one "discharge-$k-threads-$t" "$t" --from-checkpoint "$CP" --out "$OUT/d$k-$t" \
            --set silo.discharge_time_s=0.05 --set numerics.threads="$t" --set output.vtk=false
    done
done
