#!/usr/bin/env python3
"""srlv sensitivity and srlv montecarlo on the real executable (issue 12), threads in this process.

sensitivity: the sensitivity.json contract and files, --json printing it; the CER bounds of every
element against `srlv cost --json`'s bounds (the one implementation of exp(+-SE)); the engines-only
bounds against the engines' share of the TFU times exp(+-SE) with the engine CER's SE of thesis Table
5.3 (0.3469); the f1 row against Eq. 5.4 (development is proportional to f1, so the price moves by
1.08 x the amortised development x df1 / f1); a ~17 % stage-length change moving the price well
under 1 % (the thesis's qualitative result); a `sensitivity` block replacing the default set, and
bad blocks refused with file:line (exit 2).
montecarlo: the montecarlo.json contract; the same seed giving the same file with 1 and 2 threads;
sample i's values depending on the seed and i alone (a shorter run is a prefix of a longer one);
the statistics recomputed from samples.csv (mean, n-1 standard deviation, type-7 percentiles); the
uniform draws inside their ranges.
Usage: uncertainty_test.py SRLV EXAMPLES_DIR"""
import csv, json, math, os, re, subprocess, sys, tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures

srlv, examples = sys.argv[1:3]

def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)

design = os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')
design_text = open(design).read()
cost = json.loads(subprocess.run([srlv, 'cost', '--config', design, '--json'], capture_output=True, text=True, timeout=60).stdout)['cost']

# --- sensitivity, the default set ---
with tempfile.TemporaryDirectory() as out:
    r = subprocess.run([srlv, 'sensitivity', '--config', design, '--out', out, '--json'], capture_output=True, text=True, timeout=300)
    check(r.returncode == 0, f'sensitivity exited {r.returncode}: {r.stderr}')
    printed = json.loads(r.stdout)
    written = json.load(open(os.path.join(out, 'sensitivity.json')))
    check(printed == written, '--json does not print sensitivity.json')
    for f in ['sensitivity.csv', 'tornado.png', 'tornado.svg']:
        check(os.path.exists(os.path.join(out, f)) and os.path.getsize(os.path.join(out, f)) > 0, f'no {f}')
    nominal = written['nominal']
    check(close(nominal['price_per_flight'], cost['price_per_flight'], 1e-12), 'nominal price is not srlv cost\'s')
    rows = written['rows']
    for row in rows:
        for key in ['parameter', 'change', 'relative', 'gtow_kg', 'price_per_flight', 'gtow_change_pct', 'price_change_pct', 'orbit_reached', 'landed']:
            check(key in row, f'row without {key}: {row.get("parameter")}')
    by = {}
    for row in rows:
        by.setdefault(row['parameter'], []).append(row)
    expected = ['model_factors.vacuum_thrust', 'model_factors.isp', 'propulsion_constants.unused_propellant_fraction', 'liquid_constants.ullage_fraction',
                'model_factors.stage_length', 'model_factors.stage_inert_mass', 'reuse.hardware_mass_fraction', 'cost.transcost.f1', 'cost.transcost.f3',
                'cost.transcost.f10_development', 'cost.transcost.f10_manufacturing', 'cost.transcost.f11_manufacturing', 'cost.transcost.fc',
                'cost.learning_factor', 'cost.launches_per_year', 'cost.recovery_fraction', 'cost.refurbishment_fraction']
    check(sorted(by) == sorted(expected), f'default set: {sorted(by)}')
    # f_c up to 1.0 (vertical assembly on the pad): one row, from the thesis's nominal 0.7 to 1.0.
    fc = by.get('cost.transcost.fc', [])
    check(len(fc) == 1 and close(fc[0]['value'], 1.0, 1e-12), f'f_c rows {fc}')
    # The learning factor over 0.75-0.95 from the design's 0.9.
    check(sorted(round(x['value'], 12) for x in by.get('cost.learning_factor', [])) == [0.75, 0.95], 'learning factor 0.75-0.95')
    # Eq. 5.4: development is proportional to f1 (1.2 for a reusable design).
    for row in by.get('cost.transcost.f1', []):
        expected_change = 100 * 1.08 * cost['development_amortized'] * row['change'] / 1.2 / cost['price_per_flight']
        check(close(row['price_change_pct'], expected_change, 1e-9), f'f1 {row["change"]:+}: {row["price_change_pct"]} % against Eq. 5.4 {expected_change} %')
        check(row['gtow_change_pct'] == 0, 'a cost factor moved the GTOW')
    # The thesis: a ~20 % length change moves the price by well under 1 %.
    for row in by.get('model_factors.stage_length', []):
        check(abs(row['change']) > 0.15 and abs(row['price_change_pct']) < 1.0, f'stage length {row["change"]:+.3f}: price {row["price_change_pct"]:+.3f} %')
    # Vehicle rows that miss the orbit say so, with the reason.
    for row in rows:
        if not row['orbit_reached']:
            check(row['reason'] != '', f'{row["parameter"]} misses the orbit without a reason')
    # CER bounds, every element: the bounds `srlv cost` prints (one implementation of C exp(+-SE)).
    b = written['cer_bounds']
    tfu = cost['bounds']['tfu']
    check(close(b['all']['vehicle_tfu_low_pct'], 100 * (tfu['low'] / tfu['value'] - 1), 1e-9), 'all-CER vehicle TFU low against srlv cost')
    check(close(b['all']['vehicle_tfu_high_pct'], 100 * (tfu['high'] / tfu['value'] - 1), 1e-9), 'all-CER vehicle TFU high against srlv cost')
    check(len(b['all']['stages']) == 2 and len(b['engines']['stages']) == 2, 'a bound per stage')
    # Engines only: their share of the TFU times exp(+-0.3469) - 1 (Table 5.3's SE of the engine CER).
    engines = sum(i['tfu'] for i in cost['items'] if i['cer'] == 'engine')
    for key, sign in [('vehicle_tfu_low_pct', -1), ('vehicle_tfu_high_pct', +1)]:
        want = 100 * engines * (math.exp(sign * 0.3469) - 1) / cost['tfu']
        check(close(b['engines'][key], want, 1e-9), f'engines {key}: {b["engines"][key]} against {want}')
    check(b['all']['price_low'] < nominal['price_per_flight'] < b['all']['price_high'], 'price between its CER bounds')

