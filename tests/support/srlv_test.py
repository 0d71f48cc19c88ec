"""What the Python tests share: the failure list with check() and exit_with_failures(), the DDS
domains of the test, the loopback DDS environment, and a process's output with a bound on its wait.
A script imports it from its own location:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
    from srlv_test import check, exit_with_failures"""
import os, subprocess, sys

__all__ = ['failures', 'check', 'exit_with_failures', 'test_domains', 'next_domain', 'loopback_env', 'communicate_or_kill']

failures = []

def check(condition, what):
    if not condition:
        failures.append(what)

def exit_with_failures(passed=None):
    """Prints every failure and exits 1 when there is one; else prints `passed`, if given, and exits 0."""
    for f in failures:
        print('FAIL:', f)
    print(f'{len(failures)} failure(s)')
    if passed and not failures:
        print(passed)
    sys.exit(1 if failures else 0)

def test_domains():
    """The DDS domains of this test: SRLV_TEST_DOMAIN, FIRST or FIRST-LAST, which tests/CMakeLists.txt
    sets per CTest test (srlv_test_domains), so that tests running in parallel never share one."""
    value = os.environ.get('SRLV_TEST_DOMAIN')
    if not value:
        sys.exit('SRLV_TEST_DOMAIN is not set: run the test through ctest, or set SRLV_TEST_DOMAIN=FIRST[-LAST]')
    first, _, last = value.partition('-')
    return range(int(first), int(last or first) + 1)

_unused_domains = None

def next_domain():
    """The next domain of this test's range not yet handed out; a test that needs more than its range
    holds fails at once (give it more in tests/CMakeLists.txt)."""
    global _unused_domains
    if _unused_domains is None:
        _unused_domains = iter(test_domains())
    d = next(_unused_domains, None)
    if d is None:
        sys.exit(f'the test needs more DDS domains than SRLV_TEST_DOMAIN={os.environ["SRLV_TEST_DOMAIN"]} holds')
    return d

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
