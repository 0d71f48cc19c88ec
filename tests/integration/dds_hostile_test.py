#!/usr/bin/env python3
"""The service under attack (issue 14, section 1, without DDS Security), on real processes over
Cyclone DDS on loopback, each run on its own domain: srlv-coordinator, one srlv-evaluator and a
hostile participant (hostile_peer) on the campaign's partition.
- forged Results (fitness -1e300, claiming the assignee's id, hash and owner) are rejected: the
  optimum is the undisturbed one, and the coordinator logs the rejections;
- a fake Problem (other payload, the real hash and version) published mid-campaign is kept apart by
  the evaluator: the optimum is the undisturbed one;
- a ghost evaluator announcing capacity 4294967295 (clamped, no bad_alloc) that never answers trips
  the circuit breaker once: the campaign ends with the undisturbed optimum, delayed by about one
  result deadline, not one per generation;
- an evaluator that answers every candidate with an error is tripped and cannot stop the campaign:
  the undisturbed optimum;
- what these rules cannot stop without DDS Security: a foreign participant that joins as an
  evaluator of its own id and answers with a plausible wrong fitness is believed (the README says so);
- a second srlv-coordinator with the same --campaign id as a live one exits 2 within seconds, and
  the first campaign still ends normally.
Usage: dds_hostile_test.py SRLV_COORDINATOR SRLV_EVALUATOR HOSTILE_PEER EXAMPLES_DIR DEPLOY_DIR"""
import json, os, re, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, communicate_or_kill, exit_with_failures, loopback_env, next_domain

coordinator, evaluator, hostile, examples, deploy = sys.argv[1:6]
env = loopback_env(deploy)
work = tempfile.mkdtemp(prefix='dds-hostile-')

DEADLINE_S = 1.0
base = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 10 generations: 80 seed: 5 migration_interval: 5 }', base, count=1)
base = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 10 improvisations: 16 batch: 8 }', base)
base += f'\nservice {{ result_deadline_s: {DEADLINE_S} evaluator_wait_s: 60 }}\n'
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(base)
# The fake: the same problem for a 5000 kg payload.
fake = re.sub(r'payload_mass_kg: *[0-9.eE+-]+', 'payload_mass_kg: 5000', base)
check(fake != base, 'the fake problem does not differ from the real one (no payload_mass_kg field?)')
fake_path = os.path.join(work, 'fake.pbtxt')
open(fake_path, 'w').write(fake)

def popen(args):
    return subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

def run(name, attack=None, attack_first=False, capacity='4'):
    """A campaign of srlv-coordinator with one srlv-evaluator, and optionally a hostile peer."""
    d, campaign, out = str(next_domain()), f'{name}-{os.getpid()}', os.path.join(work, name)
    peer = None
    if attack:
        peer = popen([hostile, attack, '--domain', d, '--campaign', campaign, '--seconds', '120', '--capacity', capacity,
                      '--config', fake_path])
        if attack_first:
            time.sleep(1.5)  # the ghost is discovered first and gets the first batch
    started = time.time()
    c = popen([coordinator, '--config', problem, '--out', out, '--campaign', campaign, '--domain', d, '--quiet'])
    e = popen([evaluator, '--campaign', campaign, '--domain', d, '--threads', '1'])
    c_out, c_err = communicate_or_kill(c, 240, f'{name}: the coordinator')
    elapsed = time.time() - started
    e.terminate()
    e_out, e_err = e.communicate(timeout=30)
    peer_out = ''
    if peer:
        peer.terminate()
        peer_out, _ = peer.communicate(timeout=30)
    check(c.returncode == 0, f'{name}: srlv-coordinator exited {c.returncode}: {c_err[-600:]}')
    check(e.returncode == 0, f'{name}: srlv-evaluator exited {e.returncode}: {e_err[-300:]}')
    result = json.load(open(os.path.join(out, 'optimum.json'))) if c.returncode == 0 else None
    return result, elapsed, c_out + c_err, e_out + e_err, peer_out

reference, reference_s, _, _, _ = run('reference')
check(reference is not None, 'the undisturbed campaign failed')

