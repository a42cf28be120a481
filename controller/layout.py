"""Named offsets of the controller's flat float64 arrays (inputs, robot sensors, state).

Compiled code indexes those arrays with module-level integer constants; an
:class:`Offsets` hands them out by name, one block after the other, so that no offset
is typed by hand::

    SEN = Offsets("robot sensors")
    SEN_Q = SEN.block("q", 6, "joint angles [rad]")
    SEN_GRF = SEN.block("grf", 2, "foot forces [N]")
    N_SEN = SEN.size

The simulator has its own, fuller builder (``mbs.layout``, blocks, nesting, record
columns); this package keeps this small one because the controller imports neither the
simulator nor the robot model (the project's layering: the same controller runs on the
robot).
"""
from __future__ import annotations


class Offsets:
    """Consecutive named blocks of one flat array, from offset 0."""

    def __init__(self, name: str):
        self.name = name
        self.size = 0
        self.blocks: dict[str, tuple[int, int, str]] = {}

    def block(self, name: str, width: int = 1, doc: str = "") -> int:
        """Append `width` floats named `name`; returns their first offset."""
        if name in self.blocks:
            raise ValueError(f"{self.name}: block {name!r} is defined twice")
        if int(width) < 1:
            raise ValueError(f"{self.name}: block {name!r} needs a width >= 1, got {width}")
        offset = self.size
        self.blocks[name] = (offset, int(width), doc)
        self.size += int(width)
        return offset

    def describe(self) -> str:
        """One line per block: offset, width, name, meaning."""
        rows = [f"{self.name}: {self.size} floats"]
        rows += [f"  {o:5d} {w:5d}  {n:<14} {d}".rstrip() for n, (o, w, d) in self.blocks.items()]
        return "\n".join(rows)
