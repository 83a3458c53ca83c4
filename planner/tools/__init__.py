"""Tools over the database that are not part of the encoder.

* :mod:`tripsmt.planner.tools.choose` - Bool-per-option encoding helpers the encoder sections use;
* :mod:`tripsmt.planner.tools.info` - ReAct-style information tools of the repair loop
  (``FlightCheck``, ``DrivingCheck``, …).

The API that generated and reference section code calls is :mod:`tripsmt.planner.travel.api`.
"""

from tripsmt.planner.errors import TripsmtError


class ToolError(TripsmtError, ValueError):
    """A tool was called with something it cannot use (unknown city or key, bad argument)."""

    exit_code = 2


from tripsmt.planner.tools.choose import Options, at_most, cost_sum, count, exactly  # noqa: E402
from tripsmt.planner.tools.info import (  # noqa: E402
    INFO_TOOLS,
    InfoResult,
    InfoTool,
    call_info_tool,
    describe_tools,
    tools_for_kind,
)

__all__ = [
    "INFO_TOOLS",
    "InfoResult",
    "InfoTool",
    "Options",
    "ToolError",
    "at_most",
    "call_info_tool",
    "cost_sum",
    "count",
    "describe_tools",
    "docs_markdown",
    "exactly",
    "tools_for_kind",
]


def docs_markdown() -> str:
    """docs/tools.md: the reference of the repair loop's information tools, from their docstrings."""
    from tripsmt.planner.tools import info as _info

    head = (
        "# Tool API reference\n\n"
        "Generated from the docstrings of `planner/tools/info.py` by "
        "`tripsmt.planner.tools.docs_markdown()`; a test checks it is current. Regenerate with\n"
        "`.venv/bin/python -c \"import tripsmt.planner.tools as t; open('docs/tools.md','w').write(t.docs_markdown())\"`.\n\n"
        "The section API that planning code calls is documented in `docs/codegen.md`.\n\n"
    )
    return head + _info.reference_markdown()
