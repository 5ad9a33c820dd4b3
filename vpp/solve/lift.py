"""The numbers a traced NLP graph holds, lifted out into a parameter vector.

The equilibrium is traced from a :class:`vpp.boat.Boat` of plain floats, so the boat's particulars
(and everything computed from them in numpy: regression curves, spline coefficients, scales) end up
in the SX graph as constants. Two boats of the same *structure* (the same sail sets and coefficient
tables, the same model options, the same table grids) therefore give graphs that differ only in the
values of those constants. :func:`lift_constants` rebuilds a graph with every such constant replaced
by an entry of an extra parameter vector ``k`` and returns the values of ``k``: the lifted graph is
the same for every boat of one structure, so one compiled library (keyed by the lifted graph's C
source, :mod:`vpp.solve.compile`) serves them all, and the boat is passed at solve time.

The spline tables that depend on the boat (:mod:`vpp.hydro._spline`) are traced, for this purpose,
as calls of a B-spline with its coefficients as an argument, so that their coefficients are graph
constants too and are lifted with the rest; the knots stay in the graph (they follow the tables'
grids, which are fixed for a regression and the boat's own for the GZ table).

Not lifted, so that the rebuilt graph is the traced one operation for operation: 0, 1 and -1 (SX
simplifies products and sums with them as it traces, so they shape the graph), non-finite values,
and the exponents of ``x**c`` (``OP_CONSTPOW``, whose derivative treats ``c`` as fixed). A boat
whose particular happens to equal one of those simply has a graph of its own.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

_KEPT = (0.0, 1.0, -1.0)


def _keep(value: float) -> bool:
    return not math.isfinite(value) or value in _KEPT


def lift_constants(f: ca.Function, n_p: int) -> tuple[ca.Function, np.ndarray]:
    """``f(x, p)`` (SX, two inputs, ``p`` of length ``n_p``) rebuilt as ``f(x, [p; k])``, and ``k``.

    ``f(x, p)`` and the lifted function at ``[p; k]`` give the same values (the same operations on
    the same numbers). Each *use* of a constant gets its own entry of ``k``: SX shares one node
    between equal constants, so two numbers that happen to be equal for one boat and not for another
    would otherwise give the two boats different graphs. Raises ValueError for a graph that is not an
    SX function of two inputs."""
    if not f.is_a("SXFunction") or f.n_in() != 2 or f.nnz_in(1) != n_p:
        raise ValueError(f"{f.name()}: expected an SX function (x, p[{n_p}]); got {f}")
    ins = [ca.SX.sym("x", f.sparsity_in(0)), ca.SX.sym("p", n_p)]
    lifted: list[ca.SX] = []
    consts: list[float] = []
    number: dict[int, float] = {}  # work slot -> the constant it holds

    def read(slot: int) -> ca.SX:
        if slot not in number:
            return w[slot]
        if _keep(number[slot]):
            return ca.SX(number[slot])
        lifted.append(ca.SX.sym(f"k{len(lifted)}"))
        consts.append(number[slot])
        return lifted[-1]

    outs = [[ca.SX(0.0)] * f.nnz_out(i) for i in range(f.n_out())]
    w: dict[int, ca.SX] = {}
    calls = f.instructions_sx()
    for k in range(f.n_instructions()):
        op, i_in, i_out = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_CONST:
            number[i_out[0]] = f.instruction_constant(k)
            continue
        if op == ca.OP_OUTPUT:
            outs[i_out[0]][i_out[1]] = read(i_in[0])
            continue
        if op == ca.OP_INPUT:  # instruction_input is (input, nonzero) here, not work slots
            number.pop(i_out[0], None)
            w[i_out[0]] = ins[i_in[0]].nz[i_in[1]]
            continue
        if op == ca.OP_CONSTPOW:  # the exponent stays a number
            args = [read(i_in[0]), ca.SX(number[i_in[1]])]
        else:
            args = [read(i) for i in i_in]
        for slot in i_out:
            number.pop(slot, None)
        if op == ca.OP_CALL:
            _call(calls[k], args, i_out, w)
        elif len(args) == 1:
            w[i_out[0]] = ca.SX.unary(op, args[0])
        else:
            w[i_out[0]] = ca.SX.binary(op, *args)
    res = [ca.SX(f.sparsity_out(i), ca.vertcat(*outs[i])) if outs[i] else ca.SX(f.sparsity_out(i))
           for i in range(f.n_out())]
    g = ca.Function(f.name(), [ins[0], ca.vertcat(ins[1], *lifted)], res, f.name_in(), f.name_out())
    return g, np.asarray(consts, float)


def _call(node: ca.SX, args: list, i_out, w: dict) -> None:
    """Re-issue the function call behind instruction output ``node`` on the rebuilt arguments (one per
    input nonzero, in order)."""
    fn = node.dep(0).which_function() if node.is_output() else node.which_function()
    inputs, pos = [], 0
    for j in range(fn.n_in()):
        n = fn.nnz_in(j)
        inputs.append(ca.SX(fn.sparsity_in(j), ca.vertcat(*args[pos:pos + n])) if n else ca.SX(fn.sparsity_in(j)))
        pos += n
    res = fn.call(inputs)
    flat = [e for r in res for e in ca.vertsplit(r.nz[:], 1)] if res else []
    for slot, e in zip(i_out, flat):
        if slot >= 0:
            w[slot] = e
