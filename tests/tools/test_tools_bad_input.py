"""Bad input to the tools: plot_run on folders that are not (whole) runs, walk and
simulate with bad time options, continue_gait with a bad --refine or --stage. Each
gives a one-line error naming the file or option (exit status 2), never a traceback."""
import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from mbs.results import Run, load_run

TOOLS = Path(__file__).resolve().parents[2] / "tools"


def tool(name):
    spec = importlib.util.spec_from_file_location(f"_tool_{name}", TOOLS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(TOOLS))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(TOOLS))
    return module


def small_run(folder):
    n = 5
    z = np.zeros((n, 2))
    Run(t=np.arange(n) * 0.01, q=z, qd=z, qdd=z, Qq=z, Qc=z, ux=np.zeros((n, 0)),
        meta={"model": "toy", "joints": ["a", "b"], "stop_reason": "t_end reached",
              "limit": -math.inf}).save(folder)
    return folder


def test_plot_run_bad_folders(tmp_path, capsys):
    plot = tool("plot_run")
    good = small_run(tmp_path / "good")
    assert plot.main([str(good)]) == 0 and (good / "plot.png").exists()
    assert load_run(good).meta["limit"] == "-Infinity"  # strict JSON record
    cases = {}
    cases["empty"] = tmp_path / "empty"
    cases["empty"].mkdir()
    cut = small_run(tmp_path / "cut")
    raw = (cut / "data.npz").read_bytes()
    (cut / "data.npz").write_bytes(raw[: len(raw) // 2])
    cases["cut"] = cut
    nometa = small_run(tmp_path / "nometa")
    (nometa / "meta.json").unlink()
    cases["nometa"] = nometa
    badmeta = small_run(tmp_path / "badmeta")
    (badmeta / "meta.json").write_text('{"model": ')
    cases["badmeta"] = badmeta
    expect = {"empty": "no data.npz", "cut": "data.npz is truncated",
              "nometa": "has no meta.json", "badmeta": "meta.json is not valid JSON"}
    for key, folder in cases.items():
        capsys.readouterr()
        assert plot.main([str(folder)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("error: ") and str(folder) in err and expect[key] in err, err
        assert "Traceback" not in err


@pytest.mark.parametrize("argv, expect", [
    (["--dt", "0"], "--dt 0.0: must be > 0"), (["--dt", "nan"], "--dt nan"),
    (["--dt=-5e-4"], "--dt -0.0005"), (["--dt", "3e-4"], "divide the 1 ms"),
    (["--t-end", "nan"], "--t-end nan"), (["--t-end", "1e-5"], "--t-end 1e-05"),
])
def test_walk_time_options(tmp_path, capsys, argv, expect):
    walk = tool("walk")
    with pytest.raises(SystemExit) as exit_:
        walk.main(argv + ["--out", str(tmp_path / "w")])
    assert exit_.value.code == 2 and expect in capsys.readouterr().err
    assert not (tmp_path / "w").exists()


@pytest.mark.parametrize("argv, expect", [
    (["--dt", "0"], "dt=0.0 must be a finite number > 0"),
    (["--t-end", "inf"], "t_end=inf must be a finite number"),
    (["--save-every", "0"], "save_every=0 must be an integer >= 1"),
    (["--dt", "1", "--t-end", "0.5"], "dt=1.0 is longer than the run"),
])
def test_simulate_time_options(tmp_path, capsys, argv, expect):
    simulate = tool("simulate")
    with pytest.raises(SystemExit) as exit_:
        simulate.main(["stand"] + argv + ["--out", str(tmp_path / "s")])
    assert exit_.value.code == 2 and expect in capsys.readouterr().err


@pytest.mark.parametrize("argv, expect", [
    (["--from", "coman_model/params/walk.json", "--ramp", "t_end=10", "--refine", "0"], "--refine"),
    (["--from", "coman_model/params/walk.json", "--ramp", "t_end=10", "--refine", "2",
      "--set", 'walker="scaled-human"'], "--refine"),
    (["--stage", "v_ref=0.6"], "--stage goes with --ship"),
    (["--origin", "coman_model/params/walk.json"], "--origin goes with --ship"),
    (["--ship", "g.json", "--legs", "docs/continuation/L4", "--stage", "v_ref=0.7"],
     "no reached stage 'v_ref=0.7'"),
])
def test_continue_gait_refine_and_stage_options(tmp_path, capsys, argv, expect, monkeypatch):
    monkeypatch.chdir(TOOLS.parent)
    argv = [str(tmp_path / a) if a == "g.json" else a for a in argv]
    assert tool("continue_gait").main(argv + ["--out", str(tmp_path / "c")]) == 2
    assert expect in capsys.readouterr().err


def test_optimize_fitness_params_keep_names_and_check_numbers():
    parse = tool("optimize").parse_fitness_params
    assert parse(["over_seeds=mean", "last_term=stall", "k_v=50"]) == dict(
        over_seeds="mean", last_term="stall", k_v=50.0)
    with pytest.raises(ValueError, match="k_v"):
        parse(["k_v=fast"])
    with pytest.raises(ValueError, match="KEY=VALUE"):
        parse(["v_top=1"])
