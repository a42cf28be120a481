"""Named layouts of a flat array: the hooks' ``user`` array and the records it holds.

The hooks of a run share one float64 ``user`` array (:mod:`mbs.hooks`): constants,
discrete states and scratch of every part of a plant side by side. Compiled hooks index
it with module-level integer constants (numba folds them in at compile time). A
:class:`Layout` hands those integers out by name, so that no offset is typed by hand
and no two parts can overlap::

    LAYOUT = Layout("plant")
    N_ACT = LAYOUT.field("n_act", "number of actuator blocks in use")
    ROPE = LAYOUT.block("rope", fields=("k", "d", "rest_length"), doc="rope model")
    ROPE_K = ROPE["k"]                       # an int: user[ROPE_K]
    ACTS = LAYOUT.block("actuators", ACTUATOR.size, count=32)
    ACT0 = ACTS.offset                       # actuator k at ACT0 + k * ACTS.width
    WALK = LAYOUT.extend("walk")             # blocks appended after the plant's
    print(WALK.describe())

A layout used as the field list of one repeated record (a struct: an actuator's
parameters, a contact point's state) starts at 0, and its :meth:`Layout.field` offsets
are relative to the record. :meth:`Layout.within` lays out the inside of a block that
another module owns (the plant's free controller area). A layout that another one
extends or nests in is frozen: adding to it raises, so blocks never overlap.

Record channels (what a ``record`` hook writes into a row) have widths known only at
set-up (the number of actuators): :func:`columns` gives their first columns from the
``{name: width}`` channel dict of the run, which a set-up writes into a block whose
fields are the channel names (:meth:`Block.fill`), so the compiled hook reads
``row[int(user[COL_GRF]) + k]`` rather than a hand-kept ``5 + 3 * n``.
"""
from __future__ import annotations

from dataclasses import dataclass, field


class LayoutError(ValueError):
    """A layout that does not fit: duplicate name, bad width, overflow, frozen parent."""


@dataclass(frozen=True)
class Block:
    """``count`` consecutive records of ``width`` floats from ``offset``, named ``name``;
    ``fields``: names of the first floats of a single record (block[name] is their
    absolute offset); ``doc``: what it holds (units)."""
    name: str
    offset: int
    width: int
    count: int = 1
    fields: tuple = ()
    doc: str = ""
    layout: "Layout" = field(default=None, repr=False, compare=False)

    @property
    def size(self) -> int:
        """Number of floats of the block (count x width)."""
        return self.count * self.width

    @property
    def end(self) -> int:
        """First offset after the block."""
        return self.offset + self.size

    @property
    def slice(self) -> slice:
        return slice(self.offset, self.end)

    def __getitem__(self, name: str) -> int:
        """Absolute offset of field `name`."""
        try:
            return self.offset + self.fields.index(name)
        except ValueError:
            raise LayoutError(f"block {self.name!r} has no field {name!r} "
                              f"(fields: {', '.join(self.fields) or 'none'})") from None

    def record(self, k: int) -> int:
        """Offset of record k of a repeated block."""
        if not 0 <= k < self.count:
            raise LayoutError(f"block {self.name!r}: record {k} outside 0..{self.count - 1}")
        return self.offset + k * self.width

    def fill(self, user, values: dict) -> None:
        """Write {field: value} for every field of the block (missing or extra names
        raise, naming them)."""
        missing = [f for f in self.fields if f not in values]
        extra = [k for k in values if k not in self.fields]
        if missing or extra:
            raise LayoutError(f"block {self.name!r}: values missing for {missing}, "
                              f"unknown fields {extra}")
        for name, v in values.items():
            user[self[name]] = v


