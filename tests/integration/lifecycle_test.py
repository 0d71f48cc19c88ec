#!/usr/bin/env python3
"""Process lifecycle and data safety (issue 14, section 2) on real processes, each DDS run on its own
domain over loopback:
- an idle srlv-evaluator (no coordinator) sleeps: under 1 % of a core over 10 s;
- an early config error with evaluator processes exits 2 at once, 10 times out of 10, no process left;
- a stopped (SIGSTOP) evaluator neither stalls the campaign past its deadline nor blocks the final
  results: exit 0, the optimum of the threads run, the stopped child killed;
- a full disk (RLIMIT_FSIZE: writes beyond the limit fail with EFBIG) stops the campaign with an
  error and leaves the last checkpoint whole: --resume then ends on the undisturbed optimum, and
  its results.pb (the whole campaign) is byte for byte the undisturbed one;
- --resume refuses (exit 2) a folder that disagrees with its checkpoint: generations.csv missing,
  short, or a crafted generations_csv_bytes of 1 TB (protoc re-encodes the checkpoint), and the
  file is never resized to it;
- a config that is /dev/zero, a FIFO or over 16 MB, and --threads 100000, exit 2 within seconds;
- progress into a pipe is whole lines (no carriage returns); srlv --version names version and commit.
Usage: lifecycle_test.py SRLV EXAMPLES_DIR DEPLOY_DIR IDL_DIR"""
import json, os, re, resource, signal, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, loopback_env, next_domain

srlv, examples, deploy, idl = sys.argv[1:5]
bindir = os.path.dirname(srlv)
env = loopback_env(deploy)
work = tempfile.mkdtemp(prefix='lifecycle-')

def children_of(pid):
    r = subprocess.run(['pgrep', '-P', str(pid)], capture_output=True, text=True)
    return [int(p) for p in r.stdout.split()]

def cpu_ticks(pid):
    fields = open(f'/proc/{pid}/stat').read().rsplit(')', 1)[1].split()
    return int(fields[11]) + int(fields[12])  # utime + stime

# The idle evaluator, measured while the other checks run.
idle = subprocess.Popen([os.path.join(bindir, 'srlv-evaluator'), '--campaign', f'idle-{os.getpid()}',
                         '--domain', str(next_domain())],
                        env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(1.0)
idle_t0, idle_ticks0 = time.time(), cpu_ticks(idle.pid)

base = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
base = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" variant: JDE islands: 2 population: 10 generations: 30 seed: 7 migration_interval: 5 }', base, count=1)
base = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 10 improvisations: 16 batch: 8 }', base)
base += '\nservice { result_deadline_s: 1 evaluator_wait_s: 30 }\n'
problem = os.path.join(work, 'problem.pbtxt')
open(problem, 'w').write(base)

def optimize(name, *args, preexec=None, timeout=180):
    out = os.path.join(work, name)
    t0 = time.time()
    r = subprocess.run([srlv, 'optimize', '--config', problem, '--out', out, '--quiet'] + list(args), env=env, capture_output=True, text=True,
                       timeout=timeout, preexec_fn=preexec)
    return out, r, time.time() - t0

def optimum(out):
    try:
        return json.load(open(os.path.join(out, 'optimum.json')))
    except OSError:
        return None

ref_out, r, _ = optimize('threads', '--evaluators', '0')
check(r.returncode == 0, f'the threads run exited {r.returncode}: {r.stderr[-300:]}')
reference = optimum(ref_out)

