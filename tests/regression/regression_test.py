"""Golden regression results: fixed-seed answers of the real executable, compared with the files in
tests/regression/golden/ (see README.md beside this file).

These pin behaviour, they do not validate it (the thesis's tables do that in tests/validation): a
change that moves an answer fails here until its commit updates the goldens on purpose and says why.

  regression_test.py SRLV EXAMPLES_DIR GOLDEN_DIR WORK_DIR [--update]

Tolerance: integers, booleans and strings exactly; reals to a relative 1e-9 (absolute 1e-9 near 0).
The campaigns promise the same answer bit for bit for the same config and seed whatever serves them
(DESIGN.md, Reliability), and JSON keeps every digit of a double, so 1e-9 only forgives nothing a
model or algorithm change could hide behind: those move figures by far more.
"""
import json, math, os, shutil, subprocess, sys

srlv, examples, golden_dir, work = sys.argv[1:5]
update = '--update' in sys.argv[5:]
REL, ABS = 1e-9, 1e-9
# Figures of the run, not of the answer: how long it took and who served it.
VOLATILE = {'wall_time_s', 'threads', 'evaluator_processes', 'reassigned_candidates', 'dropped_results'}
failures = []


def run(*args, timeout=600):
    p = subprocess.run([srlv, *args], capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        failures.append(f'srlv {" ".join(args)}: exit {p.returncode}\n{p.stderr[-2000:]}')
    return p.stdout


def differences(expected, actual, path=''):
    """The places where `actual` departs from `expected`, as 'path: expected -> actual' lines."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        out = []
        for k in sorted(set(expected) | set(actual)):
            if k in VOLATILE:
                continue
            if k not in actual or k not in expected:
                out.append(f'{path}.{k}: {"missing" if k not in actual else "new"}')
            else:
                out += differences(expected[k], actual[k], f'{path}.{k}')
        return out
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            return [f'{path}: {len(expected)} items -> {len(actual)}']
        return [d for i, (e, a) in enumerate(zip(expected, actual)) for d in differences(e, a, f'{path}[{i}]')]
    number = lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
    if number(expected) and number(actual) and (isinstance(expected, float) or isinstance(actual, float)):
        if math.isnan(expected) and math.isnan(actual):
            return []
        if abs(expected - actual) <= max(ABS, REL * max(abs(expected), abs(actual))):
            return []
        return [f'{path}: {expected!r} -> {actual!r}']
    return [] if expected == actual and type(expected) is type(actual) else [f'{path}: {expected!r} -> {actual!r}']


def compare(case, name, actual):
    golden = os.path.join(golden_dir, case, name)
    if update:
        os.makedirs(os.path.dirname(golden), exist_ok=True)
        with open(golden, 'w') as f:
            json.dump(actual, f, indent=2, sort_keys=True)
            f.write('\n')
        return
    if not os.path.exists(golden):
        failures.append(f'{case}/{name}: no golden (run with --update and commit it, saying why)')
        return
    with open(golden) as f:
        expected = json.load(f)
    diff = differences(expected, actual)
    if diff:
        shown = '\n    '.join(diff[:25]) + (f'\n    ... and {len(diff) - 25} more' if len(diff) > 25 else '')
        failures.append(f'{case}/{name}: {len(diff)} difference(s) from the golden\n    {shown}')


def load(path):
    with open(path) as f:
        return json.load(f)


def campaign(case, config, generations, *extra):
    """A fixed-seed campaign in this process's threads: its optimum, and the optimum's flight and cost."""
    out = os.path.join(work, case)
    shutil.rmtree(out, ignore_errors=True)
    run('optimize', '--config', config, '--out', out, '--evaluators', '0', '--seed', '1', '--generations', str(generations),
        '--quiet', *extra)
    for name in ('optimum.json', 'flight.json', 'cost.json'):
        path = os.path.join(out, name)
        if os.path.exists(path):
            compare(case, name, load(path))
        else:
            failures.append(f'{case}: the campaign wrote no {name}')


os.makedirs(work, exist_ok=True)

# 1. The reference campaign (examples/reference_500kg_rp1.pbtxt) at a small budget: 80 generations of
#    4 x 20 (6 400 evaluations) reach the orbit with seed 1, and the return search runs in full.
campaign('reference', os.path.join(examples, 'reference_500kg_rp1.pbtxt'), 80)

# 2. The SES-10 example (Falcon 9 FT, a fixed design): its vehicle and cost, and its flight.
ses10 = os.path.join(examples, 'falcon9_ft_ses10.pbtxt')
cost = run('cost', '--config', ses10, '--json')
if cost:
    compare('ses10', 'cost.json', json.loads(cost))
flight = run('simulate', '--config', ses10, '--json', '--out', os.path.join(work, 'ses10-flight'))
if flight:
    compare('ses10', 'flight.json', json.loads(flight))

# 3. A study variant: the DRL study's one-engine LOX/RP-1 vehicle (examples/studies/4_drl.pbtxt,
#    variant rp1_e1), its problem as `srlv study --dry-run` writes it, optimised at 80 generations.
study = os.path.join(work, 'study-drl')
shutil.rmtree(study, ignore_errors=True)
run('study', '--config', os.path.join(examples, 'studies', '4_drl.pbtxt'), '--out', study, '--dry-run')
campaign('study_drl_rp1_e1', os.path.join(study, 'variants', 'rp1_e1', 'problem.pbtxt'), 80)

if update:
    print(f'goldens written to {golden_dir}')
for f in failures:
    print('FAIL:', f)
print(f'{len(failures)} failure(s)')
sys.exit(1 if failures else 0)
