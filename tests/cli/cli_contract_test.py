#!/usr/bin/env python3
"""The command-line contracts of DESIGN.md on the real executable: JSON fields of `vehicle --json`,
exit status 2 and file:line:field for bad configs, and unknown commands refused.
Usage: cli_contract_test.py SRLV EXAMPLES_DIR TEST_DATA_DIR"""
import json, os, re, subprocess, sys, tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, next_domain

srlv, examples, data = sys.argv[1:4]

def run(*args):
    return subprocess.run([srlv, *args], capture_output=True, text=True, timeout=120)

# vehicle --json: one JSON object with the fields of the contract.
r = run('vehicle', '--config', os.path.join(examples, 'falcon9_ft_ses10.pbtxt'), '--json')
check(r.returncode == 0, f'vehicle --json exited {r.returncode}: {r.stderr}')
out = json.loads(r.stdout) if r.returncode == 0 else {}
for stage in out.get('stages', []):
    for key in ['thrust_vac_N', 'isp_vac_s', 'mass_flow_kgps', 'propellant_mass_kg', 'engine_mass_kg',
                'inert_mass_kg', 'length_m', 'expansion_ratio']:
        check(key in stage, f'vehicle --json: a stage lacks {key}')
for key in ['gtow_kg', 'inert_mass_kg', 'fairing_mass_kg', 'length_m']:
    check(key in out.get('vehicle', {}), f'vehicle --json: vehicle lacks {key}')
check(len(out.get('stages', [])) == 2, 'vehicle --json: the Falcon 9 has two stages')

# Sea level: a nozzle whose exit pressure is below 0.4 of the ambient separates there (Summerfield's
# criterion, Sutton and Biblarz section 3.3): no sea-level thrust or Isp (null, and the flag), never a
# negative number. The reference design's exit pressures (examples): 0.6772 bar (stage 1, above
# 0.4 x 1.01325 = 0.405 bar) and 0.03849 bar (stage 2, a vacuum engine).
r = run('vehicle', '--config', os.path.join(examples, 'reference_500kg_rp1_design.pbtxt'), '--json')
stages = json.loads(r.stdout).get('stages', []) if r.returncode == 0 else []
check(len(stages) == 2, f'vehicle --json of the reference design: {r.returncode} {r.stderr[-200:]}')
if len(stages) == 2:
    first, second = stages
    check(first['operable_at_sea_level'] is True and first['thrust_sl_N'] > 0 and 0 < first['isp_sl_s'] < first['isp_vac_s'],
          f'the first stage works at sea level, below its vacuum Isp: {first["thrust_sl_N"]}, {first["isp_sl_s"]}')
    check(second['operable_at_sea_level'] is False and second['thrust_sl_N'] is None and second['isp_sl_s'] is None,
          f'the vacuum stage is not operable at sea level: {second["thrust_sl_N"]}, {second["isp_sl_s"]}')
