import sys
from pathlib import Path

# allow running from a checkout without `pip install -e .`, and `import reference`
_HERE = Path(__file__).resolve().parent
_ROOT = _HERE.parents[1]
for p in (_ROOT, _HERE):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))
