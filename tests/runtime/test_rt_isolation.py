"""The runtime imports controller and never the simulator (mbs, coman_model, generated),
including its command line; and the sensor mapping is one function shared with the
simulation interface."""
import ast
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FORBIDDEN = ("mbs", "coman_model", "generated")


def test_runtime_sources_import_no_simulator_module():
    bad = []
    for path in sorted((ROOT / "controller" / "runtime").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            bad += [f"{path.name}: {n}" for n in names if n.split(".")[0] in FORBIDDEN]
    assert bad == []


def test_running_the_runtime_cli_loads_no_simulator_module():
    code = ("import sys, runpy\n"
            "sys.argv = ['controller.runtime', '--help']\n"
            "try:\n"
            "    runpy.run_module('controller.runtime', run_name='__main__')\n"
            "except SystemExit:\n"
            "    pass\n"
            "import controller.runtime.loop, controller.runtime.robot_io, controller.runtime.runlog\n"
            "print('LOADED=' + ','.join(m for m in sys.modules if m.split('.')[0] in %r))\n" % (FORBIDDEN,))
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=str(ROOT),
                       env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "LOADED=\n" in r.stdout or r.stdout.rstrip().endswith("LOADED=")


def test_one_sensor_mapping_shared_by_simulation_and_runtime():
    iface = (ROOT / "coman_model" / "interface.py").read_text()
    loop = (ROOT / "controller" / "runtime" / "loop.py").read_text()
    assert "sensors_to_inputs(" in iface and "sensors_to_inputs(" in loop
    assert "robot_to_inputs(" not in iface and "robot_to_inputs(" not in loop
