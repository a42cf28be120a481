"""mbs.layout: named blocks of the hooks' user array, checked for overlap and size."""
import numpy as np
import pytest

from mbs.layout import Layout, LayoutError, columns


def test_blocks_follow_each_other_and_fields_address_them():
    lay = Layout("plant")
    n = lay.field("n", "count")
    rope = lay.block("rope", fields=("k", "d", "length"))
    acts = lay.block("acts", 4, count=3)
    assert (n, rope.offset, rope["k"], rope["length"], acts.offset) == (0, 1, 1, 3, 4)
    assert (acts.size, acts.end, acts.record(2), lay.size) == (12, 16, 12, 16)
    user = np.zeros(lay.size)
    rope.fill(user, {"k": 2.0, "d": 3.0, "length": 4.0})
    assert user[rope.slice].tolist() == [2.0, 3.0, 4.0]


def test_extend_appends_and_freezes_the_parent():
    base = Layout("plant")
    base.block("a", 5)
    walk = base.extend("walk")
    p = walk.block("params", 3)
    assert p.offset == 5 and walk.size == 8 and walk.width == 3
    with pytest.raises(LayoutError, match="frozen.*'late'"):
        base.block("late", 1)   # would overlap the walk's blocks
    other = base.extend("push")   # an alternative extension starts at the same place
    assert other.block("push", 2).offset == 5
    assert [lay.name for lay in walk.chain()] == ["plant", "walk"]


def test_within_stays_inside_its_block():
    lay = Layout("plant")
    lay.field("n")
    ctrl = lay.block("controller", 4)
    inner = lay.within(ctrl, "flags")
    assert inner.field("on") == 1 and inner.block("tau", 3).end == ctrl.end
    with pytest.raises(LayoutError, match="past its 4 floats"):
        inner.field("one_more")
    with pytest.raises(LayoutError, match="laid out already"):
        lay.within(ctrl)
    with pytest.raises(LayoutError, match="not a block of layout"):
        Layout("other").within(ctrl)


@pytest.mark.parametrize("call, message", [
    (lambda lay: lay.block("n", 1), "already has a block 'n'"),
    (lambda lay: lay.block("w", 0), "width 0"),
    (lambda lay: lay.block("f", 1, fields=("a", "b")), "hold its 2 fields"),
    (lambda lay: lay.block("r", 2, count=2, fields=("a", "b")), "repeated block"),
    (lambda lay: lay.block("d", fields=("a", "a")), "duplicate field"),
])
def test_bad_blocks_are_named(call, message):
    lay = Layout("plant")
    lay.field("n")
    with pytest.raises(LayoutError, match=message):
        call(lay)


def test_fill_and_fields_name_what_is_wrong():
    b = Layout("x").block("rope", fields=("k", "d"))
    with pytest.raises(LayoutError, match="no field 'z'"):
        b["z"]
    with pytest.raises(LayoutError, match=r"missing for \['d'\].*unknown fields \['q'\]"):
        b.fill(np.zeros(2), {"k": 1.0, "q": 2.0})
    with pytest.raises(LayoutError, match="record 1 outside 0..0"):
        b.record(1)


def test_columns_are_the_running_sum_of_widths():
    assert columns({"a": 3, "b": 0, "c": 2, "d": 1}) == {"a": 0, "b": 3, "c": 3, "d": 5}
    with pytest.raises(LayoutError, match="'b' has a negative width"):
        columns({"a": 1, "b": -1})


def test_describe_lists_every_block_with_its_offset():
    lay = Layout("plant")
    lay.field("n", "count")
    ctrl = lay.block("controller", 4)
    lay.within(ctrl, "flags").field("on", "drive")
    walk = lay.extend("walk")
    walk.block("state", 7, doc="controller state")
    text = walk.describe()
    assert text.splitlines()[0] == "plant + walk: 12 floats"
    rows = {line.split()[2]: line.split()[:2] for line in text.splitlines()[2:]
            if not line.strip().startswith("--")}
    assert rows == {"n": ["0", "1"], "controller": ["1", "4"], "on": ["1", "1"],
                    "state": ["5", "7"]}