# --- a sensitivity block replaces the default set; bad blocks are refused with file:line ---
with tempfile.TemporaryDirectory() as out:
    path = os.path.join(out, 'design.pbtxt')
    open(path, 'w').write(design_text + '\nsensitivity {\n  parameter { path: "cost.transcost.fc" change: 0.3 relative: false }\n'
                          '  parameter { path: "model_factors.stage_inert_mass" change: 0.1 one_sided: true }\n}\n')
    r = subprocess.run([srlv, 'sensitivity', '--config', path, '--out', os.path.join(out, 's'), '--json'], capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f'block: exit {r.returncode}: {r.stderr}')
    if r.returncode == 0:
        rows = json.loads(r.stdout)['rows']
        check([(x['parameter'], round(x['value'], 12)) for x in rows] == [('cost.transcost.fc', 1.0), ('cost.transcost.fc', 0.4), ('model_factors.stage_inert_mass', 1.1)],
              f'block rows: {[(x["parameter"], x["value"]) for x in rows]}')
    lines = design_text.count('\n')
    for block, field in [('parameter { path: "cost.transcost.nope" change: 0.1 }', 'cost.transcost.nope'),
                         ('parameter { path: "cost.transcost.f1" change: -0.1 }', 'change'),
                         ('parameter { path: "stage[7].burn_time_s" change: 1 }', 'stage[7].burn_time_s')]:
        open(path, 'w').write(design_text + '\nsensitivity {\n  ' + block + '\n}\n')
        r = subprocess.run([srlv, 'sensitivity', '--config', path, '--out', os.path.join(out, 'bad')], capture_output=True, text=True, timeout=60)
        check(r.returncode == 2, f'{block}: exit {r.returncode}, not 2 ({r.stderr})')
        m = re.search(r'design\.pbtxt:(\d+): ([^:]+): ', r.stderr)
        check(m and int(m.group(1)) == lines + 3 and field in m.group(2), f'{block}: message {r.stderr!r}')

# --- montecarlo over cost factors ---
def type7(sorted_values, q):
    h = q * (len(sorted_values) - 1)
    k = math.floor(h)
    return sorted_values[-1] if k + 1 >= len(sorted_values) else sorted_values[k] + (h - k) * (sorted_values[k + 1] - sorted_values[k])

