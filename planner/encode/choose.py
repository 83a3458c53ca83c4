"""Higher-level encoding calls: one Boolean per candidate option.

The paper's generated code picks options by an integer index into a price array inside
``Optimize``; every lookup then becomes a chain of ``If``s over symbolic indices, which is a
large part of why it needs 38 s per query. These helpers encode the same choices the way SAT
and pseudo-Boolean reasoning like it:

* :class:`Options` - one ``Bool`` per candidate, with ``exactly`` / ``at_most`` counts as
  pseudo-Boolean constraints and integer ``cost`` terms;
* :func:`cost_sum` - an integer cost term from (Bool, int) pairs.

The encoder's sections (``tripsmt.planner.encode``) build their choices with these.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Generic, TypeVar

import z3

from tripsmt.planner import terms

T = TypeVar("T")


class Options(Generic[T]):
    """Candidates for one choice, each with its own ``Bool``.

    ``Options("acc[Rockford]", accommodations)`` creates ``acc[Rockford]#0``, ``#1``, …
    ``opts.var(item)`` is the Bool of ``item``; ``opts.chosen(model)`` lists the chosen items.

    >>> o = Options("x", ["a", "b"])
    >>> s = z3.Solver(); s.add(o.exactly(1)); s.add(z3.Not(o.var("a"))); s.check()
    sat
    >>> o.chosen(s.model())
    ['b']
    """

    def __init__(self, name: str, items: Iterable[T], key: Callable[[T], object] = id):
        self.name = name
        self.items: list[T] = list(items)
        self.vars: list[z3.BoolRef] = [z3.Bool(f"{name}#{i}") for i in range(len(self.items))]
        self._index = {key(it): i for i, it in enumerate(self.items)}
        self._key = key

    def __len__(self) -> int:
        return len(self.items)

    def __iter__(self):
        return iter(zip(self.items, self.vars))

    def var(self, item: T) -> z3.BoolRef:
        return self.vars[self._index[self._key(item)]]

    def where(self, pred: Callable[[T], bool]) -> list[z3.BoolRef]:
        """The Bools of the items for which ``pred`` holds."""
        return [v for it, v in zip(self.items, self.vars) if pred(it)]

    def any(self, pred: Callable[[T], bool] | None = None) -> z3.BoolRef:
        """True iff some chosen item satisfies ``pred`` (every item when ``pred`` is None)."""
        return terms.or_(self.vars if pred is None else self.where(pred))

    def exactly(self, n: int | z3.ArithRef) -> z3.BoolRef:
        """Exactly ``n`` chosen (``n`` may be an Int term)."""
        if isinstance(n, int):
            return exactly(self.vars, n)
        return self.count() == n

    def at_most(self, n: int) -> z3.BoolRef:
        return at_most(self.vars, n)

    def count(self) -> z3.ArithRef:
        return count(self.vars)

    def cost(self, price: Callable[[T], int]) -> z3.ArithRef:
        """Integer cost of the chosen items: Σ price(item) over chosen items."""
        return cost_sum((v, int(price(it))) for it, v in zip(self.items, self.vars))

    def prefer_in_order(self, cls: Callable[[T], object] = lambda it: None) -> list[z3.BoolRef]:
        """Dominance constraints: within each class (``cls``), an item may be chosen only if every
        earlier item of its class is. Sound when items of a class are interchangeable and the
        earlier ones are never worse (e.g. sorted cheapest first); it leaves the solver one
        choice per class - how many - instead of which subset."""
        last: dict[object, z3.BoolRef] = {}
        out = []
        for it, v in zip(self.items, self.vars):
            key = cls(it)
            if key in last:
                out.append(z3.Implies(v, last[key]))
            last[key] = v
        return out

    def chosen(self, model: z3.ModelRef) -> list[T]:
        return [it for it, v in zip(self.items, self.vars) if z3.is_true(model.eval(v, model_completion=True))]


def exactly(bools: Sequence[z3.BoolRef], n: int) -> z3.BoolRef:
    """Pseudo-Boolean "exactly n of these" (False when fewer than n exist)."""
    if len(bools) < n:
        return z3.BoolVal(False)
    if n == 0:
        return terms.and_([z3.Not(b) for b in bools])
    return terms.pb_eq([(b, 1) for b in bools], n)


def at_most(bools: Sequence[z3.BoolRef], n: int) -> z3.BoolRef:
    if len(bools) <= n:
        return z3.BoolVal(True)
    return terms.at_most(bools, n)


def count(bools: Sequence[z3.BoolRef]) -> z3.ArithRef:
    """Number of true Bools as an Int term."""
    return z3.Sum([z3.If(b, 1, 0) for b in bools]) if bools else z3.IntVal(0)


def cost_sum(pairs: Iterable[tuple[z3.BoolRef, int]]) -> z3.ArithRef:
    """Σ cost over the true Bools, as an Int term (zero costs are dropped)."""
    parts = [z3.If(b, z3.IntVal(c), 0) for b, c in pairs if c]
    return z3.Sum(parts) if parts else z3.IntVal(0)
