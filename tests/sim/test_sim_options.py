"""simulate's options as one SimOptions, the Status enum, and the chunked compiled loop:
the same run whether the options come as keywords or as a SimOptions, and whatever the
chunk size (the first chunk starts the run, the last one records the final state)."""
import numpy as np
import pytest

from mbs.data import MbsData
from mbs.dirdyn import SimOptions, Stepper, simulate
from mbs.loop import Status
from mbs.model import ModelError

import sim_models as sm


def _run(eq, **kw):
    d = MbsData(eq)
    d.q[:] = [0.3, -0.2]
    return simulate(d, sm.hooks(sm.user(K=2.0, D=0.1), controller_period=0.01, n_ux=1), **kw)


def test_options_object_equals_keywords_and_chunks_do_not_matter(load):
    eq = load(sm.linked_pendulum())
    ref = _run(eq, t_end=0.5, dt=1e-3, save_every=7, integrator="euler")
    same = _run(eq, options=SimOptions(t_end=0.5, dt=1e-3, save_every=7, integrator="EULER"))
    chunked = _run(eq, t_end=0.5, dt=1e-3, save_every=7, integrator="euler", chunk_steps=3)
    for run in (same, chunked):
        np.testing.assert_array_equal(run.q, ref.q)
        np.testing.assert_array_equal(run.ux, ref.ux)
        np.testing.assert_array_equal(run.t, ref.t)
    assert len(ref.t) == 500 // 7 + 1 and ref.meta["integrator"] == "euler"
    # 500 steps: the final state (step 500) is not a record step, step 497 is the last row
    assert ref.t[-1] == pytest.approx(497e-3, abs=1e-12)


def test_final_state_recorded_when_on_a_record_step(load):
    eq = load(sm.linked_pendulum())
    run = _run(eq, t_end=0.5, dt=1e-3, save_every=5, chunk_steps=7)
    assert len(run.t) == 101 and run.t[-1] == pytest.approx(0.5, abs=1e-12)
    assert run.meta["stop_reason"] == Status.T_END.text


def test_options_are_checked_by_name():
    with pytest.raises(ModelError, match=r"dt=-1.0 must be a finite number > 0"):
        SimOptions(dt=-1.0).checked(0.0)
    with pytest.raises(ModelError, match=r"save_every=0 must be an integer >= 1"):
        SimOptions(save_every=0).checked(0.0)
    assert SimOptions(integrator="dop853").checked(0.0).integrator == "DOP853"


def test_stepper_status_is_a_status(load):
    eq = load(sm.linked_pendulum())
    d = MbsData(eq)
    d.q[:] = [0.3, 0.0]
    st = Stepper(d, sm.hooks(sm.user(STOP=0.25, STOP_ON=1.0)), dt=1e-3)
    for _ in range(2000):
        if st.advance(1):
            break
    assert st.status is Status.STOP and Status.STOP.text == "stop condition"
    assert not Status.STOP.failed and Status.SINGULAR_MASS.failed
