"""The equilibrium NLP compiled to C: CasADi code generation, the system C compiler, an on-disk cache.

CasADi evaluates an SX graph in a virtual machine. The same graph written out as C
(:func:`generate_c`: the objective, residuals, their gradient, Jacobian and the
Lagrangian Hessian) and compiled runs IPOPT's function evaluations about twice as fast (measured on
the YD-41 at -O1: 0.43 against 1.0 ms per IPOPT iteration, identical iterates); -O2 takes the
compiled interior-point solver's peer-grid solve from 0.64-0.74 to 0.56-0.57 s (interleaved runs,
``benchmarks/README.md``) for gcc times within the noise of -O1's. Compiling one sail set's NLP
costs 10-20 s of gcc time, many times what one polar's solves save, so a library is
built only on request (:func:`compile_policy` ``"always"``, ``vpp polar --compile``) and then used by
every later run that builds the same graph (policy ``"auto"``, the default). ``"never"`` keeps the
SX virtual machine.

The compiled NLP is the *lifted* one (:mod:`vpp.solve.lift`): the boat's numbers are parameters, so a
library serves every boat of one structure (the same sail set kinds and coefficient sets, model
options and table grids), e.g. every variant of a batch, which then compiles once per installation.

Each library also holds :file:`ipm.c`, a small dense interior-point solver that calls the generated
functions directly (:mod:`vpp.solve.ipm`), so that a solve need not pay IPOPT's fixed cost per call.

The cache (``$VPP_CACHE_DIR``, default ``~/.cache/vpp``) holds one shared library per structure, named by
the SHA-256 of the lifted NLP function's generated C source, the model-source hash
(:func:`vpp.model_options.model_source_hash`, which covers the solver's source), the CasADi version and
the compiler flags. A library is
written to a temporary name and renamed, so a concurrent or interrupted build never leaves a half
library under the cache name. Without a C compiler (``$CC``, ``gcc`` or ``cc`` on the PATH) the SX
virtual machine is used.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import re
import shutil
import subprocess
import tempfile
import warnings
from pathlib import Path

import casadi as ca

from vpp.errors import InputError

POLICIES = ("auto", "always", "never")  #: use cached libraries / also build missing ones / SX only
CFLAGS = ("-O2", "-fPIC", "-shared", "-Wl,-Bsymbolic")  # -Bsymbolic: ipm.c calls its own library's functions
#: how the C is written (:func:`generate_c`), part of a library's identity as the flags are
GENERATION = "cse, 1-d splines"
IPM_SOURCE = Path(__file__).with_name("ipm.c")  #: the interior-point solver compiled into every library
BOOR_SOURCE = Path(__file__).with_name("boor.c")  #: one-dimensional B-splines, bitwise CasADi's (:func:`generate_c`)
#: a generated call of CasADi's n-dimensional B-spline evaluation with one dimension (its second argument)
_BOOR_CALL = re.compile(r"CASADI_PREFIX\(nd_boor_eval\)\((?=[^,;]*,1,)")
_BOOR_PROTOTYPE = ("void vpp_boor_eval_1d(double*, long long int, const double*, const long long int*, "
                   "const long long int*, const long long int*, const double*, long long int, const double*, "
                   "const long long int*, long long int*, double*);\n")
_policy: str | None = None  # set by compile_policy(); None: $VPP_COMPILE, else "auto"


def policy() -> str:
    """The compile policy in force: :func:`compile_policy`'s, else ``$VPP_COMPILE``, else ``"auto"``."""
    p = _policy or os.environ.get("VPP_COMPILE", "auto")
    if p not in POLICIES:
        raise InputError(f"VPP_COMPILE = {p!r}: must be one of {', '.join(POLICIES)}")
    return p


@contextlib.contextmanager
def compile_policy(p: str | None):
    """Use policy ``p`` (one of :data:`POLICIES`; None: leave as it is) inside the ``with`` block; the
    policy in force is checked on entry (a bad ``$VPP_COMPILE`` fails before any solving)."""
    global _policy
    if p is not None and p not in POLICIES:
        raise InputError(f"compile policy = {p!r}: must be one of {', '.join(POLICIES)}")
    policy()
    old, _policy = _policy, p or _policy
    try:
        yield
    finally:
        _policy = old


def compiler() -> str | None:
    """The C compiler: ``$CC`` if set and found, else ``gcc``, else ``cc``; None when there is none."""
    for name in (os.environ.get("CC"), "gcc", "cc"):
        if name and (path := shutil.which(name)):
            return path
    return None


def cache_dir() -> Path:
    """Folder of the compiled libraries: ``$VPP_CACHE_DIR``, else ``~/.cache/vpp``."""
    return Path(os.environ.get("VPP_CACHE_DIR") or Path.home() / ".cache" / "vpp")


def library_key(nlp: ca.Function, model_hash: str) -> str:
    """Cache key of an NLP function ``(x, p) -> (f, g)``: SHA-256 over its generated C source, the
    model-source hash, the CasADi version and :data:`CFLAGS` (first 24 hex digits).

    The C source, not ``Function.serialize()``: a serialised graph embeds the interpolants it calls
    together with whatever derivatives of them the process has built so far, so the same NLP serialises
    differently before and after another sail set's solver was built."""
    gen = ca.CodeGenerator("vpp_nlp_key")
    gen.add(nlp)
    return identity_digest(gen.dump().encode(), model_hash)


def build_identity(model_hash: str) -> tuple[str, ...]:
    """What decides a library besides its graph: the model-source hash (which covers :data:`IPM_SOURCE`,
    a ``.c`` under ``vpp/solve``), the CasADi version, :data:`CFLAGS` and :data:`GENERATION`."""
    return model_hash, ca.__version__, " ".join(CFLAGS), GENERATION


