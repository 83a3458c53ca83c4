"""The tool API that generated (and fallback) planning code calls, and the repair loop's info tools.

* :mod:`tripsmt.planner.tools.paper` - the paper's step->code API (``CitySearch``, ``FlightSearch``, ...,
  ``get_city_list``); :func:`toolbox` gives the namespace generated code runs in.
* :mod:`tripsmt.planner.tools.info` - ReAct-style information tools of the repair loop (``FlightCheck``, ...).
"""

from tripsmt.planner.tools.info import INFO_TOOLS, InfoResult, InfoTool, call_info_tool, describe_tools, tools_for_kind
from tripsmt.planner.tools.paper import (
    NO_ARRIVAL,
    NONE,
    ORIGIN,
    AccommodationSearch,
    AttractionSearch,
    CitySearch,
    DistanceSearch,
    DrivingInfo,
    FlightInfo,
    FlightSearch,
    PlaceInfo,
    RestaurantSearch,
    TOOLBOX_NAMES,
    ToolError,
    Values,
    api_docs,
    convert_to_int,
    get_arrivals_list,
    get_city_list,
    toolbox,
)

__all__ = [
    "NO_ARRIVAL",
    "NONE",
    "ORIGIN",
    "AccommodationSearch",
    "AttractionSearch",
    "CitySearch",
    "DistanceSearch",
    "DrivingInfo",
    "FlightInfo",
    "FlightSearch",
    "PlaceInfo",
    "RestaurantSearch",
    "TOOLBOX_NAMES",
    "ToolError",
    "Values",
    "api_docs",
    "convert_to_int",
    "get_arrivals_list",
    "get_city_list",
    "toolbox",
    "INFO_TOOLS",
    "InfoResult",
    "InfoTool",
    "call_info_tool",
    "describe_tools",
    "docs_markdown",
    "tools_for_kind",
]

# ---------------------------------------------------------------------------------------------
# Higher-level encoding helpers (planner/tools/choose.py) - re-exported here by their author.
# Add the import and extend __all__ in this block; nothing above depends on it.
from tripsmt.planner.tools.choose import Options, at_most, cost_sum, count, exactly  # noqa: E402

__all__ += ["Options", "at_most", "cost_sum", "count", "exactly"]
# ---------------------------------------------------------------------------------------------


def docs_markdown() -> str:
    """docs/tools.md: the reference of every tool API, generated from the docstrings."""
    from tripsmt.planner.tools import info as _info
    from tripsmt.planner.tools import paper as _paper

    head = (
        "# Tool API reference\n\n"
        "Generated from the docstrings of `planner/tools/` by `tripsmt.planner.tools.docs_markdown()`; "
        "a test checks it is current. Regenerate with\n"
        "`.venv/bin/python -c \"import tripsmt.planner.tools as t; open('docs/tools.md','w').write(t.docs_markdown())\"`.\n\n"
    )
    return head + _paper.reference_markdown() + "\n" + _info.reference_markdown()
