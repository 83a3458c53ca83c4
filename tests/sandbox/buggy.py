"""A trusted factory whose solve finisher has a bug (for the test that a finisher's bug is an
internal error, not the model's failure): the block domain's namespace, its solve replaced."""

from __future__ import annotations

from tripsmt.planner.domains.block import namespace as block_namespace


def namespace(args: dict):
    names, finishers = block_namespace(args)

    def solve(ns: dict, timeout: float = 60.0):
        table = {"status": "optimal"}
        return table["objective"]  # the bug: a key the finisher never set

    return names, {**finishers, "solve": solve}


def unfinishable(args: dict):
    """The block namespace whose solve finisher calls every program unusable (as if the
    reference code had left out a call)."""
    from tripsmt.planner.sandbox.policy import GeneratedCodeError

    names, finishers = block_namespace(args)

    def solve(ns: dict, timeout: float = 60.0):
        raise GeneratedCodeError("the program states no objective")

    return names, {**finishers, "solve": solve}
