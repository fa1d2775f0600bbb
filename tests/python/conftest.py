"""pytest setup of the Python module's tests: support.py is importable from them."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
