#!/usr/bin/env python3
"""srlv montecarlo over the evaluator pool (issue 12): 250 samples of the cost factors and the CER
errors of the reference design give the same montecarlo.json and samples.csv with threads in the
process, with 1 and with 2 srlv-evaluator processes over real Cyclone DDS on loopback (the reference:
the thread run; sample i depends on the seed and i alone, and the evaluators run the same sample
evaluation). Each run on its own DDS domain.
Usage: dds_montecarlo_test.py SRLV EXAMPLES_DIR DEPLOY_DIR"""
import json, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import check, exit_with_failures, loopback_env, next_domain

srlv, examples, deploy = sys.argv[1:4]
env = loopback_env(deploy)

cost_factors = '''
sensitivity {
  parameter { path: "cost.transcost.f1" change: 0.1 }
  parameter { path: "cost.transcost.f3" change: 0.1 distribution: NORMAL }
  parameter { path: "cost.transcost.f10_development" change: 0.05 }
  parameter { path: "cost.transcost.f10_manufacturing" change: 0.05 }
  parameter { path: "cost.transcost.f11_manufacturing" change: 0.05 }
  parameter { path: "cost.transcost.fc" change: 0.3 one_sided: true distribution: TRIANGULAR }
  parameter { path: "cost.learning_factor" change: 0.05 change_down: 0.15 }
  parameter { path: "cost.launches_per_year" change: 0.5 relative: true }
  cer_errors: true
}
'''
domains = [next_domain(), next_domain()]
with tempfile.TemporaryDirectory() as out:
    design = os.path.join(out, 'design.pbtxt')
    open(design, 'w').write(open(os.path.join(examples, 'reference_500kg_rp1_design.pbtxt')).read() + cost_factors)
    runs = {}
    for name, extra in [('threads', ['--threads', '2']), ('one', ['--evaluators', '1', '--domain', str(domains[0])]),
                        ('two', ['--evaluators', '2', '--domain', str(domains[1])])]:
        d = os.path.join(out, name)
        r = subprocess.run([srlv, 'montecarlo', '--config', design, '--samples', '250', '--seed', '11', '--out', d, '--json'] + extra,
                           capture_output=True, text=True, timeout=240, env=env)
        check(r.returncode == 0, f'{name}: exit {r.returncode}: {r.stderr[-2000:]}')
        if r.returncode != 0:
            continue
        printed = json.loads(r.stdout)  # stdout is the JSON alone: the evaluators log to stderr
        runs[name] = (printed, open(os.path.join(d, 'samples.csv')).read())
    if 'threads' in runs:
        reference, samples = runs['threads']
        check(reference['samples'] == 250 and reference['cer_errors'] and reference['cost_only'], 'the thread run')
        for name in ['one', 'two']:
            if name not in runs:
                continue
            got, got_samples = runs[name]
            for key in ['price_per_flight', 'gtow_kg', 'orbit_share', 'landed_share', 'built_share', 'mean_parameter_values', 'parameters']:
                check(got[key] == reference[key], f'{name}: {key} {got[key]} against threads {reference[key]}')
            check(got_samples == samples, f'{name}: samples.csv differs from the thread run')

exit_with_failures(passed='dds montecarlo: threads, 1 and 2 evaluator processes agree')
