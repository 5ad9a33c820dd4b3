"""The project's own error for anything a user can get wrong in an input."""


class InputError(ValueError):
    """A bad input: one line naming the file, the field, the value and what is allowed.

    ``str(err)`` is the one line the command line prints (exit code 2, no traceback).
    """

    def __init__(self, message: str, *, field: str | None = None, source: str | None = None):
        self.field = field
        self.source = source
        prefix = f"{source}: " if source else ""
        super().__init__(one_line(prefix + message))


#: longest error line printed [characters]; a longer one is cut in the middle
MAX_LINE = 400


def one_line(text: str, limit: int = MAX_LINE) -> str:
    """``text`` as one printable line: control characters escaped, at most ``limit`` characters
    (the middle replaced by ``...``) so a pasted megabyte never becomes a megabyte of error."""
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in str(text))
    if len(text) > limit:
        half = (limit - 5) // 2
        text = f"{text[:half]} ... {text[-half:]}"
    return text


#: largest user input file read [bytes] (a boat file is ~4 kB, a certificate array of 300 boats ~1 MB)
MAX_INPUT_BYTES = 1_000_000


def read_input_file(path, what: str, limit: int = MAX_INPUT_BYTES) -> tuple[bytes, str]:
    """Read a user's input file as (raw bytes, UTF-8 text); every failure is one InputError line.

    ``what`` names the kind of file in the message ("boat file", "certificate file"). At most
    ``limit`` bytes are read from any kind of file (a regular file, ``/dev/zero``, a FIFO, a
    terminal): one byte more is refused, so an endless stream never fills the memory.
    """
    from pathlib import Path

    p = Path(path)
    try:
        with open(p, "rb") as fh:
            raw = fh.read(limit + 1)
    except FileNotFoundError:
        raise InputError(f"file not found: {p}", source=str(p)) from None
    except IsADirectoryError:
        raise InputError(f"is a directory, not a {what}: {p}", source=str(p)) from None
    except OSError as e:
        raise InputError(f"cannot read {p}: {e.strerror or e}", source=str(p)) from None
    if len(raw) > limit:
        raise InputError(f"the {what} is larger than {limit:,} bytes, the limit of input files", source=str(p))
    try:
        return raw, raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"not UTF-8 text (byte {e.start})", source=str(p)) from None
