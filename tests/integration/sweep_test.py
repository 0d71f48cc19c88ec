#!/usr/bin/env python3
"""srlv sweep on the real executable (issue 11): the sweep.json contract, the files (a CSV per sweep,
PNG and SVG plots), --json printing sweep.json, the points agreeing with `srlv cost` at the design's
own cost parameters, the break-even from the reuses series, and an expendable design refused with
its file:line:field (exit 2).
Usage: sweep_test.py SRLV EXAMPLES_DIR"""
import json, os, re, subprocess, sys, tempfile

srlv, examples = sys.argv[1:3]
failures = []

def check(condition, what):
    if not condition:
        failures.append(what)

design = os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')
with tempfile.TemporaryDirectory() as out:
    r = subprocess.run([srlv, 'sweep', '--config', design, '--out', out, '--json'], capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f'sweep exited {r.returncode}: {r.stderr}')
    printed = json.loads(r.stdout)
    written = json.load(open(os.path.join(out, 'sweep.json')))
    check(printed == written, '--json does not print sweep.json')
    check(written['currency'] == 'USD' and written['year'] == 2018, 'currency and year')
    sweeps = {s['parameter']: s for s in written['sweeps']}
    for p in ['cost.first_stage_reuses', 'cost.launches_per_year', 'cost.learning_factor', 'cost.recovery_fraction', 'cost.refurbishment_fraction']:
        check(p in sweeps, f'no sweep of {p}')
        stem = p.split('.', 1)[1]
        for ext in ['csv', 'png', 'svg']:
            path = os.path.join(out, f'{stem}.{ext}')
            check(os.path.exists(path) and os.path.getsize(path) > 0, f'no {stem}.{ext}')
    for ext in ['csv', 'png', 'svg']:
        check(os.path.exists(os.path.join(out, f'reuses_x_total_launches.{ext}')), f'no grid .{ext}')
    reuses = sweeps['cost.first_stage_reuses']
    check(reuses['values'] == list(range(1, 21)), 'reuses 1-20')
    check([s['total_launches'] for s in reuses['series']] == [50, 100, 200], 'series of 50/100/200 launches')
    check(list(range(1, 51)) == sweeps['cost.launches_per_year']['values'], 'launches per year 1-50')
    for s in reuses['series']:
        for key in ['label', 'total_launches', 'price_per_flight', 'expendable_price_per_flight']:
            check(key in s, f'series without {key}')
    # The design's own parameters (10 reuses, 100 launches, 20 a year): the price `srlv cost` gives.
    c = json.loads(subprocess.run([srlv, 'cost', '--config', design, '--json'], capture_output=True, text=True).stdout)['cost']
    at100 = reuses['series'][1]
    check(abs(at100['price_per_flight'][9] - c['price_per_flight']) <= 1e-9 * c['price_per_flight'],
          f'10 reuses, 100 launches: {at100["price_per_flight"][9]} against srlv cost {c["price_per_flight"]}')
    check(abs(at100['expendable_price_per_flight'][9] - c['expendable_twin']['price_per_flight']) <= 1e-9 * c['price_per_flight'],
          'the twin against srlv cost\'s expendable_twin')
    # Break-even: the first number of reuses whose price is at most the twin's.
    for s in reuses['series']:
        first = next((n for n, p, e in zip(reuses['values'], s['price_per_flight'], s['expendable_price_per_flight']) if p <= e), None)
        check(written['break_even_reuses'][str(s['total_launches'])] == first, f'break-even over {s["total_launches"]} launches')

# An expendable design has no twin to compare with: refused, naming the field.
with tempfile.TemporaryDirectory() as out:
    text = re.sub(r'mode:\s*RTLS', 'mode: EXPENDABLE', open(design).read())
    path = os.path.join(out, 'expendable.pbtxt')
    open(path, 'w').write(text)
    r = subprocess.run([srlv, 'sweep', '--config', path, '--out', os.path.join(out, 'sweep')], capture_output=True, text=True)
    check(r.returncode == 2, f'expendable design: exit {r.returncode}, not 2')
    check(re.search(r'expendable\.pbtxt:\d+: reuse\.mode: ', r.stderr), f'expendable design: message {r.stderr!r}')

for f in failures:
    print('FAIL', f)
print(f'{0 if failures else 1} passed, {1 if failures else 0} failed')
sys.exit(1 if failures else 0)
