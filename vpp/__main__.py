"""``python -m vpp``: the ``vpp`` command (same as ``python -m vpp.cli``)."""

from vpp.cli import run

run()
