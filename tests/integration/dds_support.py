"""What the integration tests share: the loopback DDS environment, the failure list with check()
and finish(), and a process's output with a bound on its wait (imported from the test's own folder)."""
import os, subprocess, sys

failures = []

def check(condition, what):
    if not condition:
        failures.append(what)

def loopback_env(deploy):
    """The environment of a process on loopback-only Cyclone DDS (deploy/cyclonedds/loopback.xml)."""
    return dict(os.environ, CYCLONEDDS_URI='file://' + os.path.join(deploy, 'cyclonedds', 'loopback.xml'))

def communicate_or_kill(p, timeout, what):
    """p's stdout and stderr; a process still running after `timeout` s is killed and counted as hung."""
    try:
        return p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        check(False, f'{what} hung')
        return p.communicate()

def exit_with_failures():
    """Prints every failure and exits 1 when there is one."""
    for f in failures:
        print('FAIL:', f)
    print(f'{len(failures)} failure(s)')
    sys.exit(1 if failures else 0)
