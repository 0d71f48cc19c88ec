#!/usr/bin/env python3
"""srlv study on real processes (issue 11): a 4-variant study (first-stage engines 9 or 1 x RTLS or
expendable) with tiny budgets over 2 evaluator processes on loopback DDS gives the same study.csv as
on threads; killed (-9) mid-way and resumed it gives it again, and leaves no evaluator behind; the
reusable rows name their expendable counterparts; bad overrides are refused with file:line: path.
Each run on its own DDS domain. Usage: dds_study_test.py SRLV EXAMPLES_DIR DEPLOY_DIR"""
import csv, json, os, re, signal, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, loopback_env, next_domain

srlv, examples, deploy = sys.argv[1:4]
env = loopback_env(deploy)
work = tempfile.mkdtemp(prefix='dds-study-')

base = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 5 generations: 25 seed: 3 migration_interval: 5 }', base, count=1)
base = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 5 improvisations: 16 batch: 8 }', base)
open(os.path.join(work, 'base.pbtxt'), 'w').write(base)
study = os.path.join(work, 'study.pbtxt')
open(study, 'w').write('''name: "engines x reuse"
base: "base.pbtxt"
axis { name: "engines"
  level { name: "e9" }
  level { name: "e1" set { path: "stage[0].engines" value: "1" } set { path: "reuse.boostback_engines" value: "1" }
                     set { path: "reuse.reentry_engines" value: "1" } } }
axis { name: "reuse" level { name: "rtls" } level { name: "exp" set { path: "reuse.mode" value: "EXPENDABLE" } } }
''')

def run(name, evaluators, *extra):
    out = os.path.join(work, name)
    args = [srlv, 'study', '--config', study, '--evaluators', str(evaluators), '--domain', str(next_domain()),
            '--quiet', *extra]
    return out, (args + ['--out', out] if '--resume' not in extra else args)

def table(out):
    return open(os.path.join(out, 'study.csv')).read()

out_threads, args = run('threads', 0)
r = subprocess.run(args, env=env, capture_output=True, text=True, timeout=300)
check(r.returncode == 0, f'threads: exit {r.returncode}: {r.stderr[-400:]}')
reference = table(out_threads)
rows = list(csv.DictReader(open(os.path.join(out_threads, 'study.csv'))))
check(sorted(row['name'] for row in rows) == ['e1_exp', 'e1_rtls', 'e9_exp', 'e9_rtls'], f'variants {[row["name"] for row in rows]}')
by_name = {row['name']: row for row in rows}
check(by_name['e9_rtls']['expendable_counterpart'] == 'e9_exp' and by_name['e1_rtls']['expendable_counterpart'] == 'e1_exp', 'counterparts')
check(by_name['e9_exp']['landed'] == '' and by_name['e9_rtls']['landed'] in ('true', 'false'), 'landed only for reusable rows')
document = json.load(open(os.path.join(out_threads, 'study.json')))
for v in document['variants']:
    for key in ['name', 'overrides', 'price_per_flight', 'price_per_kg', 'gtow_kg', 'orbit_reached', 'landed', 'landing_distance_m', 'stages', 'results_dir']:
        check(key in v, f'study.json: {v.get("name")} without {key}')
    check(os.path.exists(os.path.join(out_threads, v['results_dir'], 'optimum.json')), f'{v["name"]}: no results folder')
    check(len(v['stages']) == 2 and all('tfu_cost' in s for s in v['stages']), f'{v["name"]}: stages')
    # The row is the variant's own results: its price is the one srlv cost gives for its optimum.
    c = json.loads(subprocess.run([srlv, 'cost', '--config', os.path.join(out_threads, v['results_dir'], 'optimum.pbtxt'), '--json'],
                                  capture_output=True, text=True).stdout)['cost']
    check(abs(c['price_per_flight'] - v['price_per_flight']) <= 1e-9 * c['price_per_flight'], f'{v["name"]}: price against srlv cost')
check(document['variants'][0]['overrides'] == {} or 'stage[0].engines' in json.dumps(document['variants']), 'overrides recorded')
ranked = [v['price_per_flight'] for v in document['variants'] if v['orbit_reached'] == document['variants'][0]['orbit_reached']]
check(ranked == sorted(ranked), 'ranked by price')

out_dds, args = run('dds', 2, '--json')
r = subprocess.run(args, env=env, capture_output=True, text=True, timeout=300)
check(r.returncode != 0 or json.loads(r.stdout) == json.load(open(os.path.join(out_dds, 'study.json'))), 'dds: --json does not print study.json')
check(r.returncode == 0, f'dds: exit {r.returncode}: {r.stderr[-400:]}')
check(r.returncode != 0 or table(out_dds) == reference, 'dds: study.csv differs from the one on threads')

def generations_done(out):
    n = 0
    for v in ['e9_rtls', 'e9_exp', 'e1_rtls', 'e1_exp']:
        try:
            n += max(0, sum(1 for _ in open(os.path.join(out, 'variants', v, 'generations.csv'))) - 1) // 10
        except OSError:
            pass
    return n

