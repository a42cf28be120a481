"""`python -m mbs.generate`: regenerate the equations of registered models into generated/.

Models are registered in pyproject.toml under [tool.mbs.models] (name = "module:function").
"""
from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

from .loader import build_registered, project_root, registry
from .manifest import MANIFEST
from .model import Model, ModelError, check_model_name
from .symbolic import generate

GENERATED_EXTENSIONS = ("py", "json", "ll")  # files of a generated model folder


def _diff(files: dict, folder: Path) -> list[str]:
    """Names of files that differ from (or are missing in, or extra in) folder."""
    bad = [n for n, text in files.items()
           if not (folder / n).exists() or (folder / n).read_text() != text]
    if folder.exists():
        bad += [p.name for ext in GENERATED_EXTENSIONS for p in folder.glob(f"*.{ext}")
                if p.name not in files]
    return sorted(set(bad))


def _is_generated_folder(folder: Path) -> bool:
    """An existing folder the generator may clear: empty, or written by the generator."""
    entries = [p for p in folder.iterdir() if p.name != "__pycache__"]
    return not entries or (folder / MANIFEST).exists() or (folder / "metadata.json").exists()


def _write_package(folder: Path, files: dict) -> None:
    """Replace the generated files of `folder` (and only those) by `files`."""
    if folder.exists():
        if not folder.is_dir() or not _is_generated_folder(folder):
            raise ModelError(f"{folder} exists and is not a generated model folder: choose "
                             "another --name or --out (nothing was deleted)")
        for ext in GENERATED_EXTENSIONS:
            for old in folder.glob(f"*.{ext}"):
                if old.name not in files:
                    old.unlink()
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        path = folder / name
        if not path.exists() or path.read_bytes() != text.encode():  # keep numba's cache valid
            path.write_text(text)


def _how_to_load(model_name: str, out_root: Path, root: Path) -> str:
    if out_root.resolve() == (root / "generated").resolve():
        return f"mbs.load('{model_name}')"
    return f"mbs.load('{model_name}', folder='{out_root}')"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m mbs.generate", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="*", help="models to generate (default: all registered)")
    ap.add_argument("--check", action="store_true",
                    help="write nothing; exit 1 and list files if generated/ is out of date")
    ap.add_argument("--list", action="store_true", help="list registered models and exit")
    ap.add_argument("--urdf", metavar="FILE", help="generate from a URDF file instead (needs --name)")
    ap.add_argument("--json", metavar="FILE", help="generate from a saved Model JSON (needs --name)")
    ap.add_argument("--name", help="model name for --urdf/--json")
    from .urdf import add_import_options
    add_import_options(ap.add_argument_group("--urdf import options"))
    ap.add_argument("--out", metavar="DIR", help="output folder (default: <project>/generated)")
    ap.add_argument("-q", "--quiet", action="store_true")
    args = ap.parse_args(argv)
    root = project_root()
    out_root = Path(args.out) if args.out else root / "generated"
    if args.list:
        for name, target in sorted(registry().items()):
            print(f"{name:28s} {target}")
        return 0
    try:
        if args.urdf or args.json:
            if args.name is None:
                ap.error("--urdf/--json need --name")
            check_model_name(args.name)
            if args.urdf:
                import warnings
                from .urdf import import_urdf
                with warnings.catch_warnings():   # the report below says it all, once
                    warnings.simplefilter("ignore")
                    model, report = import_urdf(args.urdf, name=args.name, floating=args.floating,
                                                mimic=args.mimic, strict=args.strict)
                if not args.quiet:
                    print("\n".join(report.lines()))
            else:
                model = Model.load(args.json)
                model.name = args.name
            models = [model]
        else:
            names = args.names or sorted(registry())
            models = [build_registered(check_model_name(n)) for n in names]
    except ModelError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    stale = []
    for model in models:
        folder = out_root / model.name
        if args.check:
            files = generate(model, None)
            bad = _diff(files, folder)
            stale += [f"generated/{model.name}/{b}" for b in bad]
        else:
            tmp = Path(tempfile.mkdtemp())
            files = generate(model, tmp / model.name, verbose=not args.quiet)
            bad = _diff(files, folder)
            shutil.rmtree(tmp, ignore_errors=True)
            if bad:
                try:
                    _write_package(folder, files)
                except ModelError as exc:
                    print(f"error: {exc}", file=sys.stderr)
                    return 2
            if not args.quiet:
                print(f"  -> {folder} ({'updated: ' + ', '.join(bad) if bad else 'unchanged'})")
            if (args.urdf or args.json) and not args.quiet:
                print(f"  load it with {_how_to_load(model.name, out_root, root)}")
    init = out_root / "__init__.py"
    if not args.check and not init.exists():
        init.write_text('"""Machine-written equations (python -m mbs.generate). Do not edit."""\n')
    if stale:
        print("generated/ is out of date; run `python -m mbs.generate`. Stale files:")
        for s in stale:
            print("  " + s)
        return 1
    if args.check and not args.quiet:
        print(f"generated/ is up to date ({len(models)} models)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
