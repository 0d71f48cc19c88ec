#!/usr/bin/env bash
# The campaign benchmark: the first loop of the reference problem (4 islands of 20, G generations)
# evaluated in-process on 1 and 2 threads and by 1 and 2 evaluator processes over loopback DDS;
# evaluations per second, the parallel efficiency of 2 processes against 1, and the messaging
# overhead per candidate (1 process against 1 in-process thread). Each run is repeated REPEATS times
# and its shortest wall time kept: on a shared virtual machine a single run moves by 30 %. Run from
# the project's root after a build:  tests/benchmarks/bench_campaign.sh [GENERATIONS] [REPEATS]
set -euo pipefail
generations=${1:-300}
repeats=${2:-3}
srlv=build/bin/srlv
work=$(mktemp -d)
# The first loop only: no free return parameters, so no second loop.
sed -e 's/  boostback_time_s { min: 20 max: 60 }   boostback_pitch_deg { value: 190 }   yaw_deg { min: -30 max: 30 }/  boostback_time_s { value: 40 }   boostback_pitch_deg { value: 190 }   yaw_deg { value: 0 }/' \
    -e 's/  reentry_start_altitude_m { min: 50000 max: 80000 }   reentry_end_altitude_m { min: 30000 max: 55000 }/  reentry_start_altitude_m { value: 60000 }   reentry_end_altitude_m { value: 40000 }/' \
    examples/reference_500kg_rp1.pbtxt > "$work/problem.pbtxt"
export CYCLONEDDS_URI=file://$PWD/deploy/cyclonedds/loopback.xml
names=(threads-1 threads-2 processes-1 processes-2)
options=("--evaluators 0 --threads 1" "--evaluators 0 --threads 2" "--evaluators 1 --threads 1" "--evaluators 2 --threads 1")
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
# The repeats interleaved (each round runs the four once), so that a slow spell of the machine
# falls on every configuration alike.
for k in $(seq "$repeats"); do
  for i in "${!names[@]}"; do
    # shellcheck disable=SC2086  # the options are words
    "$srlv" optimize --config "$work/problem.pbtxt" --out "$work/${names[$i]}-$k" --generations "$generations" --quiet ${options[$i]} > /dev/null
  done
done
for name in "${names[@]}"; do
  python3 - "$work" "$name" "$repeats" <<'PY'
import json, shutil, sys
work, name, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs = [json.load(open(f"{work}/{name}-{k}/optimum.json")) for k in range(1, repeats + 1)]
assert len({tuple(r['design_vector']) for r in runs}) == 1, f"{name}: the repeats disagree"
d = min(runs, key=lambda r: r['wall_time_s'])  # the shortest: the least disturbed by the machine
shutil.copytree(f"{work}/{name}-1", f"{work}/{name}")
json.dump(d, open(f"{work}/{name}/optimum.json", "w"))
# wall_time_s covers the first loop and the final reports; the reports are the same for every run.
times = ', '.join('%.2f' % r['wall_time_s'] for r in runs)
print(f"{name:<22} {d['evaluations']:>7} evaluations  {d['wall_time_s']:7.2f} s (of {times})"
      f"  {d['evaluations'] / d['wall_time_s']:8.0f} ev/s  fitness {d['fitness'][0]:.10g}")
PY
done
python3 - "$work" <<'PY'
import json, sys
t = {n: json.load(open(f"{sys.argv[1]}/{n}/optimum.json")) for n in ['threads-1', 'threads-2', 'processes-1', 'processes-2']}
e = t['threads-1']['evaluations']
print(f"parallel efficiency, 2 processes against 1: {t['processes-1']['wall_time_s'] / t['processes-2']['wall_time_s'] / 2:.0%}")
print(f"parallel efficiency, 2 threads against 1:   {t['threads-1']['wall_time_s'] / t['threads-2']['wall_time_s'] / 2:.0%}")
print(f"2 processes against 2 threads:              {t['threads-2']['wall_time_s'] / t['processes-2']['wall_time_s']:.0%} of the threads' rate")
overhead = (t['processes-1']['wall_time_s'] - t['threads-1']['wall_time_s']) / e
per_eval = t['threads-1']['wall_time_s'] / e
print(f"messaging overhead per candidate: {overhead * 1e6:.0f} us ({overhead / per_eval:.1%} of an evaluation of {per_eval * 1e3:.2f} ms)")
print("same optimum in all four runs:", len({tuple(v['design_vector']) for v in t.values()}) == 1)
PY
rm -rf "$work"
