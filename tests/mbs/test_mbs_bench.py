"""tools/bench_generate.py runs (generation-only mode) and reports sane numbers."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests.tools.test_tools_bad_input import tool as tool_module

ROOT = Path(__file__).resolve().parents[2]


def test_bench_help_and_no_compile(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "tools" / "bench_generate.py"), "--help"],
                         capture_output=True, text=True, check=True, timeout=120)
    assert "--no-compile" in out.stdout and "--sizes" in out.stdout
    bench_generate = tool_module("bench_generate")
    assert bench_generate.main(["--sizes", "2", "3", "--no-compile", "--json",
                                str(tmp_path / "b.json")]) == 0
    rows = json.loads((tmp_path / "b.json").read_text())["rows"]
    assert [(r["kind"], r["bodies"]) for r in rows] == [("chain", 2), ("chain", 3), ("tree", 2), ("tree", 3)]
    assert [r["nq"] for r in rows] == [2, 3, 6 + len(bench_generate.tree(2).bodies[1].joints),
                                       6 + sum(len(b.joints) for b in bench_generate.tree(3).bodies[1:])]
    for r in rows:
        assert r["ops_mc"]["mul"] > 0 and r["gen_s"] > 0 and r["gen_cpu_s"] > 0
    # a longer chain needs more operations
    assert rows[1]["ops_mc"]["mul"] > rows[0]["ops_mc"]["mul"]


def test_cold_worker_calls_every_generated_function(tmp_path):
    """The cold mode's first call of each generated function in its public form (a kernel
    reading the sin/cos table fills its own): it failed on point_kinematics once the
    kernels took the table."""
    bench_generate = tool_module("bench_generate")
    from mbs.kernels import available
    from mbs.symbolic import generate
    if not available():
        pytest.skip("numba/llvmlite not the pinned series")
    model = bench_generate.KINDS["tree"](2, 0)
    pkg = tmp_path / model.name
    generate(model, pkg)
    kernels = json.loads((pkg / "metadata.json").read_text())["kernels"]
    assert any("trig" in k["args"] and name != "joint_trig" for name, k in kernels.items())
    out = bench_generate.run_worker(pkg, "_bench_cold_test", "cold", "llvm", tmp_path / "numba")
    named = {"mass_matrix": "M", "nonlinear_terms": "c"}
    assert {f"{named.get(name, name)}_first_s" for name in kernels} <= set(out)
    assert out["all_first_s"] >= out["M_first_s"] > 0
