#!/usr/bin/env python3
"""A deterministic fuzz sample of the config reader (issue 14, section 4): mutated example configs
(a numeric value replaced by NaN, inf, 0, -1, 1e308, a denormal, 2^31-1, 2^63-1..., a line deleted,
an enum replaced, the file cut short) run through `srlv vehicle`, `srlv cost` and a tiny
`srlv optimize`. Every run must end with exit 0 or 2 within its timeout: never a crash, a hang or
an internal error (exit 1). Besides:
- targeted values that once passed (latitude NaN, an azimuth, speeds, inclination, eccentricity,
  propellant prices, 2^31-1 launches, a grid-fin coefficient of 1e308...) must be refused (exit 2)
  with the file and the line of the mutated field, and the field's name;
- an error that names the mutated field must name its line (not an enclosing or another line);
- a run that is accepted prints no NaN or inf (in --json: no NaN/Infinity literal, a number or null);
- bad arguments of srlv optimize (--out on a file or where no folder can be made, --domain out of
  range) exit 2.
Usage: config_fuzz_test.py SRLV EXAMPLES_DIR [RUNS] [SEED]   (the full sweep: scripts/fuzz-config.sh)"""
import concurrent.futures, json, os, random, re, subprocess, sys, tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures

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

def line_at(text, offset):
    return text.count('\n', 0, offset) + 1

# Targeted: (field, value, block it goes in when the example lacks it). Each must be refused at its line.
TARGETED = [('latitude_deg', v, 'launch_site') for v in ('nan', '-nan', '90.5', '-inf')] + \
    [('longitude_deg', 'inf', 'launch_site'), ('launch_azimuth_deg', 'nan', 'mission'), ('launch_azimuth_deg', '1e308', 'mission'),
     ('initial_speed_mps', '-1', 'mission'), ('initial_speed_mps', 'nan', 'mission'), ('inclination_deg', '181', 'target_orbit'),
     ('inclination_deg', 'nan', 'target_orbit'), ('max_eccentricity', 'nan', 'target_orbit'), ('max_eccentricity', '1', 'target_orbit'),
     ('to_altitude_m', 'inf', 'ascent_throttle'), ('fraction', 'nan', 'ascent_throttle'), ('total_launches', '2147483647', 'cost'),
     ('first_stage_reuses', '2147483647', 'cost'), ('learning_factor', 'nan', 'cost'), ('launches_per_year', '1e308', 'cost'),
     ('grid_fin_axial_coefficient', '1e308', 'flight'), ('grid_fin_axial_coefficient', 'nan', 'flight'),
     ('relative_tolerance', 'nan', 'flight'), ('max_dynamic_pressure_Pa', 'inf', 'ascent'), ('engines', '2147483647', 'stage'),
     ('reentry_target_speed_mps', 'nan', 'reuse'), ('min_throttle', '-1', 'reuse'),
     ('fuel_eur_per_kg', 'nan', 'price'), ('oxidizer_eur_per_kg', '-1', 'price'), ('fuel_eur_per_kg', 'inf', 'price')]
BLOCKS = {'flight': 'flight {\n}\n', 'ascent': 'flight { ascent {\n} }\n'}  # appended: the design has no flight block

def targeted(text, field, value, block):
    """The text with field: value (replacing the example's value, or in a new line of its block) and its line."""
    m = re.search(r'\b' + field + r'\s*:\s*[^\s}]+', text)
    if m:
        return text[:m.start()] + f'{field}: {value}' + text[m.end():], line_at(text, m.start())
    if block in BLOCKS:
        text = text + BLOCKS[block]
        at = text.rindex('\n}') if block != 'ascent' else text.rindex('\n} }')
        return text[:at] + f'\n  {field}: {value}' + text[at:], line_at(text, at) + 1
    if block == 'price':  # a price of the design's propellant, in its cost block
        m = re.search(r'\bcost\s*\{', text)
        return text[:m.end()] + f' propellant_price {{ propellant: LOX_RP1\n  {field}: {value} }}\n' + text[m.end():], line_at(text, m.end()) + 1
    m = re.search(r'\b' + block + r'\s*\{', text)
    return text[:m.end()] + f'\n  {field}: {value}\n' + text[m.end():], line_at(text, m.end()) + 1

def mutate(text):
    """A mutated text, what was done, and (field, line) when one field at one line was changed."""
    kind = rng.random()
    if kind < 0.7:
        spots = list(NUMBER.finditer(text))
        m = rng.choice(spots)
        field = re.match(r'\w+', m.group(1)).group(0)
        return (text[:m.start(2)] + rng.choice(NASTY) + text[m.end(2):], f'{m.group(1).strip()} {text[m.start(2):m.end(2)]} -> nasty',
                (field, line_at(text, m.start(2))))
    if kind < 0.8:
        spots = list(ENUM.finditer(text))
        if spots:
            m = rng.choice(spots)
            field = re.match(r'\w+', m.group(1)).group(0)
            return (text[:m.start(2)] + rng.choice(['BOGUS', '7', '-1', '"RTLS"']) + text[m.end(2):], f'enum {m.group(1).strip()}',
                    (field, line_at(text, m.start(2))))
    if kind < 0.9:
        lines = text.split('\n')
        k = rng.randrange(len(lines))
        return '\n'.join(lines[:k] + lines[k + 1:]), f'line {k + 1} deleted', None
    cut = rng.randrange(len(text))
    return text[:cut], f'cut at {cut}', None

