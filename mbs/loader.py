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
from numba import njit

from .kernels import compiled_module
from .manifest import StaleEquationsError, verify  # noqa: F401 (StaleEquationsError: API)
from .model import Model, ModelError, check_model_name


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
        _publish(final, lambda tmp: generate(model, tmp / model.name))
    return final / model.name


def _publish(final: Path, write) -> None:
    """Make the cache folder `final` by write(tmp) into a temporary sibling folder, then
    one rename: a parallel process sees all its files or none; if another process made
    it first, its folder is kept."""
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}-", dir=final.parent))
    write(tmp)
    try:
        os.rename(tmp, final)
    except OSError:  # another process made it first
        shutil.rmtree(tmp, ignore_errors=True)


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
        for name in (path.stem, f"{path.stem}_trig"):  # _trig: the variant taking the table
            if name in namespace:
                setattr(module, name, namespace[name])
    return module


def load(model, check=True, folder=None, jit=True) -> "GeneratedModel":
    """Generated equations of a model name, or of a Model object.

    A Model not registered is generated into `folder`, or by default into the cache
    (:func:`cached_package`: once per description), and compiled there. A name is read
    from <folder>/<name>/ (default: the project's generated/), after checking its files
    against their recorded hashes (hashes.json); with check=True a registered name is
    also checked against its current description, a name generated with
    `python -m mbs.generate --urdf/--json` against the model.json written beside it.
    jit=False runs the generated code as plain Python (no compile wait; for tests on
    many models).
    """
    if isinstance(model, Model):
        from .symbolic import generate
        check_model_name(model.name)
        if folder is None:
            pkg = cached_package(model)
        else:
            pkg = Path(folder) / model.name
            generate(model, pkg)
        # just written; a folder that other files share (a test cache) may hold more
        verify(pkg, "mbs.load(model) again", allow_extra=True)
        tag = hashlib.sha1(str(pkg.resolve()).encode()).hexdigest()[:12]
        module = _import_package(pkg, f"_mbs_generated_{model.name}_{tag}", jit)
        if jit:
            module = compiled_module(pkg, module.__name__)
        return GeneratedModel(module, pkg)
    if not isinstance(model, str):
        raise ModelError(f"mbs.load expects a model name or a Model, got {type(model).__name__}")
    name = check_model_name(model)
    registered = name in registry()
    in_project = folder is None
    pkg = (project_root() / "generated" if in_project else Path(folder)) / name
    regenerate = _regenerate_command(name, registered, pkg)
    if not (pkg / "metadata.json").exists():
        raise StaleEquationsError(f"no generated equations for '{name}' in {pkg}: "
                                  f"run `{regenerate}`" + _where_else(name, registered, in_project))
    verify(pkg, regenerate)
    if in_project:
        module = (compiled_module(pkg, f"generated.{name}") if jit
                  else _import_interpreted(pkg, f"_mbs_interpreted_{name}"))
    else:
        tag = hashlib.sha1(str(pkg.resolve()).encode()).hexdigest()[:12]
        module = _import_package(pkg, f"_mbs_generated_{name}_{tag}", jit)
        if jit:
            module = compiled_module(pkg, module.__name__)
    eq = GeneratedModel(module, pkg)
    if check:
        current = (build_registered(name) if registered and in_project
                   else Model.load(pkg / "model.json")).description_hash()
        if current != eq.meta["description_hash"]:
            raise StaleEquationsError(
                f"{pkg} was made from another description of '{name}' "
                f"(hash {eq.meta['description_hash'][:12]} vs current {current[:12]}): "
                f"run `{regenerate}`")
    return eq


def _regenerate_command(name, registered, pkg) -> str:
    if registered:
        return f"python -m mbs.generate {name}"
    return f"python -m mbs.generate --json {pkg / 'model.json'} --name {name}" + (
        "" if pkg.parent == project_root() / "generated" else f" --out {pkg.parent}")


