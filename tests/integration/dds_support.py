"""The integration tests' support is tests/support/srlv_test.py; this name is kept for a script that
still imports dds_support."""
import os, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'support'))
from srlv_test import *  # noqa: E402,F401,F403
