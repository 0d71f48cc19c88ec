#!/usr/bin/env python3
"""Integration tests of the distributed service on real processes over Cyclone DDS on loopback:
a campaign served by evaluator processes gives the same optimum as one on threads, whatever the
number of evaluators, and survives the kill -9 of an evaluator with an identical result; no process
is left behind. Each run uses its own DDS domain and the loopback-only config of deploy/.
Usage: dds_campaign_test.py SRLV EXAMPLES_DIR DEPLOY_DIR"""
import json, os, re, signal, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, loopback_env, next_domain

srlv, examples, deploy = sys.argv[1:4]
env = loopback_env(deploy)
work = tempfile.mkdtemp(prefix='dds-campaign-')

# A small campaign: the reference problem, 2 islands of 10, a short return search.
config = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
config = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 10 generations: 60 seed: 3 migration_interval: 5 }', config, count=1)
config = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 10 improvisations: 40 batch: 8 }', config)
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(config)

def evaluators_of(pid):
    r = subprocess.run(['pgrep', '-P', str(pid), '-f', 'srlv-evaluator'], capture_output=True, text=True)
    return [int(p) for p in r.stdout.split()]

def generations_written(out):
    try:
        with open(os.path.join(out, 'generations.csv')) as f:
            return max(0, sum(1 for _ in f) - 1) // 20  # 2 islands of 10 members a generation
    except OSError:
        return 0

