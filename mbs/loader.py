"""Load generated equations: `mbs.load(name)` or `mbs.load(model)`.

A :class:`GeneratedModel` gives the model's names, default parameters and allocating
wrappers (convenient, for scripts and tests) beside the compiled in-place functions in
``.compiled`` (for hot loops: ``eq.compiled.mass_matrix(q, params, M)``).
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import json
import os
import shutil
import sys
import tempfile
import tomllib
from functools import lru_cache
from pathlib import Path

import numpy as np

from .kernels import compiled_module
from .model import Model, ModelError


class StaleEquationsError(RuntimeError):
    """The generated files were made from another description than the current one."""


def project_root() -> Path:
    """The project folder: the one holding this mbs package and its pyproject.toml (never
    looked up from the current directory, so it is the same wherever Python runs)."""
    folder = Path(__file__).resolve().parent.parent
    if not (folder / "pyproject.toml").exists():
        raise FileNotFoundError(f"no pyproject.toml beside the mbs package in {folder}: "
                                "install the project from its checkout (pip install -e .)")
    return folder


def cache_root() -> Path:
    """mbs's cache folder: $MBS_CACHE_DIR, else ~/.cache/mbs."""
    return Path(os.environ.get("MBS_CACHE_DIR", Path.home() / ".cache" / "mbs"))


def _generator_stamp() -> str:
    """Digest of the generator's sources: generated files depend on them too."""
    digest = hashlib.sha256()
    for path in sorted((Path(__file__).parent / "symbolic").glob("*.py")):
        digest.update(path.name.encode() + path.read_bytes())
    return digest.hexdigest()


def cached_package(model: Model) -> Path:
    """The generated package of `model` in the cache, generated only on the first call for
    this description and generator (folder <cache>/models/<name>-<digest>/<name>)."""
    from .symbolic import generate
    key = hashlib.sha256((model.description_hash() + _generator_stamp()).encode()).hexdigest()[:16]
    final = cache_root() / "models" / f"{model.name}-{key}"
    if not final.exists():
        final.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{model.name}-", dir=final.parent))
        generate(model, tmp / model.name)
        try:
            os.rename(tmp, final)  # atomic: a parallel process sees all files or none
        except OSError:  # another process made it first
            shutil.rmtree(tmp, ignore_errors=True)
    return final / model.name


@lru_cache(maxsize=None)
def registry() -> dict:
    """{model name: 'module:function'} from pyproject.toml [tool.mbs.models]."""
    data = tomllib.loads((project_root() / "pyproject.toml").read_text())
    return dict(data.get("tool", {}).get("mbs", {}).get("models", {}))


def build_registered(name: str) -> Model:
    """Call the registered description function of model `name`."""
    reg = registry()
    if name not in reg:
        raise ModelError(f"unknown model '{name}'; registered: {', '.join(sorted(reg)) or 'none'}"
                         " (see [tool.mbs.models] in pyproject.toml)")
    module, _, func = reg[name].partition(":")
    model = getattr(importlib.import_module(module), func)()
    if model.name != name:
        raise ModelError(f"registered function {reg[name]} returned model '{model.name}', "
                         f"expected '{name}'")
    return model


def _import_package(folder: Path, modname: str, jit=True):
    if not jit:
        return _import_interpreted(folder, modname)
    spec = importlib.util.spec_from_file_location(
        modname, folder / "__init__.py", submodule_search_locations=[str(folder)])
    module = importlib.util.module_from_spec(spec)
    sys.modules[modname] = module
    spec.loader.exec_module(module)
    return module


def _import_interpreted(folder: Path, modname: str):
    """The generated functions as plain Python (no numba compile: slow calls, instant start).

    For tests of the generated mathematics on many models; numerically the same code.
    """
    import types
    module = types.ModuleType(modname)
    module.__file__ = str(folder / "__init__.py")
    namespace = {}
    for path in sorted(folder.glob("*.py")):
        if path.name in ("__init__.py", "kernels.py"):  # kernels.py: the LLVM kernels
            continue
        text = path.read_text().replace("from numba import njit", "njit = lambda **kw: (lambda f: f)")
        exec(compile(text, str(path), "exec"), namespace)
        setattr(module, path.stem, namespace[path.stem])
    return module


