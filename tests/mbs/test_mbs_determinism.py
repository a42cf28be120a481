"""The same description gives byte-identical generated files (also in a new process
with a different hash seed)."""
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

from mbs.symbolic import generate
from models import walker

ROOT = Path(__file__).resolve().parents[2]


def digests(files):
    return {name: hashlib.sha256(text.encode()).hexdigest() for name, text in files.items()}


def test_generation_is_deterministic(tmp_path):
    a = generate(walker(), tmp_path / "walker")
    b = generate(walker(), None)
    assert a == b
    assert set(a) >= {"mass_matrix.py", "nonlinear_terms.py", "inverse_dynamics.py",
                      "sensors.py", "link_kinematics.py", "constraints.py", "metadata.json"}
    # the same files on disk
    assert {p.name: p.read_text() for p in (tmp_path / "walker").iterdir()} == a
    # in a separate process, with another hash seed (set/dict iteration order)
    walker().save(tmp_path / "walker.json")
    code = ("import hashlib, json, sys; from mbs import Model; from mbs.symbolic import generate; "
            f"f = generate(Model.load({str(tmp_path / 'walker.json')!r}), None); "
            "print(json.dumps({n: hashlib.sha256(t.encode()).hexdigest() for n, t in f.items()}))")
    for seed in ("12345" if os.environ.get("PYTHONHASHSEED") != "12345" else "54321",):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT))
        out = subprocess.run([sys.executable, "-c", code], env=env, cwd=tmp_path,
                             capture_output=True, text=True, check=True, timeout=300)
        assert json.loads(out.stdout) == digests(a), f"PYTHONHASHSEED={seed} changed the output"


def test_different_descriptions_differ():
    a = generate(walker(), None)
    m = walker()
    m.body("arm").mass = 1.2  # a parameter value: same code, different hash and metadata
    b = generate(m, None)
    assert a["metadata.json"] != b["metadata.json"]
    assert json.loads(a["metadata.json"])["description_hash"] != json.loads(b["metadata.json"])["description_hash"]