# An early config error, with evaluator processes asked for: exit 2 at once, nothing left behind.
bad = os.path.join(work, 'bad.pbtxt')
open(bad, 'w').write(base.replace('result_deadline_s: 1 ', 'result_deadline_s: -1 '))
for k in range(10):
    p = subprocess.Popen([srlv, 'optimize', '--config', bad, '--out', os.path.join(work, f'bad{k}'),
                          '--evaluators', '2', '--domain', str(next_domain()), '--quiet'],
                         env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        _, err = p.communicate(timeout=20)
        check(p.returncode == 2 and 'result_deadline_s' in err, f'early config error, run {k}: exit {p.returncode}: {err[-200:]}')
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        check(False, f'early config error, run {k}: hung')

# A stopped evaluator: the campaign goes on without it and the results are written; the child is killed.
# 300 generations (a few seconds over 2 processes), so that the campaign is still running when the
# evaluator is stopped, against a threads run of the same budget.
long_out, r, _ = optimize('threads-long', '--evaluators', '0', '--generations', '300')
check(r.returncode == 0, f'the long threads run exited {r.returncode}: {r.stderr[-300:]}')
long_reference = optimum(long_out)
stopped_out = os.path.join(work, 'stopped')
p = subprocess.Popen([srlv, 'optimize', '--config', problem, '--out', stopped_out, '--evaluators', '2',
                      '--domain', str(next_domain()), '--quiet',
                      '--generations', '300'], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
deadline = time.time() + 60
while (not os.path.exists(os.path.join(stopped_out, 'generations.csv')) or len(children_of(p.pid)) < 2) and time.time() < deadline:
    time.sleep(0.05)
time.sleep(0.2)
kids = children_of(p.pid)
check(len(kids) == 2, f'{len(kids)} evaluator processes, not 2')
if kids:
    os.kill(kids[0], signal.SIGSTOP)
t0 = time.time()
try:
    _, err = p.communicate(timeout=120)
    check(p.returncode == 0, f'a stopped evaluator: exit {p.returncode}: {err[-300:]}')
    check(time.time() - t0 < 40, f'a stopped evaluator: the campaign took {time.time() - t0:.1f} s after the stop')
except subprocess.TimeoutExpired:
    p.kill()
    p.communicate()
    check(False, 'a stopped evaluator hung the campaign')
for k in kids:
    alive = os.path.exists(f'/proc/{k}') and open(f'/proc/{k}/stat').read().rsplit(')', 1)[1].split()[0] != 'Z'
    check(not alive, f'evaluator {k} left behind')
stopped = optimum(stopped_out)
check(stopped is not None and long_reference is not None and stopped['design_vector'] == long_reference['design_vector'],
      'a stopped evaluator: a different optimum than the threads run')

# A full disk: the write fails, the checkpoint stays whole, --resume ends on the same optimum.
def small_disk():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (60000, 60000))
full_out, r, _ = optimize('full', '--evaluators', '0', preexec=small_disk)
check(r.returncode != 0, 'a full disk: the campaign did not notice')
check('cannot write' in r.stderr, f'a full disk: the error does not say so: {r.stderr[-300:]}')
check(os.path.exists(os.path.join(full_out, 'checkpoint.pb')), 'a full disk: no checkpoint left')
r = subprocess.run([srlv, 'optimize', '--config', problem, '--resume', full_out, '--evaluators', '0', '--quiet'], env=env, capture_output=True,
                   text=True, timeout=180)
check(r.returncode == 0, f'a full disk: --resume exited {r.returncode}: {r.stderr[-300:]}')
resumed = optimum(full_out)
check(resumed is not None and reference is not None and resumed['design_vector'] == reference['design_vector'] and
      resumed['fitness'] == reference['fitness'], 'a full disk: --resume ended on another optimum')
ref_pb, res_pb = os.path.join(ref_out, 'results.pb'), os.path.join(full_out, 'results.pb')
check(os.path.exists(res_pb) and open(ref_pb, 'rb').read() == open(res_pb, 'rb').read(),
      'a full disk: results.pb after --resume is not the undisturbed one (the whole campaign)')

# --resume of a folder that disagrees with its checkpoint.
def resume_refused(name, damage):
    out = os.path.join(work, name)
    subprocess.run(['cp', '-r', full_out, out], check=True)
    damage(out)
    r = subprocess.run([srlv, 'optimize', '--config', problem, '--resume', out, '--evaluators', '0', '--quiet'], env=env, capture_output=True,
                       text=True, timeout=60)
    check(r.returncode == 2, f'--resume of a folder with {name}: exit {r.returncode}, not 2: {r.stderr[-200:]}')
    csv = os.path.join(out, 'generations.csv')
    check(not os.path.exists(csv) or os.path.getsize(csv) < 10**8, f'--resume of a folder with {name}: generations.csv resized')

resume_refused('no-generations', lambda out: os.remove(os.path.join(out, 'generations.csv')))
def shorten(out):
    csv = os.path.join(out, 'generations.csv')
    os.truncate(csv, os.path.getsize(csv) // 2)
resume_refused('a short generations.csv', shorten)
def craft(out):
    cp = os.path.join(out, 'checkpoint.pb')
    text = subprocess.run(['protoc', '-I', idl, '--decode=srlv.checkpoint.Checkpoint', 'srlv/checkpoint.proto'], stdin=open(cp, 'rb'),
                          capture_output=True, check=True).stdout.decode()
    text, n = re.subn(r'generations_csv_bytes: \d+', 'generations_csv_bytes: 1000000000000', text)
    check(n == 1, 'could not craft the checkpoint (no generations_csv_bytes)')
    crafted = subprocess.run(['protoc', '-I', idl, '--encode=srlv.checkpoint.Checkpoint', 'srlv/checkpoint.proto'], input=text.encode(),
                             capture_output=True, check=True).stdout
    open(cp, 'wb').write(crafted)
if subprocess.run(['protoc', '--version'], capture_output=True).returncode == 0:
    resume_refused('a crafted byte count', craft)

# Configs that are not files, or too big, and absurd thread counts.
fifo = os.path.join(work, 'fifo')
os.mkfifo(fifo)
big = os.path.join(work, 'big.pbtxt')
with open(big, 'w') as f:
    f.write(base)
    f.write('#' * (17 << 20))
for name, args in [('/dev/zero', ['--config', '/dev/zero']), ('a FIFO', ['--config', fifo]), ('a 17 MB config', ['--config', big]),
                   ('--threads 100000', ['--config', problem, '--threads', '100000'])]:
    t0 = time.time()
    try:
        r = subprocess.run([srlv, 'optimize', '--out', os.path.join(work, 'x'), '--evaluators', '0', '--quiet'] + args, env=env,
                           capture_output=True, text=True, timeout=20)
        check(r.returncode == 2, f'{name}: exit {r.returncode}, not 2: {r.stderr[-200:]}')
    except subprocess.TimeoutExpired:
        check(False, f'{name}: hung')

# Progress into a pipe: whole lines, no carriage returns; and srlv --version.
r = subprocess.run([srlv, 'optimize', '--config', problem, '--out', os.path.join(work, 'piped'), '--evaluators', '0'], env=env,
                   capture_output=True, text=True, timeout=180)
check(r.returncode == 0 and 'gen ' in r.stderr and '\r' not in r.stderr, f'progress into a pipe: exit {r.returncode}, {r.stderr[:200]!r}')
r = subprocess.run([srlv, '--version'], capture_output=True, text=True, timeout=10)
check(r.returncode == 0 and re.match(r'srlv \d+\.\d+\.\d+ \(git \w+\)', r.stdout), f'srlv --version: {r.returncode} {r.stdout!r}')
version_txt = os.path.join(work, 'piped', 'version.txt')
check(os.path.exists(version_txt) and open(version_txt).read() == r.stdout, 'the results folder has no version.txt of srlv --version')

idle_s = time.time() - idle_t0
if idle_s < 10:
    time.sleep(10 - idle_s)
    idle_s = time.time() - idle_t0
cpu = (cpu_ticks(idle.pid) - idle_ticks0) / os.sysconf('SC_CLK_TCK') / idle_s
idle.terminate()
idle.wait(timeout=10)
check(cpu < 0.01, f'an idle evaluator used {100 * cpu:.1f} % of a core')
print(f'idle evaluator: {100 * cpu:.2f} % of a core over {idle_s:.0f} s')
exit_with_failures()