def load(model, check=True, folder=None, jit=True) -> "GeneratedModel":
    """Generated equations of a registered model name, or of a Model object.

    A Model not registered is generated into `folder`, or by default into the cache
    (:func:`cached_package`: once per description), and compiled there; a name is read
    from generated/<name>/ and, with check=True,
    verified against the current description. jit=False runs the generated code as
    plain Python (no compile wait; for tests on many models).
    """
    if isinstance(model, Model):
        from .symbolic import generate
        if folder is None:
            pkg = cached_package(model)
        else:
            pkg = Path(folder) / model.name
            generate(model, pkg)
        tag = hashlib.sha1(str(pkg.resolve()).encode()).hexdigest()[:12]
        module = _import_package(pkg, f"_mbs_generated_{model.name}_{tag}", jit)
        if jit:
            module = compiled_module(pkg, module.__name__)
        return GeneratedModel(module, pkg)
    name = str(model)
    pkg = project_root() / "generated" / name
    if not (pkg / "metadata.json").exists():
        raise StaleEquationsError(f"no generated equations for '{name}' in {pkg}: "
                                  f"run `python -m mbs.generate {name}`")
    module = (compiled_module(pkg, f"generated.{name}") if jit
              else _import_interpreted(pkg, f"_mbs_interpreted_{name}"))
    eq = GeneratedModel(module, pkg)
    if check:
        current = build_registered(name).description_hash()
        if current != eq.meta["description_hash"]:
            raise StaleEquationsError(
                f"generated/{name} was made from another description of '{name}' "
                f"(hash {eq.meta['description_hash'][:12]} vs current {current[:12]}): "
                f"run `python -m mbs.generate {name}`")
    return eq


