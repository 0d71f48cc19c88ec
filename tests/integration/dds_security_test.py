#!/usr/bin/env python3
"""DDS Security on real processes (issue 14, section 1): the material of deploy/security/make-security.sh,
srlv-coordinator and srlv-evaluator with --security, each run on its own domain, and a participant
without credentials (hostile_peer blind) that sends a fake Problem and forged Results (fitness
-1e300) every 100 ms.
- with security: the campaign completes, its optimum is the undisturbed (secured, no attacker) one,
  and nothing of the attacker is delivered: the coordinator drops or rejects no result (0 samples)
  and the evaluator sees no second problem;
- the control, the same attack without security: the forged samples are delivered (the coordinator
  logs them dropped or rejected, the evaluator sees the second problem), so the secured run's
  silence is the security's doing, not an attack that never reached anyone;
- the srlv commands that start evaluator processes (study, sweep --reoptimize, montecarlo
  --evaluators) with --security: every evaluator process they start gets --security (its command
  line), and the run completes, which a secured evaluator can only do with a secured coordinator
  (the governance admits no unauthenticated participant); the secured study ranks its variants as
  the same study without security (same config and seed: the same campaigns, DESIGN.md), the secured
  Monte Carlo gives the samples of the threads;
- each role its own grants (make-security.sh): the secured monitor starts; an evaluator's identity
  (on every cluster node) given to a coordinator, and a monitor's given to an evaluator, are refused
  by DDS Security at their first topic ("Not Allowed By Security"), so a stolen evaluator key cannot
  publish a Problem or Assignments;
- bad input, exit 2 with the reason: a security folder without its files, and --domain 231 or 232
  with --security (Cyclone's governance parser refuses a domain id above 230) for every executable
  (srlv's commands, srlv-coordinator, srlv-evaluator, srlv-monitor).
Usage: dds_security_test.py SRLV_COORDINATOR SRLV_EVALUATOR HOSTILE_PEER EXAMPLES_DIR DEPLOY_DIR SRLV"""
import csv, json, os, re, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, communicate_or_kill, exit_with_failures, loopback_env, next_domain

coordinator, evaluator, hostile, examples, deploy, srlv = sys.argv[1:7]
env = loopback_env(deploy)
work = tempfile.mkdtemp(prefix='dds-security-')

security = os.path.join(work, 'security')
subprocess.run([os.path.join(deploy, 'security', 'make-security.sh'), security], check=True, capture_output=True, timeout=120)

base = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 10 generations: 100 seed: 7 migration_interval: 4 }', base, count=1)
base = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 10 improvisations: 16 batch: 8 }', base)
base += '\nservice { result_deadline_s: 5 evaluator_wait_s: 60 }\n'
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(base)
fake = os.path.join(work, 'fake.pbtxt')
open(fake, 'w').write(re.sub(r'payload_mass_kg: *[0-9.eE+-]+', 'payload_mass_kg: 5000', base))

def generations_written(out):
    try:
        return max(0, sum(1 for _ in open(os.path.join(out, 'generations.csv'))) - 1) // 20
    except OSError:
        return 0