with tempfile.TemporaryDirectory() as out:
    path = os.path.join(out, 'design.pbtxt')
    open(path, 'w').write(design_text + '\nsensitivity {\n'
                          '  parameter { path: "cost.transcost.f1" change: 0.1 }\n'
                          '  parameter { path: "cost.transcost.f3" change: 0.1 distribution: NORMAL }\n'
                          '  parameter { path: "cost.transcost.fc" change: 0.3 one_sided: true distribution: TRIANGULAR }\n'
                          '  parameter { path: "cost.learning_factor" change: 0.05 change_down: 0.15 }\n'
                          '  cer_errors: true\n}\n')
    runs = {}
    for name, args in [('t1', ['--threads', '1', '--samples', '250']), ('t2', ['--threads', '2', '--samples', '250']), ('short', ['--threads', '2', '--samples', '40'])]:
        d = os.path.join(out, name)
        r = subprocess.run([srlv, 'montecarlo', '--config', path, '--seed', '7', '--out', d, '--json'] + args, capture_output=True, text=True, timeout=300)
        check(r.returncode == 0, f'montecarlo {name}: exit {r.returncode}: {r.stderr}')
        runs[name] = (r.stdout, d)
    printed, d1 = runs['t1']
    mc = json.loads(printed)
    check(mc == json.load(open(os.path.join(d1, 'montecarlo.json'))), '--json does not print montecarlo.json')
    for key in ['samples', 'seed', 'price_per_flight', 'gtow_kg', 'orbit_share', 'landed_share']:
        check(key in mc, f'montecarlo.json without {key}')
    for key in ['nominal', 'mean', 'sd', 'p5', 'p50', 'p95']:
        check(key in mc['price_per_flight'] and key in mc['gtow_kg'], f'statistics without {key}')
    check(mc['samples'] == 250 and mc['seed'] == 7, 'samples and seed')
    check(runs['t1'][0].replace(d1, '') == runs['t2'][0].replace(runs['t2'][1], ''), '1 and 2 threads give different statistics')
    samples = list(csv.DictReader(open(os.path.join(d1, 'samples.csv'))))
    check(open(os.path.join(d1, 'samples.csv')).read() == open(os.path.join(runs['t2'][1], 'samples.csv')).read(), '1 and 2 threads give different samples')
    short = open(os.path.join(runs['short'][1], 'samples.csv')).read().splitlines()
    check(open(os.path.join(d1, 'samples.csv')).read().splitlines()[:41] == short, 'sample i depends on more than the seed and i')
    price_column = next(k for k in samples[0] if k.startswith('price_per_flight'))
    prices = sorted(float(s[price_column]) for s in samples if s['built'] == 'true')
    check(len(prices) == 250, f'{len(prices)} of 250 samples built')
    mean = sum(prices) / len(prices)
    sd = math.sqrt(sum((p - mean) ** 2 for p in prices) / (len(prices) - 1))
    # samples.csv holds the prices to 1e-4 k: compare to that.
    check(abs(mc['price_per_flight']['mean'] - mean) < 1e-3, f'mean {mc["price_per_flight"]["mean"]} against samples.csv {mean}')
    check(abs(mc['price_per_flight']['sd'] - sd) < 1e-3, f'sd {mc["price_per_flight"]["sd"]} against samples.csv {sd}')
    for key, q in [('p5', 0.05), ('p50', 0.5), ('p95', 0.95)]:
        check(abs(mc['price_per_flight'][key] - type7(prices, q)) < 1e-3, f'{key} against samples.csv')
    f1 = [float(s['cost.transcost.f1']) for s in samples]
    check(min(f1) >= 1.1 and max(f1) <= 1.3, 'f1 drawn outside 1.2 +- 0.1')
    fc = [float(s['cost.transcost.fc']) for s in samples]
    check(min(fc) >= 0.7 and max(fc) <= 1.0, 'f_c drawn outside 0.7 .. 1.0')
    learning = [float(s['cost.learning_factor']) for s in samples]
    check(min(learning) >= 0.75 and max(learning) <= 0.95, 'learning factor drawn outside 0.75 .. 0.95')
    # Uniform over 1.1 .. 1.3: mean 1.2 within 4 standard errors (sd 0.2 / sqrt(12)).
    check(abs(sum(f1) / len(f1) - 1.2) < 4 * 0.2 / math.sqrt(12) / math.sqrt(len(f1)), 'f1 draws not centred on 1.2')
    # Only cost parameters: the vehicle is the nominal one, so its GTOW does not vary.
    check(mc['gtow_kg']['sd'] < 1e-9 * mc['gtow_kg']['nominal'] and close(mc['gtow_kg']['mean'], mc['gtow_kg']['nominal'], 1e-12), 'cost-only samples moved the GTOW')
    for f in ['samples.csv', 'price_per_flight_histogram.png', 'price_per_flight_histogram.svg', 'convergence.png', 'convergence.svg']:
        check(os.path.exists(os.path.join(d1, f)), f'no {f}')

exit_with_failures(passed='uncertainty: all checks passed')
