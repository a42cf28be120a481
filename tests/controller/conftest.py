import sys
from pathlib import Path

# allow running from a checkout without `pip install -e .`
_ROOT = Path(__file__).resolve().parents[2]
if str(_ROOT) not in sys.path:
    sys.path.insert(0, str(_ROOT))
