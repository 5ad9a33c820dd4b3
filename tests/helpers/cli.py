"""Running the command line in-process and reading its one-line errors."""

from __future__ import annotations

from click.testing import CliRunner

from vpp.cli import main


def run(*args):
    """``vpp ARGS`` through click's runner (arguments converted to text)."""
    return CliRunner().invoke(main, [str(a) for a in args])


def one_line(r) -> str:
    """The one ``error:`` line of a refused command (exit 2, no traceback)."""
    assert r.exit_code == 2, r.output
    assert r.exception is None or isinstance(r.exception, SystemExit), repr(r.exception)
    errors = [ln for ln in r.output.splitlines() if ln.startswith("error:")]
    assert len(errors) == 1 and "Traceback" not in r.output, r.output
    return errors[0]