class GeneratedModel:
    """Names, default parameters and wrappers of one generated model."""

    def __init__(self, module, folder: Path):
        self.compiled = module
        self.folder = Path(folder)
        self.meta = json.loads((self.folder / "metadata.json").read_text())
        m = self.meta
        self.name = m["name"]
        self.nq = m["nq"]
        self.joints = m["joints"]
        self.bodies = m["bodies"]
        self.points = m["points"]
        self.nbody = len(self.bodies)
        self.npt = len(self.points)
        self.nh = m["nh"]
        self.param_names = m["params"]
        self.params = np.array(m["param_values"], dtype=float)
        self.q0 = np.array(m["q0"], dtype=float)
        self.qd0 = np.array(m["qd0"], dtype=float)
        self.parent = np.array(m["parent"], dtype=np.int64)

    # ---- names -> indices -------------------------------------------------------
    def joint_index(self, name: str) -> int:
        try:
            return self.joints.index(name)
        except ValueError:
            raise ModelError(f"model '{self.name}' has no coordinate '{name}'") from None

    def point_index(self, name: str) -> int:
        try:
            return self.points.index(name)
        except ValueError:
            raise ModelError(f"model '{self.name}' has no point '{name}'") from None

    def body_index(self, name: str) -> int:
        try:
            return self.bodies.index(name)
        except ValueError:
            raise ModelError(f"model '{self.name}' has no body '{name}'") from None

    def param_index(self, name: str) -> int:
        try:
            return self.param_names.index(name)
        except ValueError:
            raise ModelError(f"model '{self.name}' has no parameter '{name}'") from None

    def with_params(self, **values) -> np.ndarray:
        """A copy of the default parameters with some changed by name (m_thigh=2.0)."""
        p = self.params.copy()
        for k, v in values.items():
            p[self.param_index(k)] = v
        self.check_params(p)
        return p

    def check_params(self, params) -> None:
        """Structural zeros were pruned at generation: they cannot be changed at run time."""
        params = np.asarray(params, dtype=float)
        if params.shape != self.params.shape:
            raise ModelError(f"model '{self.name}' expects {self.params.size} parameters, "
                             f"got {params.shape}")
        for name in self.meta["structural_zeros"]:
            i = self.param_names.index(name)
            if params[i] != 0.0:
                raise ModelError(f"parameter '{name}' is zero in the description of "
                                 f"'{self.name}' and was pruned at generation: set it in the "
                                 "description and run `python -m mbs.generate`")

    # ---- allocating wrappers ---------------------------------------------------------
    def _p(self, params):
        return self.params if params is None else np.asarray(params, dtype=float)

    def _forces(self, frc, trq):
        z = np.zeros((self.nbody, 3))
        return (z if frc is None else np.asarray(frc, float)), (z if trq is None else np.asarray(trq, float))

    def mass_matrix(self, q, params=None):
        M = np.zeros((self.nq, self.nq))
        self.compiled.mass_matrix(np.asarray(q, float), self._p(params), M)
        return M

    def nonlinear_terms(self, q, qd, frc=None, trq=None, params=None):
        c = np.zeros(self.nq)
        frc, trq = self._forces(frc, trq)
        self.compiled.nonlinear_terms(np.asarray(q, float), np.asarray(qd, float), frc, trq,
                                      self._p(params), c)
        return c

    def inverse_dynamics(self, q, qd, qdd, frc=None, trq=None, params=None):
        Q = np.zeros(self.nq)
        frc, trq = self._forces(frc, trq)
        self.compiled.inverse_dynamics(np.asarray(q, float), np.asarray(qd, float),
                                       np.asarray(qdd, float), frc, trq, self._p(params), Q)
        return Q

    def forward_dynamics(self, q, qd, Qq=None, frc=None, trq=None, params=None):
        """qdd = M^-1 (Qq - c) (dense solve; the simulator uses the tree factorisation)."""
        M = self.mass_matrix(q, params)
        c = self.nonlinear_terms(q, qd, frc, trq, params)
        Qq = np.zeros(self.nq) if Qq is None else np.asarray(Qq, float)
        return np.linalg.solve(M, Qq - c)

    def all_sensors(self, q, qd, params=None) -> dict:
        n = self.npt
        out = {"P": np.zeros((n, 3)), "R": np.zeros((n, 3, 3)), "V": np.zeros((n, 3)),
               "OM": np.zeros((n, 3)), "J": np.zeros((n, 6, self.nq)), "JdQd": np.zeros((n, 6))}
        self.compiled.sensors(np.asarray(q, float), np.asarray(qd, float), self._p(params),
                              out["P"], out["R"], out["V"], out["OM"], out["J"], out["JdQd"])
        return out

    def sensor(self, point, q, qd, params=None) -> dict:
        """P, R, V, OM, J (6 x nq), JdQd of one named point (inertial frame)."""
        k = self.point_index(point)
        return {key: val[k] for key, val in self.all_sensors(q, qd, params).items()}

    def _require(self, function, what):
        if not hasattr(self.compiled, function):
            raise ModelError(f"model '{self.name}' has no {what}, so no {function} was generated")

    def link_kinematics(self, q, qd, params=None):
        self._require("link_kinematics", "links")
        nl = len(self.meta["links"])
        Z, Zd, JZ = np.zeros(nl), np.zeros(nl), np.zeros((nl, self.nq))
        self.compiled.link_kinematics(np.asarray(q, float), np.asarray(qd, float),
                                      self._p(params), Z, Zd, JZ)
        return Z, Zd, JZ

    def constraints(self, q, qd, params=None):
        self._require("constraints", "constraints")
        h, J, jd = np.zeros(self.nh), np.zeros((self.nh, self.nq)), np.zeros(self.nh)
        self.compiled.constraints(np.asarray(q, float), np.asarray(qd, float),
                                  self._p(params), h, J, jd)
        return h, J, jd

    def __repr__(self):
        return (f"GeneratedModel('{self.name}', nq={self.nq}, bodies={self.nbody}, "
                f"points={self.npt}, constraints={self.nh})")
