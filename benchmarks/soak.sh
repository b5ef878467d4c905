#!/usr/bin/env bash
# Reliability under load: one `ompl-hnt bench` process plans QUERIES random queries with guided HNTFields
# (then all of them again in one planBatch call) while its resident memory is sampled every second; the
# OMPL log gives every run's time. Memory must stay flat after warm-up and the last runs be as fast as the
# first. Results: OUT.json and OUT.md.
# Usage: benchmarks/soak.sh SCENE MODEL OUT [QUERIES (100000)]   (OMPL_HNT_BUILD: the folder holding ompl-hnt)
set -euo pipefail
scene=$1 model=$2 out=$3 queries=${4:-100000}
bin=${OMPL_HNT_BUILD:-build}
work=$(mktemp -d)
"$bin/ompl-hnt" bench "$scene" --model "$model" --queries "$queries" --planners HNTFields --time-limit 10 \
  --log "$work/soak.log" --json > "$work/soak.json" 2> "$work/soak.err" &
pid=$!
start=$(date +%s.%N)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(echo "$(date +%s.%N) - $start" | bc) $rss" >> "$work/rss"
  sleep 1
done
wait "$pid"
python3 - "$work" "$out" "$scene" "$queries" <<'PY'
import json, statistics, sys
work, out, scene, queries = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
lines = open(f"{work}/soak.log").read().split("\n")
i = next(k for k, l in enumerate(lines) if l.endswith("properties for each run"))
count = int(lines[i].split()[0])
names = lines[i + 1:i + 1 + count]
column = names.index("time REAL")
runs = lines[i + 2 + count:i + 2 + count + int(lines[i + 1 + count].split()[0])]
times = [float(r.split(";")[column]) for r in runs]
tenth = max(1, len(times) // 10)
rss = [tuple(map(float, l.split())) for l in open(f"{work}/rss")]
warm = [kb for t, kb in rss if t >= rss[-1][0] * 0.1]
bench = json.load(open(f"{work}/soak.json"))["planners"]["HNTFields"]
result = {"scene": scene, "queries": len(times), "success_rate": bench["success_rate"],
          "batched_time_per_query_s": bench.get("batched_time_per_query_s"),
          "time_median_first_tenth_s": statistics.median(times[:tenth]),
          "time_median_last_tenth_s": statistics.median(times[-tenth:]),
          "rss_mb_after_warmup_min": min(warm) / 1024, "rss_mb_after_warmup_max": max(warm) / 1024,
          "rss_mb_at_end": rss[-1][1] / 1024, "wall_s": rss[-1][0], "rss_samples": [[t, kb] for t, kb in rss]}
json.dump(result, open(out + ".json", "w"), indent=1)
with open(out + ".md", "w") as f:
    f.write(f"`benchmarks/soak.sh {scene} MODEL OUT {queries}`: one bench process, guided HNTFields, "
            f"{len(times)} queries then the same in one planBatch call, {result['wall_s']:.0f} s.\n\n"
            "| success | median, first tenth | median, last tenth | batched per query | RSS after warm-up (min–max) | RSS at end |\n"
            "|---:|---:|---:|---:|---:|---:|\n"
            f"| {100 * result['success_rate']:.2f} % | {1e3 * result['time_median_first_tenth_s']:.2f} ms | "
            f"{1e3 * result['time_median_last_tenth_s']:.2f} ms | {1e3 * (result['batched_time_per_query_s'] or 0):.2f} ms | "
            f"{result['rss_mb_after_warmup_min']:.0f}–{result['rss_mb_after_warmup_max']:.0f} MB | {result['rss_mb_at_end']:.0f} MB |\n")
print(open(out + ".md").read())
PY
rm -r "$work"
