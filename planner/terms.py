"""Z3 terms built through its C API: the same terms as ``z3.Or``, ``z3.PbEq`` …, without the
Python layer's per-argument checks.

``z3.Or`` over 2,000 Bools takes about 50 ms in the Python bindings (each argument is coerced,
sorted and checked one by one) and 0.5 ms through ``Z3_mk_or``; the encoder builds hundreds of
such terms over a trip's options (a leg's thousands of drives, the meals each may place), so
this is where encoding time goes. Arguments must already be Z3 Boolean terms of one context
(every caller's are: the encoder's own variables); weights and bounds must fit a C int.
"""

from __future__ import annotations

import ctypes
from collections.abc import Sequence

import z3


def _array(bools: Sequence[z3.BoolRef]):
    return (z3.Ast * len(bools))(*[b.as_ast() for b in bools])


def _ctx(bools: Sequence[z3.BoolRef]) -> z3.Context:
    return bools[0].ctx if bools else z3.main_ctx()


def or_(bools: Sequence[z3.BoolRef]) -> z3.BoolRef:
    """``Or(bools)``; False for none."""
    bools = list(bools)
    if not bools:
        return z3.BoolVal(False)
    if len(bools) == 1:
        return bools[0]
    ctx = _ctx(bools)
    return z3.BoolRef(z3.Z3_mk_or(ctx.ref(), len(bools), _array(bools)), ctx)


def and_(bools: Sequence[z3.BoolRef]) -> z3.BoolRef:
    """``And(bools)``; True for none."""
    bools = list(bools)
    if not bools:
        return z3.BoolVal(True)
    if len(bools) == 1:
        return bools[0]
    ctx = _ctx(bools)
    return z3.BoolRef(z3.Z3_mk_and(ctx.ref(), len(bools), _array(bools)), ctx)


def boolean(name: str, ctx: z3.Context | None = None) -> z3.BoolRef:
    """``z3.Bool(name)``."""
    ctx = ctx or z3.main_ctx()
    ref = ctx.ref()
    return z3.BoolRef(z3.Z3_mk_const(ref, z3.Z3_mk_string_symbol(ref, name), z3.Z3_mk_bool_sort(ref)), ctx)


def assert_all(solver: z3.Solver, bools: Sequence[z3.BoolRef]) -> None:
    """``solver.add(*bools)`` for Boolean terms."""
    ctx, s = solver.ctx.ref(), solver.solver
    for b in bools:
        z3.Z3_solver_assert(ctx, s, b.as_ast())


def implies(a: z3.BoolRef, b: z3.BoolRef) -> z3.BoolRef:
    ctx = a.ctx
    return z3.BoolRef(z3.Z3_mk_implies(ctx.ref(), a.as_ast(), b.as_ast()), ctx)


def _pb(make, pairs: Sequence[tuple[z3.BoolRef, int]], k: int) -> z3.BoolRef:
    pairs = list(pairs)
    ctx = _ctx([b for b, _ in pairs])
    coeffs = (ctypes.c_int * len(pairs))(*[int(c) for _, c in pairs])
    return z3.BoolRef(make(ctx.ref(), len(pairs), _array([b for b, _ in pairs]), coeffs, int(k)), ctx)


def pb_eq(pairs: Sequence[tuple[z3.BoolRef, int]], k: int) -> z3.BoolRef:
    """``PbEq(pairs, k)``: the weights of the true Bools sum to exactly k."""
    return _pb(z3.Z3_mk_pbeq, pairs, k)


def pb_le(pairs: Sequence[tuple[z3.BoolRef, int]], k: int) -> z3.BoolRef:
    """``PbLe(pairs, k)``: the weights of the true Bools sum to at most k."""
    return _pb(z3.Z3_mk_pble, pairs, k)


def at_most(bools: Sequence[z3.BoolRef], k: int) -> z3.BoolRef:
    """``AtMost(*bools, k)``."""
    bools = list(bools)
    ctx = _ctx(bools)
    return z3.BoolRef(z3.Z3_mk_atmost(ctx.ref(), len(bools), _array(bools), int(k)), ctx)


_TRUTH: dict[int, tuple[z3.ModelRef, dict[int, bool]]] = {}


def truth_of(model: z3.ModelRef):
    """``truth(b)``: whether the Bool term ``b`` is true in ``model`` (completed), each term read
    once per model through Z3's C API (``model.eval`` through the Python layer is the slow part
    of measuring plans: thousands of pairs, several measures)."""
    key = id(model)
    if key not in _TRUTH or _TRUTH[key][0] is not model:
        _TRUTH.clear()  # one model at a time is all a search reads
        _TRUTH[key] = (model, {})
    seen = _TRUTH[key][1]
    ctx, m = model.ctx.ref(), model.model
    out = (z3.Ast * 1)()

    def truth(b) -> bool:
        k = id(b)
        if k not in seen:
            if not z3.Z3_model_eval(ctx, m, b.as_ast(), True, out):
                raise z3.Z3Exception("failed to evaluate a plan's term")
            seen[k] = z3.Z3_get_bool_value(ctx, out[0]) == z3.Z3_L_TRUE
        return seen[k]

    return truth
