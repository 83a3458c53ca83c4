"""A plan as exports see it: days with their dates, legs, meals, sights and stays, and the verdict.

:func:`from_result` reads the JSON of ``tripsmt solve --json`` / ``tripsmt plan --json`` (a
:class:`~tripsmt.planner.solve.SolveResult`'s or an outcome's ``to_dict()``); :func:`from_records`
builds the same from a bare plan (a line of a bench ``--out`` file) with its query and the
verifier's verdict. Every format (:mod:`tripsmt.planner.export`) renders a :class:`TripDoc`; none
reads the plan's JSON itself.

Times are the plan's own (the ``timeline`` of the result): floating local times, as
:data:`~tripsmt.planner.itinerary.CONVENTION` says. Without a timeline (a bench line) a flight's
times are read from its text and a drive has no start time: it is an entry of its day.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field
from datetime import date, timedelta
from typing import Any

from tripsmt.planner.errors import PlanFormatError
from tripsmt.planner.itinerary import CONVENTION
from tripsmt.planner.limits import MAX_DAYS, MAX_PEOPLE
from tripsmt.planner.plan import NOTHING

#: how a plan's transportation text names its mode (the records' wording)
_FLIGHT = re.compile(r"Flight Number: (?P<n>[^,]+), from (?P<a>.+?) to (?P<b>.+?), Departure Time: (?P<d>\d\d?:\d\d), "
                     r"Arrival Time: (?P<t>\d\d?:\d\d)(?:, Airline: (?P<al>.+))?")
_DRIVE = re.compile(r"(?P<mode>Self-driving|Taxi), from (?P<a>.+?) to (?P<b>.+?), duration: (?P<dur>[^,]+)"
                    r"(?:, distance: [^,]+(?:,\d+)* km)?, cost: (?P<c>[\d.]+)")
_DURATION = re.compile(r"(?:(\d+) days?)?\s*(?:(\d+) hours?)?\s*(?:(\d+) mins?)?")
MODES = {"Self-driving": "self-driving", "Taxi": "taxi"}


@dataclass(frozen=True)
class Leg:
    """One journey of a travel day. ``depart``/``arrive`` are ``"HH:MM"`` (None: no time known)."""

    mode: str  # "flight" | "self-driving" | "taxi"
    origin: str
    destination: str
    depart: str | None
    arrive: str | None
    minutes: int | None
    cost: float | None
    arrive_next_day: bool = False
    flight_number: str | None = None
    airline: str | None = None
    text: str = ""  # the plan's transportation entry

    @property
    def timed(self) -> bool:
        return self.depart is not None and self.minutes is not None


@dataclass(frozen=True)
class Entry:
    """A meal or a sight of one day; ``start``/``end`` are ``"HH:MM"`` when the plan gives a slot."""

    kind: str  # "breakfast" | "lunch" | "dinner" | "attraction"
    name: str
    city: str | None
    start: str | None = None
    end: str | None = None

    @property
    def timed(self) -> bool:
        return self.start is not None and self.end is not None


@dataclass(frozen=True)
class Stay:
    """Consecutive nights at one place: ``check_in`` is the first night's date, ``check_out`` the
    morning after the last."""

    name: str
    city: str | None
    check_in: date
    check_out: date
    nights: int
    cost: float | None = None
    room_type: str | None = None
    house_rules: tuple[str, ...] = ()
    minimum_nights: int | None = None


@dataclass
class Day:
    number: int
    date: date
    where: str  # "Chicago → Denver" on a travel day, else the city
    legs: list[Leg] = field(default_factory=list)
    entries: list[Entry] = field(default_factory=list)
    stay: str | None = None  # the night's place (its name), None on the last day
    cost: float | None = None  # the verifier's price of the day (None: unknown)


@dataclass
class TripDoc:
    days: list[Day]
    stays: list[Stay]
    verified: bool
    reasons: dict[str, str]  # the failing checks and why
    total: float | None  # the verifier's total (None: some cost unknown)
    budget: float | None
    objective: str  # "fastest", "cheapest", "balanced" or "any"
    objective_words: str = ""
    optimal: bool | None = None
    rules: str = "travelplanner"
    people: int | None = None
    convention: str = CONVENTION
    key: str = ""  # a digest of the plan's records: what the calendar's UIDs derive from

    @property
    def route(self) -> str:
        """``"Chicago → Denver → Chicago"``: the cities in the order the plan visits them."""
        stops: list[str] = []
        for day in self.days:
            for city in day.where.split(" → "):
                if not stops or stops[-1] != city:
                    stops.append(city)
        return " → ".join(stops)

    @property
    def start(self) -> date:
        return self.days[0].date

    @property
    def end(self) -> date:
        return self.days[-1].date


# ------------------------------------------------------------------------------ reading
def plan_key(records: list[dict]) -> str:
    """A digest of the plan's records (their canonical JSON): the same plan, the same key."""
    text = json.dumps(records, sort_keys=True, ensure_ascii=False, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:20]