cases = []  # (k, what, path, args, expect): expect None, or (field, line, must_refuse)
for k in range(runs):
    optimize = k % 8 == 7  # one in eight through a tiny campaign (the optimizer, reuse_optimizer and service blocks)
    if not optimize and k % 8 in (1, 4):  # a quarter: a targeted value, through vehicle, cost or simulate
        field, value, block = TARGETED[(k // 4) % len(TARGETED)]
        text, line = targeted(design, field, value, block)
        what, expect = f'{field}: {value}', (field, line, True)
        args = [rng.choice(['vehicle', 'cost', 'simulate'])]
    else:
        text, what, spot = mutate(free if optimize else design)
        expect = (spot[0], spot[1], False) if spot else None
        args = [rng.choice(['vehicle', 'cost'])]
        if args[0] == 'vehicle' or rng.random() < 0.5:
            args.append('--json')
    if optimize:
        expect = None
        # The optimizer blocks most of the time.
        if rng.random() < 0.6:
            block = rng.choice(['optimizer', 'reuse_optimizer', 'service'])
            m = re.search(block + r' \{[^}]*\}', free)
            inner = m.group(0)
            spots = list(NUMBER.finditer(inner))
            s = rng.choice(spots)
            text = free[:m.start()] + inner[:s.start(2)] + rng.choice(NASTY) + inner[s.end(2):] + free[m.end():]
            what = f'{block}.{s.group(1).strip()} -> nasty'
            expect = (re.match(r'\w+', s.group(1)).group(0), line_at(free, m.start() + s.start(2)), False)
        args = ['optimize', '--evaluators', '0', '--threads', '1', '--quiet', '--out', os.path.join(work, f'out{k}')]
    path = os.path.join(work, f'case{k}.pbtxt')
    open(path, 'w').write(text)
    cases.append((k, what, path, args, expect))

# Bad arguments of srlv optimize, on a config that is fine: exit 2 each, before any work.
good = os.path.join(work, 'good.pbtxt')
open(good, 'w').write(free)
a_file = os.path.join(work, 'a_file')
open(a_file, 'w').write('not a folder\n')
tiny = ['optimize', '--evaluators', '0', '--threads', '1', '--quiet']
for n, extra in enumerate([['--out', a_file], ['--out', os.path.join(a_file, 'below')], ['--out', '/proc/srlv-no-folder-here'],
                           ['--out', os.path.join(work, 'dom1'), '--domain', '233'], ['--out', os.path.join(work, 'dom2'), '--domain', '-1']]):
    cases.append((runs + n, ' '.join(extra), good, tiny + extra, 'exit 2'))

NON_FINITE = re.compile(r'(?<![\w.])[-+]?(nan|inf|infinity)(?![\w])', re.IGNORECASE)

def problems(case, status, out, err):
    """What is wrong with a run's outcome (empty: nothing)."""
    k, what, path, args, expect = case
    if status not in (0, 2):
        return [f'status {status}: {err.strip()[-300:]}']
    if expect == 'exit 2':
        return [] if status == 2 else ['accepted (exit 0), expected exit 2']
    found = []
    if status == 0:
        if expect and expect[2]:
            found.append('accepted, expected a refusal at its line')
        if '--json' in args:
            try:
                json.loads(out, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
            except ValueError as e:
                found.append(f'--json output is not strict JSON: {e}')
        elif NON_FINITE.search(out):
            found.append(f'output with a non-finite number: {NON_FINITE.search(out).group(0)!r}')
    elif expect:
        field, line, must = expect
        m = re.search(re.escape(path) + r':(\d+): ([\w.\[\]]+):', err)
        named = m and re.sub(r'\[\d+\]', '', m.group(2)).split('.')[-1] == field
        if must and not named:
            found.append(f'the error does not name {field} (line {line}): {err.strip()[-300:]}')
        if named and int(m.group(1)) != line:
            found.append(f'the error names line {m.group(1)}, the field is at line {line}: {err.strip()[-300:]}')
    return found
def run(case):
    k, what, path, args, expect = case
    try:
        r = subprocess.run([srlv] + args + ['--config', path], capture_output=True, text=True, timeout=60)
        return case, r.returncode, r.stdout, r.stderr
    except subprocess.TimeoutExpired:
        return case, 'hang', '', ''

statuses = {}
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for case, status, out, err in pool.map(run, cases):
        statuses[status] = statuses.get(status, 0) + 1
        for problem in problems(case, status, out, err):
            check(False, f'case {case[0]} ({case[1]}; srlv {" ".join(case[3])}; {case[2]}): {problem}')
print(f'{len(cases)} runs, exit statuses {statuses}')
exit_with_failures()