def run(name, secured, attacked):
    d, campaign, out = str(next_domain()), f'{name}-{os.getpid()}', os.path.join(work, name)
    sec = ['--security', security] if secured else []
    c = subprocess.Popen([coordinator, '--config', problem, '--out', out, '--campaign', campaign, '--domain', d, '--quiet'] + sec, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    e = subprocess.Popen([evaluator, '--campaign', campaign, '--domain', d, '--threads', '1'] + sec, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    peer = None
    if attacked:
        # Once the coordinator is past its claim of the id (two generations written): a fake Problem
        # before it would make an open coordinator refuse the id, a different attack.
        until = time.time() + 60
        while generations_written(out) < 2 and time.time() < until and c.poll() is None:
            time.sleep(0.05)
        peer = subprocess.Popen([hostile, 'blind', '--domain', d, '--campaign', campaign, '--seconds', '200', '--config', fake], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    c_out, c_err = communicate_or_kill(c, 240, f'{name}: the coordinator')
    e.terminate()
    e_out, e_err = e.communicate(timeout=30)
    peer_out = ''
    if peer:
        peer.terminate()
        peer_out = peer.communicate(timeout=30)[0]
    check(c.returncode == 0, f'{name}: srlv-coordinator exited {c.returncode}: {c_err[-600:]}')
    check(e.returncode == 0, f'{name}: srlv-evaluator exited {e.returncode}: {e_err[-300:]}')
    result = json.load(open(os.path.join(out, 'optimum.json'))) if c.returncode == 0 else None
    return result, c_out + c_err, e_out + e_err, peer_out

def delivered(c_log, e_log):
    """What of the attacker reached the campaign, from the processes' logs."""
    return {'results': len(re.findall(r'(dropped|rejected) a result', c_log)), 'problem': 'a second participant publishes a problem' in e_log}

reference, _, _, _ = run('secured-undisturbed', secured=True, attacked=False)
check(reference is not None, 'the secured campaign without an attacker failed')
secured, c_log, e_log, peer_log = run('secured-attacked', secured=True, attacked=True)
m = re.search(r'blind problems (\d+) results (\d+)', peer_log)
check(m and int(m.group(1)) > 0 and int(m.group(2)) > 0, f'the attacker sent nothing ({peer_log!r}): the test would pass vacuously')
got = delivered(c_log, e_log)
check(got == {'results': 0, 'problem': False}, f'with security, the attacker reached the campaign: {got}')
control, c_log, e_log, _ = run('open-attacked', secured=False, attacked=True)
got_open = delivered(c_log, e_log)
check(got_open['results'] > 0 or got_open['problem'], f'without security the attack was not delivered ({got_open}): the secured run proves nothing')
for name, result in [('secured, attacked', secured), ('open, attacked', control)]:
    if reference and result:
        check(result['design_vector'] == reference['design_vector'], f'{name}: a different optimum than undisturbed')
        check(result['fitness'] == reference['fitness'], f'{name}: fitness {result["fitness"]}, undisturbed {reference["fitness"]}')
print(f'secured: delivered {got}; open: delivered {got_open}')

def run_watching(args, timeout=240):
    """Runs an srlv command; returns its result and the command lines of the evaluator processes it started."""
    p = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = {}
    until = time.time() + timeout
    while p.poll() is None and time.time() < until:
        children = subprocess.run(['pgrep', '-P', str(p.pid), '-f', 'srlv-evaluator'], capture_output=True, text=True).stdout.split()
        for child in children:
            try:
                seen.setdefault(child, open(f'/proc/{child}/cmdline').read().split('\0'))
            except OSError:
                pass
        time.sleep(0.02)
    if p.poll() is None:
        p.kill()
        check(False, f'{args[1]}: hung')
    out, err = p.communicate()
    return subprocess.CompletedProcess(args, p.returncode, out, err), list(seen.values())

def all_secured(name, children, count):
    check(len(children) == count, f'{name}: {len(children)} evaluator processes seen, not {count}')
    for words in children:
        check('--security' in words and words[words.index('--security') + 1] == security, f'{name}: an evaluator without --security: {words}')

# srlv study --security: a two-variant study (RTLS and its expendable twin) at a budget of seconds
# over 2 evaluator processes, secured and not, each on its own domain. The expendable one, first and
# of one generation, ends while the other runs: the first campaign's end must not cut the others
# off the secured domain (its Bus made the domain; Cyclone deletes a domain's participants with it).
study_base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 5 generations: 8 seed: 3 migration_interval: 4 }',
                    open(problem).read(), count=1)
open(os.path.join(work, 'study_base.pbtxt'), 'w').write(study_base)
study = os.path.join(work, 'study.pbtxt')
open(study, 'w').write('name: "reuse"\nbase: "study_base.pbtxt"\n'
                       'variant { name: "exp" set { path: "reuse.mode" value: "EXPENDABLE" } set { path: "optimizer.generations" value: "1" } }\n'
                       'variant { name: "rtls" }\n')
def ranking(out):
    return [(row['rank'], row['name'], row['price_per_flight'], row['orbit_reached'], row['landed']) for row in csv.DictReader(open(os.path.join(out, 'study.csv')))]
study_runs = {}
for name, sec in [('study-secured', ['--security', security]), ('study-open', [])]:
    out = os.path.join(work, name)
    r, children = run_watching([srlv, 'study', '--config', study, '--out', out, '--evaluators', '2',
                                '--domain', str(next_domain()), '--quiet'] + sec)
    check(r.returncode == 0, f'{name}: exit {r.returncode}: {r.stderr[-400:]}')
    if sec:
        all_secured(name, children, 2)
    study_runs[name] = ranking(out) if r.returncode == 0 else None
check(study_runs['study-secured'] is not None and len(study_runs['study-secured']) == 2, f'secured study: rows {study_runs["study-secured"]}')
check(study_runs['study-secured'] == study_runs['study-open'], f'the secured study ranks {study_runs["study-secured"]}, without security {study_runs["study-open"]}')

# srlv sweep --reoptimize --security: two points and the twin, re-optimised over 1 secured evaluator.
out = os.path.join(work, 'sweep-secured')
r, children = run_watching([srlv, 'sweep', '--config', os.path.join(work, 'study_base.pbtxt'), '--out', out, '--reoptimize', '--values', '2,10',
                            '--evaluators', '1', '--domain', str(next_domain()), '--quiet', '--security', security])
check(r.returncode == 0 and os.path.exists(os.path.join(out, 'sweep.json')), f'sweep --reoptimize --security: exit {r.returncode}: {r.stderr[-400:]}')
all_secured('sweep --reoptimize --security', children, 1)

# srlv montecarlo --evaluators --security: the samples of the threads (sample i depends on the seed and i alone).
design = os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')
mc = {}
for name, extra in [('mc-threads', ['--threads', '1']),
                    ('mc-secured', ['--evaluators', '1', '--domain', str(next_domain()), '--security', security])]:
    out = os.path.join(work, name)
    r, children = run_watching([srlv, 'montecarlo', '--config', design, '--samples', '40', '--seed', '5', '--out', out] + extra)
    check(r.returncode == 0, f'{name}: exit {r.returncode}: {r.stderr[-400:]}')
    if name == 'mc-secured':
        all_secured(name, children, 1)
    mc[name] = open(os.path.join(out, 'samples.csv')).read() if r.returncode == 0 else None
check(mc['mc-secured'] is not None and mc['mc-secured'] == mc['mc-threads'], 'montecarlo --evaluators --security: samples.csv differs from the threads\'')

# Each role its own grants: another role's identity is refused at its first topic.
import shutil
def as_role(role, identity):
    folder = os.path.join(work, f'{role}-as-{identity}')
    shutil.copytree(security, folder)
    for suffix in ['.pem', '_key.pem']:
        shutil.copy(os.path.join(security, identity + suffix), os.path.join(folder, role + suffix))
    return folder
monitor = os.path.join(os.path.dirname(evaluator), 'srlv-monitor')
role_domain = next_domain()
r = subprocess.run([monitor, '--once', '--domain', str(role_domain), '--security', security], env=env, capture_output=True, text=True, timeout=60)
check(r.returncode == 0, f'the secured monitor: exit {r.returncode}, {r.stderr[-300:]!r}')
for args, who in [([coordinator, '--config', problem, '--out', os.path.join(work, 'forged-coordinator'), '--campaign', 'forged', '--quiet',
                    '--security', as_role('coordinator', 'evaluator')], "a coordinator with the evaluator's identity"),
                  ([evaluator, '--campaign', 'forged', '--security', as_role('evaluator', 'monitor')], "an evaluator with the monitor's identity")]:
    r = subprocess.run(args + ['--domain', str(role_domain)], env=env, capture_output=True, text=True, timeout=60)
    check(r.returncode != 0 and 'Not Allowed By Security' in r.stderr, f'{who}: exit {r.returncode}, {r.stderr[-300:]!r}')

# Bad input: exit 2 before any work, with the reason. A folder without the material:
empty = os.path.join(work, 'no-material')
os.makedirs(empty)
bad_folder = [[srlv, 'study', '--config', study, '--out', os.path.join(work, 'bad-study'), '--security', empty],
              [srlv, 'optimize', '--config', problem, '--out', os.path.join(work, 'bad-optimize'), '--security', empty],
              [srlv, 'montecarlo', '--config', design, '--samples', '2', '--seed', '1', '--out', os.path.join(work, 'bad-mc'), '--evaluators', '1', '--security', empty]]
for args in bad_folder:
    r = subprocess.run(args, env=env, capture_output=True, text=True, timeout=60)
    check(r.returncode == 2 and f'--security {empty}: no ca.pem' in r.stderr, f'{args[1]} --security without material: exit {r.returncode}, {r.stderr!r}')
# and --domain 231 or 232 with --security: Cyclone DDS secures domains 0 to 230 only (make-security.sh's grants).
for d in ['231', '232']:
    for args in [[srlv, 'study', '--config', study, '--out', os.path.join(work, 'bad-study')],
                 [srlv, 'optimize', '--config', problem, '--out', os.path.join(work, 'bad-optimize')],
                 [srlv, 'sweep', '--config', problem, '--out', os.path.join(work, 'bad-sweep'), '--reoptimize'],
                 [srlv, 'montecarlo', '--config', design, '--samples', '2', '--seed', '1', '--out', os.path.join(work, 'bad-mc'), '--evaluators', '1'],
                 [coordinator, '--config', problem, '--out', os.path.join(work, 'bad-coordinator'), '--campaign', 'bad'],
                 [evaluator, '--campaign', 'bad'],
                 [os.path.join(os.path.dirname(evaluator), 'srlv-monitor'), '--once']]:  # the build puts the executables side by side
        r = subprocess.run(args + ['--domain', d, '--security', security], env=env, capture_output=True, text=True, timeout=60)
        check(r.returncode == 2 and f'--domain {d} with --security' in r.stderr and '0 to 230' in r.stderr,
              f'{os.path.basename(args[0])} {args[1]} --domain {d} --security: exit {r.returncode}, {r.stderr[-300:]!r}')
    # Without --security the domain is valid (the port mapping's last, DDSI-RTPS): only the pair is refused.
    r = subprocess.run([srlv, 'study', '--config', study, '--out', os.path.join(work, 'dry-' + d), '--domain', d, '--dry-run'], env=env,
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 0, f'srlv study --domain {d} without --security: exit {r.returncode}, {r.stderr[-300:]!r}')
exit_with_failures()
