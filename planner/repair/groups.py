"""The user's wishes that a repair may change, as data: one :class:`Wish` per group.

A *wish group* is what a person thinks of as one wish ("the budget", "non-stop flights only",
"a shared room"); the encoder tracks it under one or more labels (``room_type[Rockford]``,
``room_type[Chicago]`` … are all the room-type wish). The paper lets a repair change the budget,
the destination (keeping the number of cities), and the house-rule, room-type, transportation,
non-stop, airline and attraction-category wishes; cuisines stay as asked unless the person
changes them in their own words. Everything here is a table, read by the suggestion search, the
reply reader, the mimic users and the session.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

from tripsmt.planner.spec import TripSpec

BUDGET, DESTINATION = "budget", "destination"
HOUSE_RULE, ROOM_TYPE, TRANSPORTATION = "house_rule", "room_type", "transportation"
FLIGHT_RULE, AIRLINES, ATTRACTION_CATEGORY, CUISINE = "flight_rule", "airlines", "attraction_category", "cuisine"


@dataclass(frozen=True)
class Wish:
    """One wish group: its name, the labels it owns, how people call it."""

    name: str
    title: str  # "the budget", "the room type": fits "keep ___" / "change ___"
    labels: tuple[str, ...]  # exact labels or prefixes ending in "[" that belong to the group
    suggestible: bool  # may a suggestion change it (the paper's list)
    words: tuple[str, ...]  # what a person may call it (lower case; matched on word boundaries)

    def owns(self, label: str) -> bool:
        return any(label == p or (p.endswith("[") and label.startswith(p)) for p in self.labels)


WISHES: dict[str, Wish] = {
    w.name: w
    for w in (
        Wish(BUDGET, "the budget", ("budget",), True,
             ("budget", "money", "price", "cost", "spend", "spending", "dollars", "$")),
        Wish(DESTINATION, "the destination", (), True,
             ("destination cities", "destination city", "destination", "destinations", "city", "cities", "place", "places", "where", "state", "go to")),
        Wish(HOUSE_RULE, "the house rule", ("house_rule[",), True,
             ("house rule", "house rules", "parties", "party", "smoking", "smoke", "pets", "pet",
              "children", "kids", "visitors", "guests")),
        Wish(ROOM_TYPE, "the room type", ("room_type[",), True,
             ("room type", "room", "rooms", "house type", "house types", "accommodation type", "shared", "private",
              "entire", "apartment", "home")),
        Wish(TRANSPORTATION, "the transportation rule", ("transportation_rule",), True,
             ("transportation methods", "transportation method", "transportation", "transport", "flying", "fly", "flight", "flights", "plane", "driving", "drive",
              "self-driving", "car")),
        Wish(FLIGHT_RULE, "non-stop flights", ("flight_rule",), True,
             ("non-stop flight rule", "non-stop flight", "non-stop flights", "nonstop flights", "flight rule",
              "direct flights", "direct flight", "non-stop", "nonstop", "direct", "stops", "stop", "layover",
              "layovers", "connection", "connections")),
        Wish(AIRLINES, "the airlines", ("airlines",), True, ("airline", "airlines", "carrier", "carriers")),
        Wish(ATTRACTION_CATEGORY, "the attraction categories", ("attraction_category[",), True,
             ("attraction categories", "attraction category", "attraction", "attractions", "category",
              "categories", "sight", "sights", "sightseeing")),
        Wish(CUISINE, "the cuisines", ("cuisine[",), False, ("cuisine", "cuisines", "food", "restaurant", "meal")),
    )
}

#: the groups a suggestion may change, in the order suggestions of equal size are listed:
#: loosening a rule first, then paying more, then going elsewhere
SUGGESTIBLE = (FLIGHT_RULE, AIRLINES, TRANSPORTATION, HOUSE_RULE, ROOM_TYPE, ATTRACTION_CATEGORY, BUDGET, DESTINATION)


def group_of(label: str) -> str | None:
    """The wish group a core label belongs to, or None for structure and data availability
    (``destination_cities``, ``transport[leg 0]``, ``accommodation[City]`` …)."""
    for w in WISHES.values():
        if w.owns(label):
            return w.name
    return None


def item_of(label: str) -> str | None:
    """The unit a correction set is made of: a whole group, except that each requested attraction
    category can be given up alone (``attraction_category[Garden]``)."""
    g = group_of(label)
    if g == ATTRACTION_CATEGORY:
        return label
    return g


def group_of_item(item: str) -> str:
    return group_of(item) or item


def category_of(item: str) -> str | None:
    """``attraction_category[Garden]`` -> ``Garden``."""
    if item.startswith("attraction_category[") and item.endswith("]"):
        return item[len("attraction_category["):-1]
    return None


# ------------------------------------------------------------------------------ spec values
def value(spec: TripSpec, group: str) -> Any:
    """The spec's current value of a wish group (None: the wish is absent)."""
    lc = spec.local_constraint
    return {
        BUDGET: spec.budget,
        DESTINATION: spec.dest,
        HOUSE_RULE: lc.house_rule,
        ROOM_TYPE: lc.room_type,
        TRANSPORTATION: lc.transportation,
        FLIGHT_RULE: lc.flight_rule,
        AIRLINES: lc.airlines,
        ATTRACTION_CATEGORY: lc.attraction_category,
        CUISINE: lc.cuisine,
    }[group]


def present(spec: TripSpec, group: str) -> bool:
    v = value(spec, group)
    return v is not None and v != []


def with_value(spec: TripSpec, group: str, new: Any) -> TripSpec:
    """A copy of ``spec`` with one wish group set (``None`` drops an optional wish)."""
    out = copy.deepcopy(spec)
    if group == BUDGET:
        out.budget = float(new)
    elif group == DESTINATION:
        out.dest = list(new) if isinstance(new, (list, tuple)) else new
    else:
        if isinstance(new, (list, tuple)):
            new = list(new) or None
        setattr(out.local_constraint, group, new)
    return out


def keeps(original: TripSpec, final: TripSpec, group: str) -> bool:
    """Does ``final`` keep the wish ``group`` of ``original`` (as strict or stricter)?

    A budget kept is one not raised; airlines kept is no airline added; categories and cuisines
    kept is none given up; the destination kept is the same city, state or set of cities.
    """
    a, b = value(original, group), value(final, group)
    if group == BUDGET:  # None: no budget (the cheapest trip)
        return a is None if b is None else a is None or float(b) <= float(a)
    if group == DESTINATION:
        if isinstance(a, list) or isinstance(b, list):
            return sorted(a if isinstance(a, list) else [a]) == sorted(b if isinstance(b, list) else [b])
        return a == b
    if group == AIRLINES:
        return not a or (bool(b) and set(b) <= set(a))
    if group in (ATTRACTION_CATEGORY, CUISINE):
        return set(a or []) <= set(b or [])
    if group == HOUSE_RULE:
        return set(_as_list(a)) <= set(_as_list(b))
    return a is None or a == b


def changed_groups(original: TripSpec, final: TripSpec) -> list[str]:
    """The wish groups ``final`` does not keep from ``original``."""
    return [g for g in WISHES if not keeps(original, final, g)]


def _as_list(v: Any) -> list:
    if v is None:
        return []
    return list(v) if isinstance(v, (list, tuple)) else [v]


def house_rules(spec: TripSpec) -> list[str]:
    """The house rules asked for, whether the spec holds one string or a list."""
    return _as_list(spec.local_constraint.house_rule)
