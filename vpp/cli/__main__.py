"""``python -m vpp.cli``."""

from vpp.cli import run

run()
