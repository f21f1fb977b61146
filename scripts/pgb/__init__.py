"""The analysis and picture code of the scripts in scripts/, as one package.

Each script (scripts/<name>.py) parses its arguments and calls a module of this package;
README.md beside this file says which module does what.
"""

import os

# scripts/, and the repository root above it (scenes/, build/ are found from there).
SCRIPTS_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(SCRIPTS_DIR)
