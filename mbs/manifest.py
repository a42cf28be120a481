"""Recorded hashes of a generated package (hashes.json), checked when it is loaded.

`python -m mbs.generate` writes hashes.json beside the generated files: the SHA-256
of every other file it wrote (the numba functions, metadata.json with the default
parameters, model.json). Loading compares them, so a hand-edited generated file is an
error naming the file instead of silently different equations.
"""
from __future__ import annotations

import hashlib
import json
from pathlib import Path

MANIFEST = "hashes.json"


class StaleEquationsError(RuntimeError):
    """Generated files missing, edited after generation (they differ from their recorded
    hashes), or made from another description than the current one. Names the file."""


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def manifest_text(files: dict) -> str:
    """hashes.json for {file name: text} (every file but the manifest itself)."""
    hashes = {name: _sha256(text.encode()) for name, text in sorted(files.items()) if name != MANIFEST}
    return json.dumps({"sha256": hashes}, indent=1) + "\n"


def verify(folder, regenerate: str, allow_extra=False) -> None:
    """Raise StaleEquationsError if a file of `folder` is missing, differs from its
    recorded hash, or (unless allow_extra) is a .py file the generator did not write.
    regenerate: the command that rewrites the folder (for the message)."""
    folder = Path(folder)
    path = folder / MANIFEST
    try:
        recorded = json.loads(path.read_text())["sha256"]
    except FileNotFoundError:
        raise StaleEquationsError(f"{path} is missing, so the generated files cannot be checked: "
                                  f"run `{regenerate}`") from None
    except (ValueError, KeyError, TypeError) as exc:
        raise StaleEquationsError(f"{path} is not a valid hash record ({exc}): "
                                  f"run `{regenerate}`") from exc
    for name, digest in recorded.items():
        file = folder / name
        if not file.exists():
            raise StaleEquationsError(f"{file} is missing: run `{regenerate}`")
        if _sha256(file.read_bytes()) != digest:
            raise StaleEquationsError(
                f"{file} differs from what the generator wrote (edited by hand?); generated "
                f"files must not be edited: change the description and run `{regenerate}`")
    extra = sorted(p.name for p in folder.glob("*.py") if p.name not in recorded)
    if extra and not allow_extra:
        raise StaleEquationsError(f"{folder} holds files the generator did not write "
                                  f"({', '.join(extra)}): run `{regenerate}`")
