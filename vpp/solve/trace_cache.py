"""A boat's trace for the compiled path, kept beside the libraries so that a warm run need not trace.

Tracing, lifting and keying one sail set's NLP takes 0.07-0.1 s (the YD-41's three: 0.25-0.35 s of a
2 s ``vpp polar``). What the compiled path keeps of a trace: the library key, the boat's parameter
vector, the outputs function (serialised, most of a record's 0.3-0.45 MB) and its names. They are
stored under a key over everything the trace reads (the boat, the sail set, the model options:
pickled) and everything the library key covers (model and solver sources, CasADi version, compiler
flags), in ``vpp_trace_<key>.npz``, written atomically; the newest :data:`MAX_RECORDS` are kept. A
record that is missing, unreadable or names a library that is not in the cache is a miss: the boat
is traced as before. Calm water only (the wave term is a function of its own precomputation, not a
number this key could cover).
"""

from __future__ import annotations

import io
import pickle
from dataclasses import dataclass

import casadi as ca
import numpy as np

from vpp.io.atomic import atomic_write_bytes

#: records kept (the newest; 0.3-0.45 MB each): a batch or an ORC run traces thousands of boats once
#: each, which would otherwise fill the cache folder (2.8 GB for the 2,966 ORC certificates)
MAX_RECORDS = 256


@dataclass
class Traced:
    """The parts of a trace the compiled path uses."""

    library_key: str
    outputs: ca.Function
    names: tuple[str, ...]
    n_g: int
    boat_parameters: np.ndarray


def trace_key(parts: tuple) -> str | None:
    """Key of a trace's inputs ``parts`` (with :func:`vpp.solve.compile.build_identity`, as the library
    key); None if they cannot be pickled."""
    from vpp.model_options import model_source_hash
    from vpp.solve import compile as cc

    try:
        content = pickle.dumps(parts, protocol=4)
    except (pickle.PicklingError, TypeError, AttributeError):
        return None
    return cc.identity_digest(content, model_source_hash())


def _path(key: str):
    from vpp.solve import compile as cc

    return cc.cache_dir() / f"vpp_trace_{key}.npz"


def load(key: str) -> Traced | None:
    """The stored trace under ``key``, or None (not stored, or unreadable)."""
    try:
        with np.load(_path(key), allow_pickle=False) as z:
            return Traced(str(z["library_key"]), ca.Function.deserialize(z["outputs"].tobytes().decode()),
                          tuple(str(n) for n in z["names"]), int(z["n_g"]), np.array(z["boat_parameters"]))
    except (OSError, KeyError, ValueError, RuntimeError):
        return None


def store(key: str, traced: Traced) -> None:
    """Store ``traced`` under ``key``, then drop the oldest records beyond :data:`MAX_RECORDS`; a cache
    that cannot be written only costs the next run a trace."""
    buf = io.BytesIO()
    np.savez(buf, library_key=traced.library_key, outputs=np.frombuffer(traced.outputs.serialize().encode(), np.uint8),
             names=np.array(traced.names), n_g=traced.n_g, boat_parameters=traced.boat_parameters)
    try:
        path = atomic_write_bytes(_path(key), buf.getvalue())
        records = sorted(path.parent.glob("vpp_trace_*.npz"), key=lambda f: f.stat().st_mtime_ns)
        for old in records[:-MAX_RECORDS]:
            old.unlink(missing_ok=True)
    except OSError:
        pass
