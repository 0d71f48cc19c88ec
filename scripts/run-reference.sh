#!/usr/bin/env bash
# The main job of the README: sets everything up and runs the reference campaign of the thesis
# (500 kg to a 650 km sun-synchronous orbit from Plesetsk, two LOX/RP-1 stages, nine first-stage
# engines, the first stage returned to the launch site; Tables 6.3-6.4), with live progress, and
# leaves a results folder with a report (report.md, and report.html: plots and tables, whose path it prints):
#   scripts/run-reference.sh [RESULTS_DIR] [extra srlv optimize options, e.g. --generations 1000]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/reference}
shift || true
scripts/install-deps.sh
scripts/build.sh
mkdir -p "$out"
srlv=build/bin/srlv
config=examples/reference_500kg_rp1.pbtxt
echo "== the reference campaign ($config)"
"$srlv" optimize --config "$config" --out "$out" "$@"
scripts/plot-flight.sh "$out/flight"
echo "== the thesis's validation cases"
"$srlv" validate vehicle > "$out/validation-vehicle.txt"
"$srlv" validate cost > "$out/validation-cost.txt"
"$srlv" validate flight > "$out/validation-flight.txt"
cp "$config" "$out/problem.pbtxt"
{
  echo "# srlv reference campaign"
  echo
  echo "- problem: \`$config\` (copied to problem.pbtxt); optimum: optimum.pbtxt (every parameter fixed: \`srlv simulate --config optimum.pbtxt\` flies it again)"
  echo "- built by: srlv $(git describe --always --dirty 2>/dev/null || echo unknown) on $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo
  echo "## Verdict"
  echo
  python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
optimum = json.load(open(f'{out}/optimum.json'))
flight = json.load(open(f'{out}/flight.json'))
a, d = flight['ascent'], flight.get('descent')
km = lambda m: m / 1e3
print(f"- orbit (ORBIT criterion: both apsides within 3 % of the target, inclination within 1 deg): "
      f"{'reached' if a['orbit_reached'] else 'NOT reached'}, {km(a['final_periapsis_altitude_m']):.1f} x "
      f"{km(a['final_apoapsis_altitude_m']):.1f} km, e = {a['final_eccentricity']:.4f}, i = {a['final_inclination_deg']:.2f} deg"
      + ('' if a['orbit_reached'] else f" ({a['reason']})"))
if d:
    distance = d['landing_distance_m']
    print(f"- first stage (REQ-TR-004..006: within 1 m of the pad's altitude, below 5 m/s, within 5 km): "
          f"{'landed' if d['landed'] else 'NOT landed'}, {distance:.0f} m from the pad at {d['landing_speed_mps']:.2f} m/s, "
          f"altitude error {d['landing_altitude_m']:.2f} m, {d['propellant_left_kg']:.0f} kg of propellant left"
          + ('' if d['landed'] else f" ({d['reason']})"))
print(f"- price per flight {optimum['price_per_flight']:.0f} k {optimum.get('currency', '')} (FY{optimum.get('year', '')}), "
      f"GTOW {optimum['gtow_kg']:.0f} kg, {optimum['evaluations']} evaluations")
PY
  echo
  echo "## Optimum"
  echo
  echo '```'
  cat "$out/summary.txt"
  echo '```'
  echo
  echo "## Vehicle"
  echo
  echo '```'
  cat "$out/vehicle.txt"
  echo '```'
  echo
  echo "## Cost"
  echo
  echo '```'
  cat "$out/cost.txt"
  echo '```'
  echo
  echo "## Flight"
  echo
  echo '![trajectory](flight/trajectory.png)'
  echo
  echo '![profile](flight/profile.png)'
  echo
  echo '```'
  cat "$out/flight.txt"
  echo '```'
  echo
  echo "## Validation against the thesis (sections 3.5, 4.4 and 5.2)"
  echo
  echo "The full tables are in validation-vehicle.txt, validation-cost.txt and validation-flight.txt; the error statistics of the vehicle model:"
  echo
  echo '```'
  grep -E '^==|against actual|thesis mu' "$out/validation-vehicle.txt"
  echo '```'
  echo
  echo "Every generation's populations are in generations.csv; the return's Pareto front in reuse_front.csv."
} > "$out/report.md"
echo "== results in $out: report.md, optimum.json, optimum.pbtxt, summary.txt, vehicle/cost/flight reports, flight/ (histories, plots), generations.csv"
echo "== the report to read (plots and tables, one self-contained page):"
"$srlv" report "$out"