def _minutes(duration: str) -> int | None:
    m = _DURATION.fullmatch(duration.strip())
    if not m or not any(m.groups()):
        return None
    d, h, mi = (int(x) if x else 0 for x in m.groups())
    return d * 1440 + h * 60 + mi


def _hhmm(text: str) -> str:
    h, m = text.split(":")
    return f"{int(h):02d}:{int(m):02d}"


def _clock(text: str) -> int:
    h, m = text.split(":")
    return int(h) * 60 + int(m)


def leg_from_text(text: str) -> Leg | None:
    """A leg read from a plan's transportation entry (no timeline): a flight with its times, a
    drive or taxi with its duration but no start time."""
    m = _FLIGHT.search(text)
    if m:
        depart, arrive = _hhmm(m["d"]), _hhmm(m["t"])
        minutes = (_clock(arrive) - _clock(depart)) % 1440
        return Leg("flight", m["a"], m["b"], depart, arrive, minutes, None, _clock(arrive) < _clock(depart),
                   m["n"].strip(), (m["al"] or "").strip() or None, text)
    m = _DRIVE.search(text)
    if m:
        return Leg(MODES[m["mode"]], m["a"], m["b"], None, None, _minutes(m["dur"]), float(m["c"]), text=text)
    return None


# ------------------------------------------------------------------- the fields, checked
# A saved plan is a file a person may have edited: every field an export uses is checked here,
# so that a bad value is one clear error naming it, never a crash while the file is written.
_TIME = re.compile(r"([01]\d|2[0-3]):[0-5]\d")
#: the longest leg or plan length an export believes (minutes: a week; days: limits of a trip)
MAX_MINUTES = 7 * 1440


def _bad(what: str, value: Any, expected: str) -> PlanFormatError:
    shown = repr(value)
    return PlanFormatError(f"{what} is {shown[:60] + ('…' if len(shown) > 60 else '')}, not {expected}",
                           hint="export the JSON of `tripsmt solve --json` or `plan --json` as written")


def _text(value: Any, what: str, optional: bool = True) -> str | None:
    if value is None and optional:
        return None
    if not isinstance(value, str):
        raise _bad(what, value, "a text")
    return value


def _number(value: Any, what: str) -> float | None:
    if value is None:
        return None
    # the range check alone refuses NaN and the infinities, and never turns a huge int into a float
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not -1e12 < value < 1e12:
        raise _bad(what, value, "an amount")
    return float(value)


def _count(value: Any, what: str, top: int = MAX_MINUTES) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= top:
        raise _bad(what, value, f"a whole number from 0 to {top}")
    return value


def _clock_text(value: Any, what: str) -> str | None:
    if value is None:
        return None
    if not isinstance(value, str) or not _TIME.fullmatch(value):
        raise _bad(what, value, "a time HH:MM")
    return value


def _object(value: Any, what: str) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise _bad(what, value, "a JSON object")
    return value


def _list(value: Any, what: str) -> list:
    if value is None:
        return []
    if not isinstance(value, list):
        raise _bad(what, value, "a list")
    return value


