"""Robot runtime: the Hill-Geyer controller at a fixed rate behind a robot interface.

The report's controller runs on the CoMan with only its interface changed
(``user_compute_output`` -> ``CoMan_compute``, report s.6.3 and appendix A); HG_main and
everything below it are the same code. Here that interface is :mod:`.loop` (the fixed-rate
loop with its safety and start sequence), behind :class:`.robot_io.RobotIO` (UDP
implementation, wire format in :mod:`.protocol`), logging a run folder in the
simulations' format (:mod:`.runlog`). Command line: ``python -m controller.runtime --help``.

It imports ``controller`` only (never ``mbs`` or ``coman_model``; a test checks that).
"""
from .loop import Runtime, RuntimeConfig, PHASE_NAMES
from .robot_io import RobotIO, UdpRobotIO, parse_address
from .runlog import RunLog

__all__ = ["Runtime", "RuntimeConfig", "PHASE_NAMES", "RobotIO", "UdpRobotIO", "parse_address",
           "RunLog"]
