"""Mimic users: the paper's simulated travellers, as :class:`DialogueIO` objects.

Each has at most one hard wish. Shown a menu, a user takes the first suggestion that keeps its
hard wish (``yes`` when that is the first, else its number); when none does and the search stopped early to
show the menu it asks for ``more``; when none does it says no - with
its reason in words ("No, I will not change the budget."), or a bare ``no`` in the "no feedback"
ablation. The always-agree user takes the first suggestion. With no suggestion at all a user
stops. Their words go through the same reply reader as a person's.

Users per dataset follow the paper (Tables 4 and 5): TravelPlanner - always agree, budget,
destination cities, transportation, house type (the room type); UnsatChristmas - always agree,
budget, non-stop, airline, attraction category, destination cities.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tripsmt.planner.repair import groups as G
from tripsmt.planner.repair.dialogue import Menu
from tripsmt.planner.spec import TripSpec


@dataclass(frozen=True)
class UserType:
    name: str
    hard: str | None  # the wish group the user will not have changed
    title: str  # the column of the paper's table
    refusal: str  # what the user says when a suggestion changes its hard wish


USERS: dict[str, tuple[UserType, ...]] = {
    "travelplanner": (
        UserType("always_agree", None, "Always Agree", ""),
        UserType("budget", G.BUDGET, "Budget", "No, I will not change the budget."),
        UserType("destination", G.DESTINATION, "Destination Cities", "No, I will not change the destination cities."),
        UserType("transportation", G.TRANSPORTATION, "Transportation Methods",
                 "No, I will not change the transportation methods."),
        UserType("house_type", G.ROOM_TYPE, "House Type", "No, I will not change the house type."),
    ),
    "unsatchristmas": (
        UserType("always_agree", None, "Always Agree", ""),
        UserType("budget", G.BUDGET, "Budget", "No, I will not change the budget."),
        UserType("non_stop", G.FLIGHT_RULE, "Non-stop", "No, I will not give up non-stop flights."),
        UserType("airline", G.AIRLINES, "Airline", "No, I will not change the airlines."),
        UserType("attraction_category", G.ATTRACTION_CATEGORY, "Attraction Category",
                 "No, I will not change the attraction categories."),
        UserType("destination", G.DESTINATION, "Destination Cities", "No, I will not change the destination cities."),
    ),
}

#: the paper's success rates (%), Tables 4 (UnsatChristmas, 39 queries) and 5 (modified
#: TravelPlanner, 12 queries), per method and user; "Ours" is within 10 rounds
PAPER: dict[str, dict[str, dict[str, float | None]]] = {
    "unsatchristmas": {
        "none": {"always_agree": 89.7, "budget": 59.0, "non_stop": 84.6, "airline": 64.1, "attraction_category": 89.7,
                 "destination": 84.6, "average": 78.6},
        "no-reason": {"always_agree": 74.4, "budget": 61.5, "non_stop": 69.2, "airline": 53.8,
                      "attraction_category": 69.2, "destination": 53.8, "average": 63.7},
        "no-feedback": {"always_agree": None, "budget": 59.0, "non_stop": 79.5, "airline": 61.5,
                        "attraction_category": 79.5, "destination": 74.4, "average": 70.8},
        "no-solver": {"always_agree": 25.6, "budget": 20.5, "non_stop": 28.2, "airline": 20.5,
                      "attraction_category": 23.1, "destination": 33.3, "average": 25.2},
        "ours-20": {"always_agree": 92.3, "budget": 61.5, "non_stop": 87.2, "airline": 66.7,
                    "attraction_category": 89.7, "destination": 92.3, "average": 81.6},
    },
    "travelplanner": {
        "none": {"always_agree": 91.7, "budget": 75.0, "destination": 100.0, "transportation": 83.3, "house_type": 75.0,
                 "average": 85.0},
        "no-reason": {"always_agree": 75.0, "budget": 83.3, "destination": 91.7, "transportation": 83.3,
                      "house_type": 66.7, "average": 80.0},
        "no-feedback": {"always_agree": None, "budget": 50.0, "destination": 91.7, "transportation": 66.7,
                        "house_type": 75.0, "average": 70.9},
        "no-solver": {"always_agree": 16.7, "budget": 16.7, "destination": 50.0, "transportation": 25.0,
                      "house_type": 16.7, "average": 25.0},
        "ours-20": {"always_agree": 100.0, "budget": 83.3, "destination": 100.0, "transportation": 91.7,
                    "house_type": 83.3, "average": 91.7},
    },
}


def user_types(dataset: str, names: str | list[str] | None = None) -> list[UserType]:
    """The users of ``dataset``: all, or those named (``"budget,airline"``)."""
    from tripsmt.planner.errors import SpecError

    known = USERS.get(dataset)
    if known is None:
        raise SpecError(f"unknown dataset {dataset!r}", hint="one of: " + ", ".join(USERS))
    if names is None or names == "all" or names == ["all"]:
        return list(known)
    wanted = [n.strip() for n in (names.split(",") if isinstance(names, str) else names) if n.strip()]
    by_name = {u.name: u for u in known}
    bad = [n for n in wanted if n not in by_name]
    if bad:
        raise SpecError(f"unknown user(s) for {dataset}: {', '.join(bad)}", hint="one of: all, " + ", ".join(by_name))
    return [by_name[n] for n in wanted]


@dataclass
class MimicUser:
    """A simulated traveller answering a session's menus."""

    user: UserType
    original: TripSpec
    feedback: bool = True
    menus: list[Menu] = field(default_factory=list)
    answers: list[str] = field(default_factory=list)

    def accepts(self, spec: TripSpec) -> bool:
        return self.user.hard is None or G.keeps(self.original, spec, self.user.hard)

    def show(self, event: Any) -> None:
        if isinstance(event, Menu):
            self.menus.append(event)

    def ask(self, prompt: str) -> str:
        answer = self._answer()
        self.answers.append(answer)
        return answer

    def _answer(self) -> str:
        menu = self.menus[-1] if self.menus else None
        if menu is not None and not menu.options and menu.resumable and self.feedback:
            return "more"
        if menu is None or not menu.options:
            return "quit"
        if menu.applied_together:  # no solver: every change at once; refuse if one touches the hard wish
            ok = all(self.accepts(o.spec) for o in menu.options)
            return "yes" if ok else (self.user.refusal if self.feedback else "no")
        for i, o in enumerate(menu.options, 1):
            if self.accepts(o.spec):
                return "yes" if i == 1 else str(i)
            if menu.single or not self.feedback:
                break
        if menu.resumable and self.feedback:  # the search stopped to show the menu: look further first
            return "more"
        return self.user.refusal if self.feedback and self.user.refusal else "no"