def _leg_from_timeline(leg: Any, text: str, what: str) -> Leg:
    leg = _object(leg, what)
    mode = _text(leg.get("mode"), f"{what} mode", optional=False)
    if mode not in ("flight", "self-driving", "taxi"):
        raise _bad(f"{what} mode", mode, "flight, self-driving or taxi")
    return Leg(mode, _text(leg.get("from"), f"{what} from", False), _text(leg.get("to"), f"{what} to", False),
               _clock_text(leg.get("depart"), f"{what} depart"), _clock_text(leg.get("arrive"), f"{what} arrive"),
               _count(leg.get("minutes"), f"{what} minutes"), _number(leg.get("cost"), f"{what} cost"),
               leg.get("arrive_next_day") is True, _text(leg.get("flight_number"), f"{what} flight number"),
               _text(leg.get("airline"), f"{what} airline"), text)


def _places(current_city: str) -> tuple[str, list[str]]:
    m = re.fullmatch(r"from (.+?) to (.+)", current_city.strip())
    if m:
        return f"{m.group(1)} → {m.group(2)}", [m.group(1), m.group(2)]
    return current_city.strip(), [current_city.strip()]


def _split(entry: str, cities: list[str]) -> tuple[str, str | None]:
    """``"Coco Bambu, Denver"`` -> ``("Coco Bambu", "Denver")`` for one of the day's cities."""
    for city in cities:
        if entry.endswith(", " + city):
            return entry[: -len(", " + city)], city
    head, _, tail = entry.rpartition(", ")
    return (head, tail) if head else (entry, None)


def _date(text: Any, what: str) -> date:
    try:
        if not isinstance(text, str):
            raise ValueError(text)
        return date.fromisoformat(text)
    except ValueError:
        raise _bad(what, text, "a date (YYYY-MM-DD)") from None


def _dates(n: int, tdays: dict[int, dict], spec_dates: list) -> list[date]:
    given: list[Any] = [tdays.get(i + 1, {}).get("date") for i in range(n)]
    for i, text in enumerate(spec_dates):
        if i < n and given[i] is None:
            given[i] = text
    if given[0] is None:
        raise PlanFormatError("the plan has no dates (no timeline and no query dates)",
                              hint="export the JSON of `tripsmt solve --json` or `plan --json`, or give the query")
    first = _date(given[0], "day 1's date")
    if first > date.max - timedelta(days=n + 1):
        raise _bad("day 1's date", given[0], "a date a trip can start on")
    dates = [_date(g, f"day {i + 1}'s date") if g is not None else first + timedelta(days=i)
             for i, g in enumerate(given)]
    if any(b != a + timedelta(days=1) for a, b in zip(dates, dates[1:])):
        raise PlanFormatError("the plan's days are not consecutive dates: " + ", ".join(d.isoformat() for d in dates))
    return dates


def _timeline_days(timeline: dict, n: int) -> dict[int, dict]:
    out: dict[int, dict] = {}
    for k, d in enumerate(_list(timeline.get("days"), "the timeline's days"), 1):
        d = _object(d, f"timeline day {k}")
        number = _count(d.get("day"), f"timeline day {k}'s number", n)
        if number is not None:
            out[number] = d
    return out


def _check_records(records: Any) -> list[dict]:
    if not isinstance(records, list) or not records:
        raise PlanFormatError("the input holds no plan (its \"plan\" is empty or missing)",
                              hint="only a solved trip (status sat) can be exported")
    if len(records) > MAX_DAYS:
        raise PlanFormatError(f"the plan has {len(records)} days; a trip has at most {MAX_DAYS}")
    for i, rec in enumerate(records, 1):
        if not isinstance(rec, dict):
            raise PlanFormatError(f"day {i} of the plan is not a day record (a JSON object)")
    return records