def start(name, evaluators, domain, config=None):
    out = os.path.join(work, name)
    return out, subprocess.Popen([srlv, 'optimize', '--config', config or problem, '--out', out, '--evaluators', str(evaluators),
                                  '--domain', domain, '--quiet'], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

def finish(name, out, p):
    stdout, stderr = p.communicate(timeout=300)
    check(p.returncode == 0, f'{name}: exit {p.returncode}: {stderr[-400:]}')
    check(not evaluators_of(p.pid), f'{name}: evaluator processes left behind')
    return json.load(open(os.path.join(out, 'optimum.json'))) if p.returncode == 0 else None

def campaign(name, evaluators, kill_at_generation=None):
    out, p = start(name, evaluators, str(next_domain()))
    killed = None
    if kill_at_generation is not None:
        deadline = time.time() + 120
        while generations_written(out) < kill_at_generation and p.poll() is None and time.time() < deadline:
            time.sleep(0.02)
        children = evaluators_of(p.pid)
        check(len(children) == evaluators, f'{name}: {len(children)} evaluator processes, not {evaluators}')
        if children:
            killed = children[0]
            os.kill(killed, signal.SIGKILL)
    return finish(name, out, p)

def killed_and_resumed(name, evaluators):
    """kill -9 of the coordinator mid-campaign, then --resume: the same optimum as undisturbed."""
    out = os.path.join(work, name)
    domain = str(next_domain())
    args = ['--config', problem, '--evaluators', str(evaluators), '--domain', domain, '--quiet']
    p = subprocess.Popen([srlv, 'optimize', '--out', out] + args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while generations_written(out) < 20 and p.poll() is None and time.time() < deadline:
        time.sleep(0.02)
    children = evaluators_of(p.pid)
    check(p.poll() is None, f'{name}: the campaign ended before it could be killed')
    p.kill()
    p.communicate()
    gone = time.time() + 10
    while any(os.path.exists(f'/proc/{c}') and open(f'/proc/{c}/stat').read().split()[2] != 'Z' for c in children) and time.time() < gone:
        time.sleep(0.1)
    check(not any(os.path.exists(f'/proc/{c}') and open(f'/proc/{c}/stat').read().split()[2] != 'Z' for c in children),
          f'{name}: evaluator processes outlived their coordinator')
    r = subprocess.run([srlv, 'optimize', '--resume', out] + args, env=env, capture_output=True, text=True, timeout=300)
    check(r.returncode == 0, f'{name}: --resume exited {r.returncode}: {r.stderr[-400:]}')
    return json.load(open(os.path.join(out, 'optimum.json'))) if r.returncode == 0 else None

threads = campaign('threads', 0)
# Two campaigns at once on one domain: each sees only its own candidates and results.
shared = str(next_domain())
(out1, p1), (out2, p2) = start('one-evaluator', 1, shared), start('two-evaluators', 2, shared)
one, two = finish('one-evaluator', out1, p1), finish('two-evaluators', out2, p2)

# The monitor sees a running campaign and its evaluators (srlv-monitor --once --json).
monitor = os.path.join(os.path.dirname(srlv), 'srlv-monitor')
longer = os.path.join(work, 'longer.pbtxt')
open(longer, 'w').write(config.replace('generations: 60', 'generations: 4000'))  # stopped once the monitor has seen it
watched_domain = str(next_domain())
out_w, p_w = start('watched', 2, watched_domain, longer)
deadline = time.time() + 60
while generations_written(out_w) < 5 and p_w.poll() is None and time.time() < deadline:
    time.sleep(0.05)
r = subprocess.run([monitor, '--domain', watched_domain, '--once', '--json'], env=env, capture_output=True, text=True, timeout=60)
check(r.returncode == 0, f'srlv-monitor exited {r.returncode}: {r.stderr[-300:]}')
if r.returncode == 0:
    snapshot = json.loads(r.stdout)
    check(len(snapshot.get('campaigns', [])) == 1, f'srlv-monitor: {len(snapshot.get("campaigns", []))} campaigns, not 1')
    check(len(snapshot.get('evaluators', [])) == 2, f'srlv-monitor: {len(snapshot.get("evaluators", []))} evaluators, not 2')
    if snapshot.get('campaigns'):
        check(snapshot['campaigns'][0]['generation'] >= 5, 'srlv-monitor: the campaign shows no progress')
p_w.terminate()  # Ctrl-C: the campaign stops and leaves no process behind
finish('watched', out_w, p_w)
four = campaign('four-evaluators', 4)
killed = campaign('killed-evaluator', 3, kill_at_generation=10)
resumed = killed_and_resumed('killed-coordinator', 2)

# One evaluator process serving two campaigns of srlv-coordinator, each in its own partition.
coordinator = os.path.join(os.path.dirname(srlv), 'srlv-coordinator')
evaluator = os.path.join(os.path.dirname(srlv), 'srlv-evaluator')
multi_domain = str(next_domain())
coordinators = [subprocess.Popen([coordinator, '--config', problem, '--out', os.path.join(work, c), '--campaign', c,
                                  '--domain', multi_domain, '--quiet'], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                for c in ('multi-a', 'multi-b')]
shared_evaluator = subprocess.Popen([evaluator, '--campaign', 'multi-a', '--campaign', 'multi-b', '--domain', multi_domain, '--threads', '2'],
                                    env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
multi = []
for c, p in zip(('multi-a', 'multi-b'), coordinators):
    stdout, stderr = p.communicate(timeout=300)
    check(p.returncode == 0, f'srlv-coordinator {c}: exit {p.returncode}: {stderr[-300:]}')
    multi.append((c, json.load(open(os.path.join(work, c, 'optimum.json'))) if p.returncode == 0 else None))
shared_evaluator.terminate()
shared_evaluator.communicate(timeout=30)
check(shared_evaluator.returncode == 0, f'srlv-evaluator exited {shared_evaluator.returncode} on SIGTERM')
if threads:
    for name, result in [('one evaluator', one), ('two evaluators', two), ('four evaluators', four), ('an evaluator killed', killed),
                         ('the coordinator killed and resumed', resumed)] + multi:
        if result:
            check(result['design_vector'] == threads['design_vector'], f'{name}: a different optimum than on threads')
            check(result['fitness'] == threads['fitness'], f'{name}: a different fitness than on threads')
            check(result['evaluations'] == threads['evaluations'], f'{name}: {result["evaluations"]} evaluations, not {threads["evaluations"]}')

exit_with_failures()