class Layout:
    """Blocks laid out one after the other from ``base``; ``capacity``: the most floats
    it may take (None: no limit). See the module docstring."""

    def __init__(self, name: str, base: int = 0, capacity: int | None = None, parent=None):
        self.name = name
        self.base = int(base)
        self.capacity = capacity
        self.parent = parent
        self.blocks: dict[str, Block] = {}
        self.nested: dict[str, Layout] = {}
        self._end = self.base
        self._frozen_by = None

    # ---- building ---------------------------------------------------------------------
    def block(self, name: str, width: int | None = None, count: int = 1, fields=(),
              doc: str = "") -> Block:
        """Append a block of `count` records of `width` floats (default: one per field)."""
        fields = tuple(fields)
        if self._frozen_by is not None:
            raise LayoutError(f"layout {self.name!r} is frozen ({self._frozen_by} builds on "
                              f"it): block {name!r} would overlap")
        if name in self.blocks:
            raise LayoutError(f"layout {self.name!r} already has a block {name!r}")
        if len(set(fields)) != len(fields):
            raise LayoutError(f"block {name!r}: duplicate field names {fields}")
        width = len(fields) if width is None else int(width)
        if width < 1 or count < 1 or width < len(fields):
            raise LayoutError(f"block {name!r}: width {width} x count {count} must be >= 1 "
                              f"and hold its {len(fields)} fields")
        if fields and count != 1:
            raise LayoutError(f"block {name!r}: a repeated block takes a struct layout's "
                              "width, not fields")
        b = Block(name, self._end, width, count, fields, doc, self)
        if self.capacity is not None and b.end > self.base + self.capacity:
            raise LayoutError(f"layout {self.name!r}: block {name!r} ends at {b.end}, past "
                              f"its {self.capacity} floats from {self.base}")
        self.blocks[name] = b
        self._end = b.end
        return b

    def field(self, name: str, doc: str = "") -> int:
        """Append a one-float block; returns its offset."""
        return self.block(name, 1, doc=doc).offset

    def extend(self, name: str) -> "Layout":
        """A layout of blocks appended after this one's (which is frozen from now on)."""
        self._freeze(name)
        return Layout(name, self._end, parent=self)

    def within(self, block: Block, name: str | None = None) -> "Layout":
        """A layout of the inside of `block` (one of this layout's), at most its size."""
        if self.blocks.get(block.name) is not block:
            raise LayoutError(f"block {block.name!r} is not a block of layout {self.name!r}")
        if block.name in self.nested:
            raise LayoutError(f"block {block.name!r} of {self.name!r} is laid out already")
        inner = Layout(name or block.name, block.offset, block.size)
        self.nested[block.name] = inner
        return inner

    def _freeze(self, by: str) -> None:
        if self._frozen_by is not None:
            return
        self._frozen_by = by

    # ---- reading ----------------------------------------------------------------------
    @property
    def size(self) -> int:
        """End of the last block: the array size a layout starting at 0 needs."""
        return self._end

    @property
    def width(self) -> int:
        """Floats taken by this layout's own blocks."""
        return self._end - self.base

    def chain(self) -> list["Layout"]:
        """This layout's ancestors (extend) first, then itself."""
        out, lay = [], self
        while lay is not None:
            out.append(lay)
            lay = lay.parent
        return out[::-1]

    def describe(self) -> str:
        """A table of every block of this layout and its ancestors: offset, size, name,
        fields, meaning; nested layouts indented under their block."""
        chain = self.chain()
        lines = [f"{' + '.join(lay.name for lay in chain)}: {self.size} floats",
                 f"  {'offset':>6} {'size':>7}  {'name':<22} [fields] content"]
        for lay in chain:
            if len(chain) > 1:
                lines.append(f"  -- {lay.name} --")
            lines += lay._rows("  ")
        return "\n".join(lines)

    def _rows(self, indent) -> list[str]:
        out = []
        for b in self.blocks.values():
            size = f"{b.count}x{b.width}" if b.count > 1 else str(b.width)
            text = b.doc
            if b.fields and b.fields != (b.name,):
                text = f"[{' '.join(b.fields)}] {text}".rstrip()
            out.append(f"{indent}{b.offset:6d} {size:>7}  {b.name:<22} {text}".rstrip())
            if b.name in self.nested:
                out += self.nested[b.name]._rows(indent + "    ")
        return out


def columns(channels: dict) -> dict:
    """{name: first column} of a record row holding `channels` ({name: width}) in order."""
    out, c = {}, 0
    for name, width in channels.items():
        if int(width) < 0:
            raise LayoutError(f"record channel {name!r} has a negative width {width}")
        out[name] = c
        c += int(width)
    return out