def build(records: Any, *, timeline: dict | None, verification: dict | None, verified: bool,
          objective: str = "any", objective_words: str = "", optimal: bool | None = None,
          rules: str | None = None, spec: dict | None = None) -> TripDoc:
    """A :class:`TripDoc` from a plan's parts (see :func:`from_result`)."""
    records = _check_records(records)
    spec = _object(spec, "the spec")
    verification = _object(verification, "the verification")
    timeline = _object(timeline, "the timeline")
    tdays = _timeline_days(timeline, len(records))
    dates = _dates(len(records), tdays, _list(spec.get("date"), "the spec's dates"))
    day_cost: dict[int, list[float | None]] = {}
    for k, line in enumerate(_list(verification.get("costs"), "the verification's costs"), 1):
        line = _object(line, f"cost line {k}")
        number = _count(line.get("day"), f"cost line {k}'s day", len(records))
        day_cost.setdefault(number or 0, []).append(_number(line.get("amount"), f"cost line {k}'s amount"))
    days: list[Day] = []
    for i, rec in enumerate(records, 1):
        where, cities = _places(str(rec.get("current_city") or "?"))
        tday = tdays.get(i) or {}
        day = Day(i, dates[i - 1], where)
        travel = str(rec.get("transportation") or NOTHING)
        if travel != NOTHING:
            tlegs = _list(tday.get("legs"), f"day {i}'s legs")
            if tlegs:
                day.legs = [_leg_from_timeline(leg, travel, f"day {i}'s leg {n}") for n, leg in enumerate(tlegs, 1)]
            else:
                leg = leg_from_text(travel)
                day.legs = [leg] if leg is not None else [Leg("other", *(cities * 2)[:2], None, None, None, None,
                                                               text=travel)]
        slots = {}
        for n, it in enumerate(_list(tday.get("items"), f"day {i}'s items"), 1):
            it = _object(it, f"day {i}'s item {n}")
            slots[(it.get("kind"), it.get("name"))] = {"start": _clock_text(it.get("start"), f"day {i}'s item {n} start"),
                                                       "end": _clock_text(it.get("end"), f"day {i}'s item {n} end")}
        for kind in ("breakfast", "attraction", "lunch", "dinner"):
            texts = [t.strip() for t in str(rec.get(kind) or NOTHING).split(";")] if kind == "attraction" \
                else [str(rec.get(kind) or NOTHING).strip()]
            for text in texts:
                if not text or text == NOTHING:
                    continue
                name, city = _split(text, cities)
                slot = slots.get((kind, name)) or {}
                day.entries.append(Entry(kind, name, city, slot.get("start"), slot.get("end")))
        stay = str(rec.get("accommodation") or NOTHING).strip()
        day.stay = None if stay == NOTHING else _split(stay, cities)[0]
        amounts = day_cost.get(i)
        if amounts is not None:
            day.cost = None if any(a is None for a in amounts) else float(sum(amounts))
        elif "costs" in verification:
            day.cost = 0.0
        days.append(day)
    reasons = _object(verification.get("reasons"), "the verification's reasons")
    budget = verification["budget"] if verification.get("budget") is not None else spec.get("budget")
    return TripDoc(
        days=days,
        stays=_stays(records, dates, timeline),
        verified=verified is True,
        reasons={str(k): str(v) for k, v in reasons.items()},
        total=_number(verification.get("total_cost"), "the verification's total_cost"),
        budget=_number(budget, "the budget"),
        objective=_text(objective, "the objective") or "any",
        objective_words=_text(objective_words, "the objective's words") or "",
        optimal=optimal is True,
        rules=str(rules or timeline.get("rules") or verification.get("rules") or "travelplanner"),
        people=_count(spec.get("people_number"), "the spec's people_number", MAX_PEOPLE),
        convention=_text(timeline.get("convention"), "the timeline's convention") or CONVENTION,
        key=plan_key(records),
    )


def _stays(records: list[dict], dates: list[date], timeline: dict) -> list[Stay]:
    """The stays of the timeline (with cost and rules), else runs of the same accommodation."""
    runs: list[dict] = []
    for d, rec in enumerate(records):
        text = str(rec.get("accommodation") or NOTHING).strip()
        if text == NOTHING:
            continue
        if runs and runs[-1]["text"] == text and runs[-1]["last"] == d - 1:
            runs[-1]["last"] = d
        else:
            runs.append({"text": text, "first": d, "last": d})
    known = [_object(s, f"the timeline's stay {k}") for k, s in enumerate(_list(timeline.get("stays"),
                                                                               "the timeline's stays"), 1)]
    stays = []
    for n, run in enumerate(runs):
        cities = [c for c in _places(str(records[run["first"]].get("current_city") or ""))[1]]
        name, city = _split(run["text"], cities)
        info = known[n] if n < len(known) and known[n].get("name") == name else {}
        check_in = dates[run["first"]]
        nights = run["last"] - run["first"] + 1
        what = f"the stay at {name}"
        rules = [_text(r, f"{what}'s house rule", False) for r in _list(info.get("house_rules"), f"{what}'s rules")]
        stays.append(Stay(name, city, check_in, check_in + timedelta(days=nights), nights,
                          _number(info.get("cost"), f"{what}'s cost"), _text(info.get("room_type"), f"{what}'s room"),
                          tuple(rules), _count(info.get("minimum_nights"), f"{what}'s minimum nights", 10**4)))
    return stays