def evaluators_of(pid):
    r = subprocess.run(['pgrep', '-P', str(pid), '-f', 'srlv-evaluator'], capture_output=True, text=True)
    return [int(p) for p in r.stdout.split()]

out_killed, args = run('killed', 2)
p = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.time() + 120
while generations_done(out_killed) < 35 and p.poll() is None and time.time() < deadline:
    time.sleep(0.02)
check(p.poll() is None, 'killed: the study ended before it could be killed')
children = evaluators_of(p.pid)
check(len(children) == 2, f'killed: {len(children)} evaluator processes, not 2')
p.kill()
p.communicate()
gone = time.time() + 10
alive = lambda: [c for c in children if os.path.exists(f'/proc/{c}') and open(f'/proc/{c}/stat').read().split()[2] != 'Z']
while alive() and time.time() < gone:
    time.sleep(0.1)
check(not alive(), 'killed: evaluator processes outlived the study')
check(not os.path.exists(os.path.join(out_killed, 'study.csv')), 'killed: a study.csv before the end')
_, args = run('killed', 2, '--resume', out_killed)
r = subprocess.run(args, env=env, capture_output=True, text=True, timeout=300)
check(r.returncode == 0, f'resumed: exit {r.returncode}: {r.stderr[-400:]}')
check(r.returncode != 0 or table(out_killed) == reference, 'resumed: study.csv differs from the undisturbed one')

# Bad overrides: the study file, the line and the path.
for name, line, pattern in [('unknown', 'set { path: "stage[0].engine" value: "5" }', r"bad\.pbtxt:3: stage\[0\]\.engine: unknown field 'engine' in Stage"),
                            ('type', 'set { path: "stage[0].engines" value: "five" }', r"bad\.pbtxt:3: stage\[0\]\.engines: wrong type: 'five' is not an integer"),
                            ('enum', 'set { path: "reuse.mode" value: "RTL" }', r"bad\.pbtxt:3: reuse\.mode: wrong value: 'RTL' is not one of EXPENDABLE, RTLS, DRL"),
                            ('index', 'set { path: "stage[5].engines" value: "1" }', r"bad\.pbtxt:3: stage\[5\]\.engines: index 5 of 'stage'")]:
    bad = os.path.join(work, 'bad.pbtxt')
    open(bad, 'w').write(f'base: "base.pbtxt"\nvariant {{ name: "v"\n  {line} }}\n')
    r = subprocess.run([srlv, 'study', '--config', bad, '--out', os.path.join(work, 'bad-' + name), '--evaluators', '0'], capture_output=True, text=True)
    check(r.returncode == 2, f'bad {name}: exit {r.returncode}, not 2')
    check(re.search(pattern, r.stderr), f'bad {name}: message {r.stderr!r}')

# --threads is range-checked as srlv optimize's (0 to 1024, the campaign library's kMaxCampaignThreads).
r = subprocess.run([srlv, 'study', '--config', study, '--out', os.path.join(work, 'threads'), '--threads', '100000'], capture_output=True, text=True)
check(r.returncode == 2 and '--threads' in r.stderr, f'--threads 100000: exit {r.returncode}, {r.stderr!r}')

# The thesis's six studies (examples/studies/): every variant's problem is checked to its end, and each
# study holds the variants the issue lists (issue 11, "examples/studies/ holds the thesis's studies"):
# file -> (variant count, the reuse mode every variant overrides to, or None for the base's RTLS).
thesis_studies = {'1_stages.pbtxt': (4, 'EXPENDABLE'),      # 2 or 3 stages x 1 or 9 engines
                  '2_payload.pbtxt': (4, 'EXPENDABLE'),     # 100 or 500 kg x 1 or 9 engines
                  '3_rtls.pbtxt': (6, None),                # RP-1 or LH2 x 1, 5 or 9 engines, RTLS
                  '4_drl.pbtxt': (6, 'DRL'),                # the same six, downrange landing
                  '5_expendable.pbtxt': (9, 'EXPENDABLE'),  # RP-1/LH2 x 1/9 engines x liquid/solid upper, all-solid
                  '6_site_orbit.pbtxt': (3, None)}          # Plesetsk SSO, Plesetsk east, Kourou east
studies_dir = os.path.join(examples, 'studies')
check(sorted(n for n in os.listdir(studies_dir) if n.endswith('.pbtxt')) == sorted(thesis_studies),
      f'examples/studies holds {sorted(os.listdir(studies_dir))}')
for name, (count, mode) in sorted(thesis_studies.items()):
    r = subprocess.run([srlv, 'study', '--config', os.path.join(studies_dir, name), '--out', os.path.join(work, 'dry-' + name), '--dry-run'],
                       capture_output=True, text=True, timeout=60)
    lines = r.stdout.splitlines()
    check(r.returncode == 0 and len(lines) == count, f'{name}: --dry-run exit {r.returncode}, {len(lines)} variants, not {count}: {r.stderr[-300:]}')
    if mode:
        check(all(f'reuse.mode={mode}' in line for line in lines), f'{name}: not every variant is {mode}: {lines}')
    else:
        check(not any('reuse.mode=' in line for line in lines), f'{name}: a variant changes the reuse mode: {lines}')

exit_with_failures()
