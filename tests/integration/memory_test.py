#!/usr/bin/env python3
"""Bounded memory under a long campaign (issue 14, section 3), on real processes over loopback DDS:
a coordinator runs 20 000 generations of 16 candidates against one srlv-evaluator --null (it answers
at once, so the run is the coordinator's and the wire's own work: about 30 s). The resident set of
both processes is sampled every 0.25 s; after a warm-up of 2 000 generations it must stay within
4 MB of its value then, up to the last 500 generations (the final reports fly the best design).
The bound: before the fix the coordinator grew by 25 kB per generation (6 to 76 MB in 2 739
generations: every candidate was a DDS instance of its own), which is 450 MB over this run; a
bounded process moves by page-granular noise (tens of kB here).
Usage: memory_test.py SRLV_COORDINATOR SRLV_EVALUATOR EXAMPLES_DIR DEPLOY_DIR"""
import os, re, shutil, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, loopback_env, next_domain

coordinator, evaluator, examples, deploy = sys.argv[1:5]
GENERATIONS, POPULATION, WARM_UP, TAIL, BOUND_KB = 20000, 16, 2000, 500, 4096
env = loopback_env(deploy)
# tmpfs where there is one: the run writes and fsyncs its checkpoint every generation.
work = tempfile.mkdtemp(prefix='memory-', dir='/dev/shm' if os.path.isdir('/dev/shm') else None)
domain = str(next_domain())
campaign = f'memory-{os.getpid()}'

text = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
# The first loop only (the return's parameters fixed: no second loop), 2 islands of 8.
text = re.sub(r'boostback_time_s \{[^}]*\}', 'boostback_time_s { value: 40 }', text)
text = re.sub(r'yaw_deg \{[^}]*\}', 'yaw_deg { value: 0 }', text)
text = re.sub(r'reentry_start_altitude_m \{[^}]*\}', 'reentry_start_altitude_m { value: 60000 }', text)
text = re.sub(r'reentry_end_altitude_m \{[^}]*\}', 'reentry_end_altitude_m { value: 40000 }', text)
text = re.sub(r'optimizer \{[^}]*\}', f'optimizer {{ algorithm: "DE" variant: JDE islands: 2 population: {POPULATION // 2} '
              f'generations: {GENERATIONS} seed: 3 migration_interval: 10 topology: RING }}', text, count=1)
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(text)
out = os.path.join(work, 'out')

def rss_kb(pid):
    try:
        for line in open(f'/proc/{pid}/status'):
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    except OSError:
        return None

def generation():
    try:
        with open(os.path.join(out, 'generations.csv'), 'rb') as f:
            return (sum(1 for _ in f) - 1) // POPULATION
    except OSError:
        return 0

ev = subprocess.Popen([evaluator, '--null', '--campaign', campaign, '--domain', domain], env=env,
                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
co = subprocess.Popen([coordinator, '--config', problem, '--out', out, '--campaign', campaign, '--domain', domain, '--quiet'],
                      env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
samples = []  # (generation, coordinator kB, evaluator kB)
started = time.time()
while co.poll() is None and time.time() - started < 400:
    g = generation()
    c, e = rss_kb(co.pid), rss_kb(ev.pid)
    if c and e and g < GENERATIONS - TAIL:
        samples.append((g, c, e))
    time.sleep(0.25)
if co.poll() is None:
    co.kill()
_, stderr = co.communicate()
ev.terminate()
ev.wait(10)
check(co.returncode == 0, f'the coordinator exited {co.returncode}: {stderr[-2000:]}')
if co.returncode == 0:
    check(os.path.isfile(os.path.join(out, 'optimum.json')), 'no optimum.json: the results were not written')
warm = [s for s in samples if s[0] >= WARM_UP]
check(len(warm) >= 10, f'too few samples after the warm-up ({len(warm)}) to judge the memory')
if len(warm) >= 10:
    for name, k in (('coordinator', 1), ('evaluator', 2)):
        growth = max(s[k] for s in warm) - warm[0][k]
        print(f'{name}: {warm[0][k]} kB at generation {warm[0][0]}, at most {warm[0][k] + growth} kB up to generation {warm[-1][0]} '
              f'(+{growth} kB; bound {BOUND_KB} kB)')
        check(growth <= BOUND_KB, f'{name} RSS grew by {growth} kB after the warm-up (bound {BOUND_KB} kB)')
print(f'{generation()} generations in {time.time() - started:.1f} s')
shutil.rmtree(work, ignore_errors=True)
exit_with_failures()
