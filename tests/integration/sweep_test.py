#!/usr/bin/env python3
"""srlv sweep on the real executable (issue 11): the sweep.json contract, the files (a CSV per sweep,
PNG and SVG plots), --json printing sweep.json, the points agreeing with `srlv cost` at the design's
own cost parameters, the break-even from the reuses series, and an expendable design refused with
its file:line:field (exit 2); --reoptimize as a study over 2 evaluator processes, each point's
price the one `srlv cost` gives the same vehicle there.
Usage: sweep_test.py SRLV EXAMPLES_DIR"""
import json, os, re, subprocess, sys, tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, next_domain

srlv, examples = sys.argv[1:3]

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

# --reoptimize: a study over 2 evaluator processes (loopback DDS, a domain of its own). The problem is
# the reference design with one pitch point free in +-0.001 deg: the vehicle, so its price, is the
# design's whatever the optimiser picks, so each re-optimised point's price must be what `srlv cost`
# gives the reference design at that point, and the expendable twin's what it gives the twin.
def cost_at(field, value):
    text = re.sub(rf'{field}: [0-9.]+', f'{field}: {value}', open(design).read())
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'design.pbtxt')
        open(path, 'w').write(text)
        return json.loads(subprocess.run([srlv, 'cost', '--config', path, '--json'], capture_output=True, text=True).stdout)['cost']

with tempfile.TemporaryDirectory() as out:
    problem = os.path.join(out, 'problem.pbtxt')
    text = open(design).read().replace('pitch_deg { value: 0.057 }', 'pitch_deg { min: 0.056 max: 0.058 }')
    check('min: 0.056' in text, 'the reference design no longer has the pitch point this test frees')
    open(problem, 'w').write(text + '\noptimizer { algorithm: "DE" variant: JDE islands: 2 population: 5 generations: 3 seed: 3 }\n'
                                   'reuse_optimizer { algorithm: "IHS" memory_size: 5 improvisations: 16 batch: 8 }\n')
    for parameter, values, field, campaigns in [('cost.first_stage_reuses', [1, 10], 'first_stage_reuses', 3),  # one twin: it has no reuses
                                                ('cost.learning_factor', [0.85, 0.9], 'learning_factor', 4)]:  # a twin per point
        sweep_dir = os.path.join(out, field)
        args = [srlv, 'sweep', '--config', problem, '--out', sweep_dir, '--reoptimize', '--parameter', parameter,
                '--values', ','.join(map(str, values)), '--evaluators', '2', '--domain', str(next_domain()),
                '--quiet', '--json']
        r = subprocess.run(args, capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, f'--reoptimize {parameter}: exit {r.returncode}: {r.stderr[-500:]}')
        if r.returncode != 0:
            continue
        printed = json.loads(r.stdout)
        check(printed == json.load(open(os.path.join(sweep_dir, 'sweep.json'))), f'--reoptimize {parameter}: --json does not print sweep.json')
        rows = {v['name']: v for v in json.load(open(os.path.join(sweep_dir, 'study.json')))['variants']}
        check(len(rows) == campaigns and printed['campaigns'] == campaigns, f'{parameter}: {sorted(rows)}, not {campaigns} campaigns')
        (s,) = printed['sweeps']
        check(s['parameter'] == parameter and s['values'] == values, f'{parameter}: sweep {s["parameter"]} {s["values"]}')
        for k, v in enumerate(values):
            c = cost_at(field, v)
            row = rows.get(f'{field}-{v:g}', {})
            check(row.get('orbit_reached') is True and row.get('landed') is True, f'{parameter} {v}: the reference vehicle does not reach orbit and land')
            check(abs(s['series'][0]['price_per_flight'][k] - c['price_per_flight']) <= 1e-9 * c['price_per_flight'],
                  f'{parameter} {v}: re-optimised {s["series"][0]["price_per_flight"][k]} against srlv cost {c["price_per_flight"]}')
            twin = rows.get(f'{field}-{v:g}_expendable' if campaigns == 4 else 'expendable', {})
            check(abs(twin.get('price_per_flight', 0) - c['expendable_twin']['price_per_flight']) <= 1e-9 * c['price_per_flight'],
                  f'{parameter} {v}: twin {twin.get("price_per_flight")} against srlv cost {c["expendable_twin"]["price_per_flight"]}')
        if field == 'first_stage_reuses':
            # The twin (the same stages, all the propellant burnt) overshoots the orbit: not a design,
            # so no price in the sweep and no break-even.
            twin_valid = rows['expendable']['orbit_reached'] is True
            check(all((p is not None) == twin_valid for p in s['series'][0]['expendable_price_per_flight']), 'twin prices only where it reaches orbit')
            check(list(printed['break_even_reuses']) == ['100'], 'break-even at the problem\'s 100 launches')
        # --resume of a finished sweep runs no campaign again and gives the same sweep.
        r = subprocess.run(args[:-1] + ['--resume'], capture_output=True, text=True, timeout=120)
        check(r.returncode == 0 and json.load(open(os.path.join(sweep_dir, 'sweep.json'))) == printed, f'--resume {parameter}: exit {r.returncode}')
    for bad, pattern in [(['--reoptimize', '--parameter', 'cost.total_laun'], r'--parameter: cost\.total_laun not in \{cost\.first_stage_reuses'),
                         (['--values', '1,2'], r'--values requires --reoptimize'),
                         (['--reoptimize', '--values', '1,2', '--evaluators', '0', '--threads', '5000'], r'--threads')]:
        r = subprocess.run([srlv, 'sweep', '--config', problem, '--out', os.path.join(out, 'bad'), *bad], capture_output=True, text=True, timeout=60)
        check(r.returncode == 2 and re.search(pattern, r.stderr), f'{bad}: exit {r.returncode}, {r.stderr!r}')

exit_with_failures()