def _where_else(name, registered, in_project) -> str:
    if registered or not in_project:
        return ""
    reg = ", ".join(sorted(registry())) or "none"
    return (f"; '{name}' is not registered (registered: {reg}): generate it with "
            f"`python -m mbs.generate --urdf FILE --name {name}` (or --json), or register its "
            "description function in pyproject.toml [tool.mbs.models]; a model generated with "
            f"--out DIR loads with mbs.load('{name}', folder='DIR')")


class SingularConfigurationWarning(RuntimeWarning):
    """The mass matrix is singular at this state (aligned joint axes; see mbs.singular)."""


class SingularConfigurationError(ModelError):
    """A computation needs M^-1 where M is singular (aligned joint axes)."""


@njit(cache=True)
def no_point_kinematics(q, trig, qd, params, P, R, V, OM):
    """The point kinematics of no point (GeneratedModel.point_kinematics_for of an empty
    set): P, R, V, OM are not written."""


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
        self._runs = None  # rotation_runs(), read when first needed
        self._subsets = {}  # point_kinematics_for: {point indices: function}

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
        if np.shape(params) != self.params.shape:
            raise ModelError(f"model '{self.name}' expects {self.params.size} parameters, "
                             f"got shape {np.shape(params)}")
        params = self._input("check_params", "params", params, self.params.shape)
        for name in self.meta["structural_zeros"]:
            i = self.param_names.index(name)
            if params[i] != 0.0:
                raise ModelError(f"parameter '{name}' is zero in the description of "
                                 f"'{self.name}' and was pruned at generation: set it in the "
                                 "description and run `python -m mbs.generate`")

    # ---- argument checks (the allocating wrappers' boundary) ----------------------------
    def shapes(self, function: str) -> dict:
        """{argument: shape} of a compiled in-place function, outputs last (in call order).

        The compiled functions (``eq.compiled.*``) check nothing, to keep hot loops
        free of checks: a wrong shape there reads or writes out of bounds. Call
        :meth:`check_arguments` once before a hot loop, or use the allocating wrappers,
        which check every argument."""
        n, nb, npt = self.nq, self.nbody, self.npt
        nl, nh, npar = len(self.meta["links"]), self.nh, self.params.size
        q, p, f = {"q": (n,)}, {"params": (npar,)}, {"frc": (nb, 3), "trq": (nb, 3)}
        kin = {"P": (npt, 3), "R": (npt, 3, 3), "V": (npt, 3), "OM": (npt, 3)}
        table = {
            "mass_matrix": {**q, **p, "M": (n, n)},
            "nonlinear_terms": {**q, "qd": (n,), **f, **p, "c": (n,)},
            "inverse_dynamics": {**q, "qd": (n,), "qdd": (n,), **f, **p, "Q": (n,)},
            "point_kinematics": {**q, "qd": (n,), **p, **kin},
            "sensors": {**q, "qd": (n,), **p, **kin, "J": (npt, 6, n), "JdQd": (npt, 6)},
            "link_kinematics": {**q, "qd": (n,), **p, "Z": (nl,), "Zd": (nl,), "JZ": (nl, n)},
            "constraints": {**q, "qd": (n,), **p, "h": (nh,), "J": (nh, n), "jd": (nh,)},
        }
        if function not in table:
            raise ModelError(f"no generated function '{function}' (functions: {', '.join(table)})")
        return table[function]

    def check_arguments(self, function: str, *args) -> None:
        """Check the arguments of an in-place call eq.compiled.<function>(*args): float64,
        C-contiguous (writable for outputs) arrays of the shapes given by :meth:`shapes`.
        Raises ModelError naming the function and the argument."""
        shapes = self.shapes(function)
        if len(args) != len(shapes):
            raise ModelError(f"{function} takes {len(shapes)} arrays ({', '.join(shapes)}), "
                             f"got {len(args)}")
        for (name, shape), value in zip(shapes.items(), args):
            if not isinstance(value, np.ndarray) or value.dtype != np.float64:
                raise ModelError(f"{function}: argument {name} must be a float64 array, got "
                                 f"{type(value).__name__} {getattr(value, 'dtype', '')}")
            if value.shape != shape:
                raise ModelError(f"{function}: argument {name} has shape {value.shape}, model "
                                 f"'{self.name}' needs {shape}")
            if not (value.flags.c_contiguous and value.flags.writeable):
                raise ModelError(f"{function}: argument {name} must be C-contiguous and writable")

    def _input(self, function, name, value, shape=None):
        """value as a float64 array of the expected shape, or ModelError naming it."""
        shape = shape or self.shapes(function)[name]
        arr = np.asarray(value)
        if arr.dtype.kind not in "iuf":
            raise ModelError(f"{function}: argument {name} must be real numbers, got dtype "
                             f"{arr.dtype} ({type(value).__name__})")
        if arr.shape != shape:
            raise ModelError(f"{function}: argument {name} has shape {arr.shape}, model "
                             f"'{self.name}' needs {shape}")
        return np.ascontiguousarray(arr, dtype=np.float64)

    # ---- allocating wrappers ---------------------------------------------------------
    def _p(self, params, function):
        return self.params if params is None else self._input(function, "params", params)

    def _forces(self, frc, trq, function):
        z = np.zeros((self.nbody, 3))
        return ((z if frc is None else self._input(function, "frc", frc)),
                (z if trq is None else self._input(function, "trq", trq)))

    def _state(self, function, **values):
        return [self._input(function, name, value) for name, value in values.items()]

    def mass_matrix(self, q, params=None):
        """M(q) [kg, kg m, kg m^2]. A near-singular M (aligned joint axes, e.g. the
        Euler-angle base at pitch +-90 deg) gives a warning naming the joints."""
        M = np.zeros((self.nq, self.nq))
        (q,) = self._state("mass_matrix", q=q)
        self.compiled.mass_matrix(q, self._p(params, "mass_matrix"), M)
        self._warn_if_aligned(q)
        return M

    def _warn_if_aligned(self, q):
        from .singular import explain_singular
        why = explain_singular(self, q)
        if why:
            import warnings
            warnings.warn(f"model '{self.name}': the mass matrix is singular at this q: {why}",
                          SingularConfigurationWarning, stacklevel=3)

    def point_kinematics_for(self, points):
        """The in-place point kinematics (``point_kinematics_trig``, the loop's call) of
        the named points only (an iterable of point names; None: every point, the
        model's own function). Points not named are not written: their rows of P, R, V,
        OM keep what the caller put there (mbs.workspace.make_workspace: NaN).

        Its kernel (mbs.symbolic.generator.point_subset) is built once per model,
        generator and set of points into <cache>/points/<name>-<digest>/ and compiled
        like the model's; its stores are those of the full kernel for these points (the
        same operations: the same bits). Without the LLVM kernels (MBS_BACKEND=numba or
        other numba/llvmlite versions, mbs.kernels) it is the full function, which
        computes every point. No point named (hooks that read no point, e.g. a free
        fall or joint forces alone): a function that writes nothing."""
        full = self.compiled.point_kinematics_trig
        if points is None:
            return full
        keep = sorted({self.point_index(n) for n in points})
        if not keep and self.npt:
            return no_point_kinematics
        if len(keep) == self.npt or not hasattr(self.compiled, "_point_kinematics"):
            return full  # every point, or the numba-compiled Python functions
        if tuple(keep) in self._subsets:
            return self._subsets[tuple(keep)]
        from .kernels import kernel_module
        key = hashlib.sha256(" ".join([self.meta["description_hash"], _generator_stamp(),
                                       *map(str, keep)]).encode()).hexdigest()[:16]
        final = cache_root() / "points" / f"{self.name}-{key}"
        if not final.exists():
            self._write_point_subset(final, keep)
        module = kernel_module(final)
        found = full if module is None else module.point_kinematics_trig  # None: warned
        self._subsets[tuple(keep)] = found
        return found

    def _write_point_subset(self, final: Path, keep: list) -> None:
        from .symbolic.generator import array_shapes, llvm_kernel, point_subset, sensors
        from .symbolic.tree import Tree
        model = Model.load(self.folder / "model.json")
        tree = Tree(model)
        full, shapes = sensors(tree, False), array_shapes(tree)
        full.shapes = {a: shapes[a] for a in full.args}
        if llvm_kernel(model, full)[0] != self.meta["kernels"]["point_kinematics"]["symbol"]:
            raise StaleEquationsError(
                f"{self.folder}: its point_kinematics kernel is not what this generator "
                f"writes for model.json, so a kernel of some of its points would not match "
                f"it: regenerate '{self.name}' (python -m mbs.generate)")
        files = point_subset(model, keep)

        def write(tmp):
            for fname, text in files.items():
                (tmp / fname).write_text(text)
        _publish(final, write)

    def rotation_runs(self):
        """(Model from model.json, its mbs.singular.rotation_runs), read once."""
        if self._runs is None:
            from .singular import rotation_runs
            path = self.folder / "model.json"
            model = Model.load(path) if path.exists() else Model(self.name)
            self._runs = (model, rotation_runs(model))
        return self._runs

    def nonlinear_terms(self, q, qd, frc=None, trq=None, params=None):
        c = np.zeros(self.nq)
        frc, trq = self._forces(frc, trq, "nonlinear_terms")
        q, qd = self._state("nonlinear_terms", q=q, qd=qd)
        self.compiled.nonlinear_terms(q, qd, frc, trq, self._p(params, "nonlinear_terms"), c)
        return c

    def inverse_dynamics(self, q, qd, qdd, frc=None, trq=None, params=None):
        Q = np.zeros(self.nq)
        frc, trq = self._forces(frc, trq, "inverse_dynamics")
        q, qd, qdd = self._state("inverse_dynamics", q=q, qd=qd, qdd=qdd)
        self.compiled.inverse_dynamics(q, qd, qdd, frc, trq, self._p(params, "inverse_dynamics"), Q)
        return Q

    def forward_dynamics(self, q, qd, Qq=None, frc=None, trq=None, params=None):
        """qdd = M^-1 (Qq - c) (dense solve; the simulator uses the tree factorisation).
        SingularConfigurationError names aligned joint axes if M is singular."""
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("error", SingularConfigurationWarning)
            try:
                M = self.mass_matrix(q, params)
            except SingularConfigurationWarning as exc:
                raise SingularConfigurationError(str(exc)) from None
        c = self.nonlinear_terms(q, qd, frc, trq, params)
        Qq = np.zeros(self.nq) if Qq is None else self._input("forward_dynamics", "Qq", Qq, (self.nq,))
        return np.linalg.solve(M, Qq - c)

    def all_sensors(self, q, qd, params=None) -> dict:
        n = self.npt
        out = {"P": np.zeros((n, 3)), "R": np.zeros((n, 3, 3)), "V": np.zeros((n, 3)),
               "OM": np.zeros((n, 3)), "J": np.zeros((n, 6, self.nq)), "JdQd": np.zeros((n, 6))}
        q, qd = self._state("sensors", q=q, qd=qd)
        self.compiled.sensors(q, qd, self._p(params, "sensors"),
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
        q, qd = self._state("link_kinematics", q=q, qd=qd)
        self.compiled.link_kinematics(q, qd, self._p(params, "link_kinematics"), Z, Zd, JZ)
        return Z, Zd, JZ

    def constraints(self, q, qd, params=None):
        self._require("constraints", "constraints")
        h, J, jd = np.zeros(self.nh), np.zeros((self.nh, self.nq)), np.zeros(self.nh)
        q, qd = self._state("constraints", q=q, qd=qd)
        self.compiled.constraints(q, qd, self._p(params, "constraints"), h, J, jd)
        return h, J, jd

    def __repr__(self):
        return (f"GeneratedModel('{self.name}', nq={self.nq}, bodies={self.nbody}, "
                f"points={self.npt}, constraints={self.nh})")
