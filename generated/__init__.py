"""Machine-written equations (python -m mbs.generate). Do not edit."""