def identity_digest(content: bytes, model_hash: str) -> str:
    """24 hex digits of SHA-256 over ``content`` and the :func:`build_identity`: the name of a cached
    library, trace record or remembered key, which a change of any of those makes a different file."""
    h = hashlib.sha256(content)
    for part in build_identity(model_hash):
        h.update(b"\0" + part.encode())
    return h.hexdigest()[:24]


def _key_path(fingerprint: str) -> Path:
    return cache_dir() / f"vpp_key_{identity_digest(fingerprint.encode(), _model_hash())}.txt"


def _model_hash() -> str:
    from vpp.model_options import model_source_hash

    return model_source_hash()


def remembered_key(fingerprint: str) -> str | None:
    """The library key remembered for a lifted-graph fingerprint (:func:`vpp.solve.lift.lifted_structure`)
    under the present build identity, or None. Lifting and keying a graph costs three times what
    fingerprinting it does, so each structure is lifted once per installation."""
    try:
        key = _key_path(fingerprint).read_text().strip()
    except OSError:
        return None
    return key if len(key) == 24 and all(c in "0123456789abcdef" for c in key) else None


def remember_key(fingerprint: str, key: str) -> None:
    """Remember ``key`` as the library key of ``fingerprint`` (atomically; a cache folder that cannot be
    written only costs the next run a lift)."""
    from vpp.io.atomic import atomic_write_text

    try:
        cache_dir().mkdir(parents=True, exist_ok=True)
        atomic_write_text(_key_path(fingerprint), key)
    except OSError:
        pass


def any_cached() -> bool:
    """Whether the cache holds any library (if not, the policy ``auto`` need not compute a key)."""
    folder = cache_dir()
    return folder.is_dir() and any(folder.glob("vpp_nlp_*.so"))


def cached_library(key: str) -> Path | None:
    """The cached library for ``key``, or None when it has not been built."""
    path = cache_dir() / f"vpp_nlp_{key}.so"
    return path if path.is_file() else None


#: the functions of an IPOPT solver's NLP that a library holds (what ``generate_dependencies`` writes; IPOPT
#: finds them by name when it loads the library, and :file:`ipm.c` calls them)
LIBRARY_FUNCTIONS = ("nlp", "nlp_f", "nlp_g", "nlp_grad", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l")


def generate_c(solver: ca.Function, filename: str) -> None:
    """Write ``solver``'s NLP functions (:data:`LIBRARY_FUNCTIONS`) as C into ``filename`` (in the working
    directory), each SX function with its common subexpressions eliminated first (``cse``).

    ``generate_dependencies`` writes the same functions as the derivatives came out of the algorithmic
    differentiation, with repeated subexpressions; eliminating them takes the YD-41 upwind NLP's
    Lagrangian Hessian from 20,602 to 18,532 instructions and its Jacobian from 8,473 to 6,920. The
    values are the same (the eliminated nodes compute the same operations on the same numbers), so
    are the iterates (``tests/solve/test_compile.py``).

    Each one-dimensional B-spline call is then pointed at :file:`boor.c`'s ``vpp_boor_eval_1d``: CasADi's
    general n-dimensional evaluation was half of the instructions the libraries executed, and the
    one-dimensional one performs the same operations in the same order (bitwise the same values)."""
    gen = ca.CodeGenerator(filename)
    for name in LIBRARY_FUNCTIONS:
        f = solver.oracle() if name == "nlp" else solver.get_function(name)
        if f.is_a("SXFunction"):
            ins = f.sx_in()
            f = ca.Function(name, ins, f.call(ins), f.name_in(), f.name_out(), {"cse": True})
        gen.add(f)
    gen.generate()
    path = Path(filename)
    path.write_text(one_dimensional_splines(path.read_text()))


def one_dimensional_splines(source: str) -> str:
    """``source`` (generated C) with each call of ``nd_boor_eval`` on one dimension made a call of
    :file:`boor.c`'s ``vpp_boor_eval_1d`` (same arguments), and that function declared."""
    rewritten, n = _BOOR_CALL.subn("vpp_boor_eval_1d(", source)
    return _BOOR_PROTOTYPE + rewritten if n else source


def build_library(solver: ca.Function, key: str) -> Path | None:
    """Generate the C of ``solver``'s NLP functions, compile it and store it under ``key``; the path,
    or None (the caller then solves on SX) when there is no compiler, the cache folder cannot be
    written or the compiler fails; the last two with a warning that says why."""
    cc = compiler()
    if cc is None:
        return None
    folder = cache_dir()
    final = folder / f"vpp_nlp_{key}.so"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=folder, prefix=".build-") as tmp:
            src = Path(tmp) / f"vpp_nlp_{key}.c"
            cwd = os.getcwd()
            os.chdir(tmp)  # the code generator writes into the working directory
            try:
                generate_c(solver, src.name)
            finally:
                os.chdir(cwd)
            lib = Path(tmp) / final.name
            r = subprocess.run([cc, *CFLAGS, str(src), str(IPM_SOURCE), str(BOOR_SOURCE), "-o", str(lib), "-lm"],
                               capture_output=True, text=True)
            if r.returncode != 0:
                why = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
                warnings.warn(f"{cc} could not compile the NLP ({why}); using CasADi's SX virtual machine",
                              RuntimeWarning, stacklevel=3)
                return None
            os.replace(lib, final)
    except OSError as e:
        warnings.warn(f"{folder}: cannot store the compiled NLP there ({e.strerror or e}); set VPP_CACHE_DIR to a "
                      "writable folder. Using CasADi's SX virtual machine", RuntimeWarning, stacklevel=3)
        return None
    return final
