"""The interior-point solver compiled into each NLP library (:file:`ipm.c`), called through ctypes.

IPOPT costs about 0.9 ms per call on this NLP before its first iteration (object set-up, option
look-ups, MUMPS), several times what the iterations cost (``benchmarks/README.md``). :file:`ipm.c`
follows IPOPT's algorithm on dense 11 x 6 matrices (the same barrier problem, barrier update, inertia
correction, filter line search and tolerances; its header lists what it leaves out) and calls the
library's own generated functions, so one call costs microseconds plus the function evaluations. Where
it stops without a solution the caller runs IPOPT from the same start
(:func:`vpp.solve.equilibrium.solve_point`), except on a point's starts before the last, where the
next start is tried instead (:func:`vpp.solve.row.solve_with_retries`): IPOPT from the same start
converged once in 227 tries on 30 ORC boats there. Its omissions cost time, and where every start of
a point fails, its status comes from IPOPT as before.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np

#: ipm.c's status codes, named as IPOPT's return statuses where they mean the same
STATUS = {0: "Solve_Succeeded", 1: "Solved_To_Acceptable_Level", -1: "Maximum_Iterations_Exceeded",
          -2: "Search_Direction_Becomes_Too_Small", -3: "Invalid_Problem_Definition"}


@dataclass
class IpmResult:
    """One call: IPOPT-style status, success flag, scaled x and multipliers, iterations."""

    status: str
    success: bool
    x: np.ndarray
    lam_x: np.ndarray
    lam_g: np.ndarray
    iterations: int


class CompiledIpm:
    """``vpp_ipm_solve`` of the shared library at ``path`` for ``nx`` variables and ``ng`` residuals."""

    def __init__(self, path: str, nx: int, ng: int):
        fn = ctypes.CDLL(path).vpp_ipm_solve  # AttributeError: a library without the solver
        fn.restype = ctypes.c_int
        fn.argtypes = [ctypes.c_void_p] * 6 + [ctypes.c_int] * 2 + [ctypes.c_void_p] * 4
        self._fn, self.nx, self.ng = fn, nx, ng

    def __call__(self, x0, p, lbx, ubx, lam_x0=None, lam_g0=None, *, max_iter: int = 300) -> IpmResult:
        """Solve the scaled NLP from ``x0``; warm (IPOPT's warm start) when both multipliers are given."""
        warm = lam_x0 is not None and lam_g0 is not None
        ins = [np.ascontiguousarray(a, dtype=float) for a in
               (x0, p, lbx, ubx, lam_x0 if warm else np.zeros(self.nx), lam_g0 if warm else np.zeros(self.ng))]
        x, lam_x, lam_g, it = np.empty(self.nx), np.empty(self.nx), np.empty(self.ng), ctypes.c_int(0)
        code = self._fn(*(a.ctypes.data for a in ins), int(warm), int(max_iter), x.ctypes.data, lam_x.ctypes.data,
                        lam_g.ctypes.data, ctypes.addressof(it))
        return IpmResult(STATUS.get(code, f"ipm status {code}"), code in (0, 1), x, lam_x, lam_g, it.value)
