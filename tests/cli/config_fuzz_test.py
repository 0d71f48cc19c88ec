#!/usr/bin/env python3
"""A deterministic fuzz sample of the config reader (issue 14, section 4): mutated example configs
(a numeric value replaced by NaN, inf, 0, -1, 1e308, a denormal, 2^31-1, 2^63-1..., a line deleted,
an enum replaced, the file cut short) run through `srlv vehicle`, `srlv cost` and a tiny
`srlv optimize`. Every run must end with exit 0 or 2 within its timeout: never a crash, a hang or
an internal error (exit 1).
Usage: config_fuzz_test.py SRLV EXAMPLES_DIR [RUNS] [SEED]   (the full sweep: a larger RUNS)"""
import concurrent.futures, os, random, re, subprocess, sys, tempfile

srlv, examples = sys.argv[1:3]
runs = int(sys.argv[3]) if len(sys.argv) > 3 else 240
rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 14)
work = tempfile.mkdtemp(prefix='config-fuzz-')
NASTY = ['nan', '-nan', 'inf', '-inf', '0', '-0', '-1', '1e308', '-1e308', '4.9e-324', '1e-300', '2147483647', '-2147483648',
         '2147483648', '9223372036854775807', '-9223372036854775808', '18446744073709551615', '0.5', '1e6', '3']
NUMBER = re.compile(r'(\b[a-zA-Z_]\w*\s*:\s*)(-?[0-9][0-9.eE+-]*|-?inf|nan)')
ENUM = re.compile(r'(\b[a-zA-Z_]\w*\s*:\s*)([A-Z][A-Z0-9_]+)\b')

design = open(os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')).read()
free = open(os.path.join(examples, 'reference_500kg_rp1.pbtxt')).read()
free = re.sub(r'optimizer \{[^}]*\}', 'optimizer { algorithm: "DE" islands: 1 population: 5 generations: 2 seed: 1 }', free, count=1)
free = re.sub(r'reuse_optimizer \{[^}]*\}', 'reuse_optimizer { algorithm: "IHS" memory_size: 4 improvisations: 8 batch: 4 }', free)
free += '\nservice { result_deadline_s: 5 evaluator_wait_s: 5 }\n'

def mutate(text):
    kind = rng.random()
    if kind < 0.7:
        spots = list(NUMBER.finditer(text))
        m = rng.choice(spots)
        return text[:m.start(2)] + rng.choice(NASTY) + text[m.end(2):], f'{m.group(1).strip()} {text[m.start(2):m.end(2)]} -> nasty'
    if kind < 0.8:
        spots = list(ENUM.finditer(text))
        if spots:
            m = rng.choice(spots)
            return text[:m.start(2)] + rng.choice(['BOGUS', '7', '-1', '"RTLS"']) + text[m.end(2):], f'enum {m.group(1).strip()}'
    if kind < 0.9:
        lines = text.split('\n')
        k = rng.randrange(len(lines))
        return '\n'.join(lines[:k] + lines[k + 1:]), f'line {k + 1} deleted'
    cut = rng.randrange(len(text))
    return text[:cut], f'cut at {cut}'

cases = []
for k in range(runs):
    optimize = k % 8 == 7  # one in eight through a tiny campaign (the optimizer, reuse_optimizer and service blocks)
    text, what = mutate(free if optimize else design)
    if optimize:
        # The optimizer blocks most of the time.
        if rng.random() < 0.6:
            block = rng.choice(['optimizer', 'reuse_optimizer', 'service'])
            m = re.search(block + r' \{[^}]*\}', free)
            inner = m.group(0)
            spots = list(NUMBER.finditer(inner))
            s = rng.choice(spots)
            text = free[:m.start()] + inner[:s.start(2)] + rng.choice(NASTY) + inner[s.end(2):] + free[m.end():]
            what = f'{block}.{s.group(1).strip()} -> nasty'
        args = ['optimize', '--evaluators', '0', '--threads', '1', '--quiet', '--out', os.path.join(work, f'out{k}')]
    else:
        args = [rng.choice(['vehicle', 'cost'])]
    path = os.path.join(work, f'case{k}.pbtxt')
    open(path, 'w').write(text)
    cases.append((k, what, path, args))

def run(case):
    k, what, path, args = case
    try:
        r = subprocess.run([srlv] + args + ['--config', path], capture_output=True, text=True, timeout=60)
        return case, r.returncode, r.stderr[-300:]
    except subprocess.TimeoutExpired:
        return case, 'hang', ''

failures = []
statuses = {}
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for (k, what, path, args), status, err in pool.map(run, cases):
        statuses[status] = statuses.get(status, 0) + 1
        if status not in (0, 2):
            failures.append(f'case {k} ({what}; srlv {args[0]}; {path}): status {status}: {err.strip()}')
print(f'{runs} runs, exit statuses {statuses}')
for f in failures:
    print('FAIL:', f)
print(f'{len(failures)} failure(s)')
sys.exit(1 if failures else 0)