#: the statuses of a result with a plan: solve's "sat", plan's "verified" / "not verified"
PLAN_STATUSES = ("sat", "verified", "not verified")


def has_plan(data: dict) -> bool:
    """Whether the JSON of solve/plan holds a plan to export."""
    return data.get("status", "sat") in PLAN_STATUSES and bool(data.get("plan"))


def from_result(data: Any) -> TripDoc:
    """A :class:`TripDoc` from the JSON of ``solve --json`` or ``plan --json``."""
    if not isinstance(data, dict):
        raise PlanFormatError(f"a plan file holds a JSON object, not {type(data).__name__}",
                              hint="save the output of `tripsmt solve --json` or `tripsmt plan --json`")
    if "plan" not in data:
        raise PlanFormatError("the JSON has no \"plan\": it is not the output of `solve --json` or `plan --json`")
    if not has_plan(data):
        raise PlanFormatError(f"the JSON holds no plan (status {data.get('status')!r}): nothing to export",
                              hint="only a solved trip can be exported")
    verification = _object(data.get("verification"), "the verification")
    return build(data["plan"], timeline=data.get("timeline"), verification=verification,
                 verified=data.get("verified") is True and verification.get("passed") is True,
                 objective=data.get("objective") or "any", objective_words=data.get("objective_words") or "",
                 optimal=data.get("optimal"), rules=_text(data.get("rules"), "the rules"), spec=data.get("spec"))


def from_records(records: Any, spec: Any, verdict: Any) -> TripDoc:
    """A :class:`TripDoc` from a bare plan (a bench line), its query and the verifier's verdict."""
    verification = verdict.to_dict() if verdict is not None else None
    return build(records, timeline=None, verification=verification,
                 verified=verdict is not None and bool(verdict.passed), rules=getattr(verdict, "rules", None),
                 spec=spec.to_dict() if hasattr(spec, "to_dict") else spec)


__all__ = ["Day", "Entry", "Leg", "Stay", "TripDoc", "build", "from_records", "from_result", "has_plan",
           "leg_from_text", "load_saved", "plan_key"]


# ------------------------------------------------------------------------------ saved plans
def load_saved(path: Any, idx: int | None = None, queries: Any = None, db: Any = None) -> TripDoc:
    """The plan saved in ``path``: the JSON of ``solve --json`` / ``plan --json``, or (``idx``) the
    line with that idx of a bench ``--out`` file, verified here against its query in ``queries``
    over the database ``db`` (a bench line carries neither its query nor its verdict)."""
    from tripsmt.planner.files import parse_json, read_text

    if idx is None:
        text = read_text(path, "plan file", PlanFormatError)
        data = parse_json(text, f"plan file {path}", PlanFormatError) if text.strip() else None
        if isinstance(data, dict) and "plan" in data and "idx" in data and "status" not in data:
            raise PlanFormatError(f"plan file {path} is a bench line (no verdict, no times)",
                                  hint="pass --idx N and --queries FILE to export a line of a bench --out file")
        return from_result(data)
    from tripsmt.planner.plan import load_plans
    from tripsmt.planner.spec import load_specs, numbered
    from tripsmt.planner.verify import verify

    if queries is None:
        raise PlanFormatError("--idx exports a line of a bench --out file, which carries no query",
                              hint="pass --queries, the query file the bench ran (its dates, people and budget)")
    plans = load_plans(path)
    if idx not in plans:
        raise PlanFormatError(f"plan file {path} has no line with idx {idx}",
                              hint=f"its idx run from {min(plans)} to {max(plans)}" if plans else "the file is empty")
    specs = {s.idx: s for s in numbered(load_specs(queries), queries)}
    if idx not in specs:
        raise PlanFormatError(f"query file {queries} has no query with idx {idx}")
    spec = specs[idx]
    spec.validate()
    records = plans[idx]
    _check_records(records)
    return from_records(records, spec, verify(spec, records, db))
