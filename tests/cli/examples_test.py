#!/usr/bin/env python3
"""Every shipped example does what it says, judged as a launch engineer would (issue 10):
- a design (every parameter fixed) that targets an orbit reaches it: e < 1, periapsis and apoapsis
  within 3 % of the target altitude (REQ-TR-001 read as an orbit), inclination within 1 deg of the
  target (REQ-TR-003); a reusable first stage lands within REQ-TR-004..006 (1 m, 5 m/s, 5 km);
- the reference problem (the README's main job) optimises to a design that does both;
- a problem that lacks what its return needs is refused before its campaign starts (exit 2, file:line).
Usage: examples_test.py SRLV EXAMPLES_DIR"""
import json, os, re, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures

srlv, examples = sys.argv[1:3]


def run(*args, timeout=600):
    return subprocess.run([srlv, *args], capture_output=True, text=True, timeout=timeout)


def target_of(config_text):
    altitude = float(re.search(r'target_orbit\s*{[^}]*altitude_m:\s*([0-9.eE+]+)', config_text).group(1))
    inclination = re.search(r'target_orbit\s*{[^}]*inclination_deg:\s*([0-9.eE+]+)', config_text)
    return altitude, float(inclination.group(1)) if inclination else None


def check_flight(name, flight, altitude_m, inclination_deg, reusable):
    a = flight['ascent']
    check(a['orbit_reached'], f'{name}: orbit not reached: {a["reason"]}')
    check(a['final_eccentricity'] < 1, f'{name}: eccentricity {a["final_eccentricity"]}')
    for apsis in ['final_periapsis_altitude_m', 'final_apoapsis_altitude_m']:
        check(abs(a[apsis] - altitude_m) <= 0.03 * altitude_m, f'{name}: {apsis} {a[apsis]:.0f} m, target {altitude_m:.0f} m')
    if inclination_deg is not None:
        check(abs(a['final_inclination_deg'] - inclination_deg) <= 1.0,
              f'{name}: inclination {a["final_inclination_deg"]:.2f} deg, target {inclination_deg}')
    if reusable:
        d = flight.get('descent', {})
        check(d.get('landed') is True, f'{name}: the first stage did not land: {d.get("reason")}')
        check(abs(d.get('landing_altitude_m', 1e9)) <= 1.0, f'{name}: landing altitude {d.get("landing_altitude_m")} m')
        check(d.get('landing_speed_mps', 1e9) <= 5.0, f'{name}: landing speed {d.get("landing_speed_mps")} m/s')
        distance = d.get('landing_distance_m')
        check(distance is None or distance <= 5000.0, f'{name}: landing {distance} m from its target')


# Designs: fly each.
for name in sorted(os.listdir(examples)):
    path = os.path.join(examples, name)
    if not name.endswith('.pbtxt'):  # examples/studies/: study files, tests/integration/dds_study_test.py
        continue
    text = open(path).read()
    if re.search(r'\bmin:', text):
        continue
    altitude_m, inclination_deg = target_of(text)
    with tempfile.TemporaryDirectory() as out_dir:
        r = run('simulate', '--config', path, '--json', '--out', out_dir)
        check(r.returncode == 0, f'{name}: simulate exited {r.returncode}: {r.stderr}')
        if r.returncode == 0:
            check_flight(name, json.loads(r.stdout), altitude_m, inclination_deg, re.search(r'mode:\s*(RTLS|DRL)', text))

# The main job's problem: its optimum reaches the orbit and lands (the README's reference campaign,
# on threads of this process to keep the test self-contained).
reference = os.path.join(examples, 'reference_500kg_rp1.pbtxt')
altitude_m, inclination_deg = target_of(open(reference).read())
with tempfile.TemporaryDirectory() as out_dir:
    r = run('optimize', '--config', reference, '--out', out_dir, '--evaluators', '0', '--quiet')
    check(r.returncode == 0, f'reference campaign exited {r.returncode}: {r.stderr}')
    if r.returncode == 0:
        optimum = json.load(open(os.path.join(out_dir, 'optimum.json')))
        check(optimum['feasible'], f'reference campaign: optimum not feasible: {optimum["reason"]}')
        check(optimum.get('landed') is True, 'reference campaign: the optimum\'s first stage did not land')
        check_flight('reference campaign', json.load(open(os.path.join(out_dir, 'flight.json'))), altitude_m, inclination_deg, True)

# A return-to-launch-site problem without a boostback time is refused at once, naming the field.
with tempfile.TemporaryDirectory() as out_dir:
    broken = os.path.join(out_dir, 'no_boostback.pbtxt')
    lines = open(reference).read().splitlines()
    lines = [re.sub(r'boostback_time_s\s*{[^}]*}', '', line) for line in lines]
    open(broken, 'w').write('\n'.join(lines) + '\n')
    started = time.monotonic()
    r = run('optimize', '--config', broken, '--out', os.path.join(out_dir, 'run'), '--evaluators', '0', '--quiet')
    check(r.returncode == 2, f'no boostback time: exit {r.returncode}, not 2')
    check(re.search(r'no_boostback\.pbtxt:\d+: reuse: has no boostback_time_s', r.stderr), f'no boostback time: message {r.stderr!r}')
    check(not os.path.exists(os.path.join(out_dir, 'run', 'generations.csv')), 'no boostback time: the campaign started anyway')
    check(time.monotonic() - started < 10, 'no boostback time: refused only after a campaign')

exit_with_failures()