forged, _, c_log, _, peer_log = run('forged', 'forge')
m = re.search(r'forged (\d+)', peer_log)
check(m and int(m.group(1)) > 0, f'the forger sent no result ({peer_log!r}): the test would pass vacuously')
check('rejected a result' in c_log, 'the coordinator logged no rejected result')

faked, _, _, e_log, peer_log = run('fake-problem', 'problem')
check('problems 1' in peer_log, f'the fake problem was not published ({peer_log!r}): the test would pass vacuously')
check('a second participant publishes a problem' in e_log, 'the evaluator did not see the fake problem')

ghost, ghost_s, c_log, _, peer_log = run('ghost', 'ghost', attack_first=True, capacity='4294967295')
m = re.search(r'ghost assignments (\d+)', peer_log)
check(m and int(m.group(1)) > 0, f'the ghost got no assignment ({peer_log!r}): the test would pass vacuously')
trips = c_log.count(f'missed the {int(DEADLINE_S * 1000)} ms deadline')
check(trips == 1, f'the ghost tripped the breaker {trips} times, not once')
# One deadline (and the 1.5 s head start's discovery) at most, not one per generation (25 here).
check(ghost_s - reference_s < 3 * DEADLINE_S + 4, f'the ghost stalled the campaign: {ghost_s:.1f} s against {reference_s:.1f} s')

# An evaluator that answers every candidate with an error, discovered first: it is tripped at its
# first error and its candidates go to the real evaluator; it cannot stop the campaign (before: "failed
# three times" after 0.3 s, exit 1), which stops only when three evaluators, or every live one three
# times, fail a candidate.
failing, _, c_log, _, peer_log = run('failing', 'errors', attack_first=True)
m = re.search(r'errors (\d+)', peer_log)
check(m and int(m.group(1)) > 0, f'the failing evaluator got no candidate ({peer_log!r}): the test would pass vacuously')
check('answered with an error' in c_log, 'the coordinator did not trip the failing evaluator')

# Two coordinators of one campaign id: the second refuses (exit 2), the first is undisturbed.
# The first runs 600 generations, so that it is still running whatever the machine's load.
longer = os.path.join(work, 'longer.pbtxt')
open(longer, 'w').write(base.replace('generations: 80', 'generations: 600'))
d, campaign = str(next_domain()), f'shared-{os.getpid()}'
first = popen([coordinator, '--config', longer, '--out', os.path.join(work, 'first'), '--campaign', campaign, '--domain', d, '--quiet'])
e = popen([evaluator, '--campaign', campaign, '--domain', d, '--threads', '1'])
wait_until = time.time() + 60
def generations_written(out):
    try:
        return max(0, sum(1 for _ in open(os.path.join(out, 'generations.csv'))) - 1) // 20
    except OSError:
        return 0
while generations_written(os.path.join(work, 'first')) < 2 and time.time() < wait_until:  # past its own claim
    time.sleep(0.05)
t0 = time.time()
second = subprocess.run([coordinator, '--config', problem, '--out', os.path.join(work, 'second'), '--campaign', campaign, '--domain', d,
                         '--quiet'], env=env, capture_output=True, text=True, timeout=60)
check(second.returncode == 2, f'a second coordinator of a live campaign id exited {second.returncode}, not 2: {second.stderr[-300:]}')
check(time.time() - t0 < 15, 'the second coordinator took more than 15 s to refuse')
check('owned by a live coordinator' in second.stderr, f'the refusal does not say why: {second.stderr[-300:]}')
_, first_err = first.communicate(timeout=240)
e.terminate()
e.communicate(timeout=30)
check(first.returncode == 0, f'the first coordinator exited {first.returncode}: {first_err[-300:]}')
check('rejected a result' not in first_err, 'the first coordinator received results of the second')

if reference:
    for name, result in [('forged results', forged), ('a fake problem', faked), ('a ghost evaluator', ghost), ('a failing evaluator', failing)]:
        if result:
            check(result['design_vector'] == reference['design_vector'], f'{name}: a different optimum than undisturbed')
            check(result['fitness'] == reference['fitness'], f'{name}: fitness {result["fitness"]}, undisturbed {reference["fitness"]}')
print(f'undisturbed {reference_s:.1f} s, with the ghost {ghost_s:.1f} s')
exit_with_failures()