text = run('vehicle', '--config', os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')).stdout
check('not operable at sea level' in text and not re.search(r'sea-level (thrust|Isp).*\s-\d', text), 'srlv vehicle prints a negative sea-level value')
for stage in out.get('stages', []):
    check('tfu_cost' in stage, 'vehicle --json: a stage lacks tfu_cost')

# cost --json: the cost object of the contract, in the currency and year of the config (USD, 2018).
r = run('cost', '--config', os.path.join(examples, 'falcon9_ft_ses10.pbtxt'), '--json')
check(r.returncode == 0, f'cost --json exited {r.returncode}: {r.stderr}')
cost = json.loads(r.stdout).get('cost', {}) if r.returncode == 0 else {}
for key in ['tfu', 'development', 'development_amortized', 'manufacturing', 'operations', 'recovery',
            'refurbishment', 'cost_per_flight', 'price_per_flight', 'price_per_kg', 'currency', 'year', 'convention']:
    check(key in cost, f'cost --json: cost lacks {key}')
check(cost.get('currency') == 'USD' and cost.get('year') == 2018, f'cost --json: currency/year {cost.get("currency")} {cost.get("year")}')
check(cost.get('convention') == 'CORRECTED', f'cost --json: convention {cost.get("convention")} (default CORRECTED)')
# DRL (the example) recovers at 50 % of operations by default.
if cost:
    check(abs(cost['recovery'] - 0.5 * cost['operations']) < 1e-6 * cost['operations'], 'cost --json: DRL recovery is not half the operations')

# simulate --json --out DIR: the ascent and descent fields, and one CSV with a header per phase.
with tempfile.TemporaryDirectory() as out_dir:
    r = run('simulate', '--config', os.path.join(examples, 'falcon9_ft_ses10.pbtxt'), '--json', '--out', out_dir)
    check(r.returncode == 0, f'simulate exited {r.returncode}: {r.stderr}')
    sim = json.loads(r.stdout) if r.returncode == 0 else {}
    for key in ['meco_time_s', 'meco_altitude_m', 'meco_downrange_m', 'meco_speed_mps', 'max_dynamic_pressure_Pa',
                'final_altitude_m', 'final_eccentricity', 'final_inclination_deg', 'orbit_reached', 'violations']:
        check(key in sim.get('ascent', {}), f'simulate --json: ascent lacks {key}')
    for key in ['boostback_time_s', 'reentry_start_altitude_m', 'reentry_end_altitude_m', 'landing_burn_start_altitude_m',
                'landing_altitude_m', 'landing_speed_mps', 'landing_distance_m', 'max_dynamic_pressure_Pa',
                'propellant_left_kg', 'landed']:
        check(key in sim.get('descent', {}), f'simulate --json: descent lacks {key}')
    files = sorted(os.listdir(out_dir))
    for name in ['stage1_burn.csv', 'stage2_burn.csv', 'descent_landing_burn.csv']:
        check(name in files, f'simulate --out: no {name} in {files}')
    if 'stage1_burn.csv' in files:
        header = open(os.path.join(out_dir, 'stage1_burn.csv')).readline().strip().split(',')
        for column in ['t_s', 'x_m', 'mass_kg', 'altitude_m', 'dynamic_pressure_Pa', 'heat_flux_W_per_m2']:
            check(column in header, f'simulate --out: stage1_burn.csv lacks the column {column}')

# optimize --out DIR: optimum.json with the contract's fields, optimum.pbtxt that simulate flies again.
with tempfile.TemporaryDirectory() as out_dir:
    r = run('optimize', '--config', os.path.join(examples, 'reference_500kg_rp1.pbtxt'), '--out', out_dir,
            '--generations', '3', '--seed', '2', '--evaluators', '2', '--domain', str(next_domain()), '--quiet')
    check(r.returncode == 0, f'optimize exited {r.returncode}: {r.stderr[-300:]}')
    if r.returncode == 0:
        optimum = json.load(open(os.path.join(out_dir, 'optimum.json')))
        for key in ['fitness', 'design_vector', 'parameters', 'price_per_flight', 'gtow_kg', 'feasible', 'evaluations']:
            check(key in optimum, f'optimum.json lacks {key}')
        check(isinstance(optimum.get('fitness'), list) and isinstance(optimum.get('design_vector'), list),
              'optimum.json: fitness and design_vector must be arrays')
        check(optimum.get('evaluations') == 3 * 4 * 20, f'optimum.json: {optimum.get("evaluations")} evaluations for 3 generations of 4 x 20')
        for name in ['generations.csv', 'summary.txt', 'optimum.pbtxt']:
            check(os.path.exists(os.path.join(out_dir, name)), f'optimize wrote no {name}')
        r = run('simulate', '--config', os.path.join(out_dir, 'optimum.pbtxt'), '--json')
        check(r.returncode == 0, f'simulate of optimum.pbtxt exited {r.returncode}: {r.stderr[-300:]}')

# Every results folder a command writes names the build that wrote it: version.txt holds what
# `srlv --version` prints (issue 14, section 5), for simulate, sweep, sensitivity, montecarlo and
# study (a campaign's folder, optimize's, is checked by tests/integration/lifecycle_test.py).
version = run('--version')
check(version.returncode == 0 and re.match(r'srlv \d+\.\d+\.\d+ \(git \w+\)\n$', version.stdout), f'srlv --version: {version.stdout!r}')
# Every executable answers --version with the same text (DESIGN.md: the four executables).
for service in ['srlv-coordinator', 'srlv-evaluator', 'srlv-monitor']:
    r = subprocess.run([os.path.join(os.path.dirname(srlv), service), '--version'], capture_output=True, text=True, timeout=30)
    check(r.returncode == 0 and r.stdout == version.stdout, f'{service} --version: exit {r.returncode}, {r.stdout!r} {r.stderr[-200:]!r}')

# Options out of their range are bad input (exit 2) naming the option: a negative seed or count is not
# read as 2^64 - 1, a campaign has at least one generation and at most 256 evaluator processes.
reference = os.path.join(examples, 'reference_500kg_rp1.pbtxt')
with tempfile.TemporaryDirectory() as scratch:
    coordinator = os.path.join(os.path.dirname(srlv), 'srlv-coordinator')
    for args, option in [(['optimize', '--config', reference, '--out', scratch, '--seed', '-1'], '--seed'),
                         (['optimize', '--config', reference, '--out', scratch, '--evaluators', '-1'], '--evaluators'),
                         (['optimize', '--config', reference, '--out', scratch, '--evaluators', '100000'], '--evaluators'),
                         (['optimize', '--config', reference, '--out', scratch, '--generations', '0'], '--generations'),
                         (['study', '--config', reference, '--out', scratch, '--evaluators', '-2'], '--evaluators'),
                         (['montecarlo', '--config', reference, '--samples', '2', '--seed', '-5', '--out', scratch], '--seed'),
                         ([coordinator, '--config', reference, '--campaign', 'c', '--out', scratch, '--seed', '-1'], '--seed'),
                         ([coordinator, '--config', reference, '--campaign', 'c', '--out', scratch, '--generations', '0'],
                          '--generations')]:
        command = args if args[0] == coordinator else [srlv, *args]
        r = subprocess.run(command, capture_output=True, text=True, timeout=60)
        check(r.returncode == 2 and option in r.stderr, f'{" ".join(args[:1] + args[-2:])}: exit {r.returncode}, {r.stderr[-200:]!r}')
    check(not os.listdir(scratch), f'an option refused still wrote {os.listdir(scratch)}')

design = os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')
with tempfile.TemporaryDirectory() as work:
    study = os.path.join(work, 'study.pbtxt')
    open(study, "w").write(f'base: "{os.path.abspath(os.path.join(examples, "reference_500kg_rp1.pbtxt"))}"\n'
                           'set { path: "optimizer.islands" value: "1" } set { path: "optimizer.population" value: "5" }\n'
                           'set { path: "reuse_optimizer.memory_size" value: "4" } set { path: "reuse_optimizer.improvisations" value: "8" }\n'
                           'variant { name: "rtls" } variant { name: "exp" set { path: "reuse.mode" value: "EXPENDABLE" } }\n')
    commands = {'simulate': ['simulate', '--config', design],
                'sweep': ['sweep', '--config', design],
                'sensitivity': ['sensitivity', '--config', design],
                'montecarlo': ['montecarlo', '--config', design, '--samples', '4', '--seed', '1'],
                'study': ['study', '--config', study, '--evaluators', '0', '--generations', '2', '--quiet']}
    for name, args in commands.items():
        out_dir = os.path.join(work, name)
        r = run(*args, '--out', out_dir)
        check(r.returncode == 0, f'{name} --out exited {r.returncode}: {r.stderr[-300:]}')
        path = os.path.join(out_dir, 'version.txt')
        check(os.path.exists(path) and open(path).read() == version.stdout,
              f'{name} --out: version.txt {open(path).read() if os.path.exists(path) else "missing"!r}, srlv --version {version.stdout!r}')

# A study override out of the config's range table (Stage.engines [1, 64]; NaN and inf refused
# everywhere) is bad input as the same value in a config file: exit 2 before anything runs, naming
# the study file, the override's line and the field.
with tempfile.TemporaryDirectory() as work:
    for path, value in [('stage[0].engines', '65'), ('mission.payload_mass_kg', 'nan'), ('stage[0].burn_time_s', 'inf')]:
        study = os.path.join(work, 'study.pbtxt')
        open(study, 'w').write(f'base: "{os.path.abspath(os.path.join(examples, "reference_500kg_rp1.pbtxt"))}"\n'
                               f'variant {{ name: "v"\n  set {{ path: "{path}" value: "{value}" }} }}\n')
        r = run('study', '--config', study, '--out', os.path.join(work, 'out'), '--evaluators', '0', '--dry-run')
        check(r.returncode == 2 and f'{study}:3: {path}: {value} is out of range' in r.stderr, f'study override {path} {value}: exit {r.returncode}, {r.stderr!r}')

# Bad configs: exit status 2, the file, the line and the field in the message.
cases = [  # file, line, field
    ('bad_unknown_field.pbtxt', 3, 'no_such_field'),
    ('bad_exit_pressure.pbtxt', 5, 'stage[1].exit_pressure_bar'),
    ('bad_free_parameter.pbtxt', 8, 'stage[1].burn_time_s'),
    ('bad_cost_reuses.pbtxt', 12, 'cost.first_stage_reuses'),
]
# A flight input: a re-entry burn that ends above its start (simulate).
r = run('simulate', '--config', os.path.join(data, 'bad_reentry.pbtxt'))
msg = r.stderr + r.stdout
check(r.returncode == 2 and 'bad_reentry.pbtxt:15:' in msg and 'reuse.reentry_end_altitude_m' in msg,
      f'bad_reentry.pbtxt: exit {r.returncode}, {msg!r}')
for name, line, field in cases:
    path = os.path.join(data, name)
    r = run('cost', '--config', path)
    msg = r.stderr + r.stdout
    check(r.returncode == 2, f'{name}: exit status {r.returncode}, not 2')
    check(f'{path}:{line}:' in msg, f'{name}: the message does not name {path}:{line}: {msg!r}')
    check(field in msg, f'{name}: the message does not name the field {field}: {msg!r}')

r = run('vehicle', '--config', os.path.join(data, 'no_such_file.pbtxt'))
check(r.returncode == 2 and 'no_such_file.pbtxt' in r.stderr, f'a missing file: exit {r.returncode}, {r.stderr!r}')
r = run('no-such-command', '--help')
check(r.returncode == 2, f'an unknown command exited {r.returncode}, not 2')

exit_with_failures()
