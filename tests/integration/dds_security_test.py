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
  silence is the security's doing, not an attack that never reached anyone.
Usage: dds_security_test.py SRLV_COORDINATOR SRLV_EVALUATOR HOSTILE_PEER EXAMPLES_DIR DEPLOY_DIR"""
import json, os, random, re, subprocess, sys, tempfile, time

coordinator, evaluator, hostile, examples, deploy = sys.argv[1:6]
env = dict(os.environ, CYCLONEDDS_URI='file://' + os.path.join(deploy, 'cyclonedds', 'loopback.xml'))
failures = []
work = tempfile.mkdtemp(prefix='dds-security-')

def check(condition, what):
    if not condition:
        failures.append(what)

security = os.path.join(work, 'security')
subprocess.run([os.path.join(deploy, 'security', 'make-security.sh'), security], check=True, capture_output=True, timeout=120)

base = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 10 generations: 30 seed: 7 migration_interval: 4 }', base, count=1)
base = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 10 improvisations: 16 batch: 8 }', base)
base += '\nservice { result_deadline_s: 5 evaluator_wait_s: 60 }\n'
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(base)
fake = os.path.join(work, 'fake.pbtxt')
open(fake, 'w').write(re.sub(r'payload_mass_kg: *[0-9.eE+-]+', 'payload_mass_kg: 5000', base))
domains = random.sample(range(20, 220), 3)

def generations_written(out):
    try:
        return max(0, sum(1 for _ in open(os.path.join(out, 'generations.csv'))) - 1) // 20
    except OSError:
        return 0

def run(name, secured, attacked):
    d, campaign, out = str(domains.pop()), f'{name}-{os.getpid()}', os.path.join(work, name)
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
    try:
        c_out, c_err = c.communicate(timeout=240)
    except subprocess.TimeoutExpired:
        c.kill()
        c_out, c_err = c.communicate()
        check(False, f'{name}: the coordinator hung')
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
for f in failures:
    print('FAIL:', f)
print(f'{len(failures)} failure(s)')
sys.exit(1 if failures else 0)
