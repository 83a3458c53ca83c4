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


def _leg_from_timeline(leg: dict, text: str) -> Leg:
    return Leg(str(leg.get("mode")), str(leg.get("from")), str(leg.get("to")), leg.get("depart"), leg.get("arrive"),
               leg.get("minutes"), leg.get("cost"), bool(leg.get("arrive_next_day")), leg.get("flight_number"),
               leg.get("airline"), text)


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
        return date.fromisoformat(str(text))
    except ValueError:
        raise PlanFormatError(f"{what}: {text!r} is not a date (YYYY-MM-DD)") from None


def _dates(n: int, timeline: dict | None, spec_dates: list | None) -> list[date]:
    given: list[Any] = [None] * n
    for d in (timeline or {}).get("days") or []:
        if isinstance(d, dict) and isinstance(d.get("day"), int) and 1 <= d["day"] <= n:
            given[d["day"] - 1] = d.get("date")
    for i, text in enumerate(spec_dates or []):
        if i < n and given[i] is None:
            given[i] = text
    if given[0] is None:
        raise PlanFormatError("the plan has no dates (no timeline and no query dates)",
                              hint="export the JSON of `tripsmt solve --json` or `plan --json`, or give the query")
    first = _date(given[0], "day 1's date")
    return [_date(g, f"day {i + 1}'s date") if g is not None else first + timedelta(days=i) for i, g in enumerate(given)]


def _check_records(records: Any) -> list[dict]:
    if not isinstance(records, list) or not records:
        raise PlanFormatError("the input holds no plan (its \"plan\" is empty or missing)",
                              hint="only a solved trip (status sat) can be exported")
    for i, rec in enumerate(records, 1):
        if not isinstance(rec, dict):
            raise PlanFormatError(f"day {i} of the plan is not a day record (a JSON object)")
    return records


def build(records: Any, *, timeline: dict | None, verification: dict | None, verified: bool,
          objective: str = "any", objective_words: str = "", optimal: bool | None = None,
          rules: str | None = None, spec: dict | None = None) -> TripDoc:
    """A :class:`TripDoc` from a plan's parts (see :func:`from_result`)."""
    records = _check_records(records)
    spec = spec or {}
    verification = verification or {}
    dates = _dates(len(records), timeline, spec.get("date"))
    tdays = {d.get("day"): d for d in (timeline or {}).get("days") or [] if isinstance(d, dict)}
    day_cost: dict[int, list[float | None]] = {}
    for line in verification.get("costs") or []:
        day_cost.setdefault(int(line["day"]), []).append(line.get("amount"))
    days: list[Day] = []
    for i, rec in enumerate(records, 1):
        where, cities = _places(str(rec.get("current_city") or "?"))
        tday = tdays.get(i) or {}
        day = Day(i, dates[i - 1], where)
        travel = str(rec.get("transportation") or NOTHING)
        if travel != NOTHING:
            tlegs = tday.get("legs") or []
            if tlegs:
                day.legs = [_leg_from_timeline(leg, travel) for leg in tlegs]
            else:
                leg = leg_from_text(travel)
                day.legs = [leg] if leg is not None else [Leg("other", *(cities * 2)[:2], None, None, None, None,
                                                               text=travel)]
        slots = {(it.get("kind"), it.get("name")): it for it in tday.get("items") or [] if isinstance(it, dict)}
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
    return TripDoc(
        days=days,
        stays=_stays(records, dates, timeline),
        verified=bool(verified),
        reasons=dict(verification.get("reasons") or {}),
        total=verification.get("total_cost"),
        budget=verification.get("budget", spec.get("budget")),
        objective=objective or "any",
        objective_words=objective_words or "",
        optimal=optimal,
        rules=rules or (timeline or {}).get("rules") or verification.get("rules") or "travelplanner",
        people=spec.get("people_number"),
        convention=(timeline or {}).get("convention") or CONVENTION,
        key=plan_key(records),
    )


def _stays(records: list[dict], dates: list[date], timeline: dict | None) -> list[Stay]:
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
    known = [s for s in (timeline or {}).get("stays") or [] if isinstance(s, dict)]
    stays = []
    for n, run in enumerate(runs):
        cities = [c for c in _places(str(records[run["first"]].get("current_city") or ""))[1]]
        name, city = _split(run["text"], cities)
        info = known[n] if n < len(known) and known[n].get("name") == name else {}
        check_in = dates[run["first"]]
        nights = run["last"] - run["first"] + 1
        stays.append(Stay(name, city, check_in, check_in + timedelta(days=nights), nights, info.get("cost"),
                          info.get("room_type"), tuple(info.get("house_rules") or ()), info.get("minimum_nights")))
    return stays


def from_result(data: Any) -> TripDoc:
    """A :class:`TripDoc` from the JSON of ``solve --json`` or ``plan --json``."""
    if not isinstance(data, dict):
        raise PlanFormatError(f"a plan file holds a JSON object, not {type(data).__name__}",
                              hint="save the output of `tripsmt solve --json` or `tripsmt plan --json`")
    if "plan" not in data:
        raise PlanFormatError("the JSON has no \"plan\": it is not the output of `solve --json` or `plan --json`")
    if data.get("status", "sat") != "sat" or not data.get("plan"):
        raise PlanFormatError(f"the JSON holds no plan (status {data.get('status')!r}): nothing to export",
                              hint="only a solved trip can be exported")
    verification = data.get("verification")
    return build(data["plan"], timeline=data.get("timeline"), verification=verification,
                 verified=bool(data.get("verified")) and bool((verification or {}).get("passed")),
                 objective=data.get("objective") or "any", objective_words=data.get("objective_words") or "",
                 optimal=data.get("optimal"), rules=data.get("rules"), spec=data.get("spec"))


def from_records(records: Any, spec: Any, verdict: Any) -> TripDoc:
    """A :class:`TripDoc` from a bare plan (a bench line), its query and the verifier's verdict."""
    verification = verdict.to_dict() if verdict is not None else None
    return build(records, timeline=None, verification=verification,
                 verified=verdict is not None and bool(verdict.passed), rules=getattr(verdict, "rules", None),
                 spec=spec.to_dict() if hasattr(spec, "to_dict") else spec)


def meals_and_sights(day: Day) -> list[Entry]:
    """The day's entries in the order of the day (timed ones by their start)."""
    timed = sorted((e for e in day.entries if e.timed), key=lambda e: e.start or "")
    return timed + [e for e in day.entries if not e.timed]


__all__ = ["Day", "Entry", "Leg", "Stay", "TripDoc", "build", "from_records", "from_result", "leg_from_text", "load_saved",
           "meals_and_sights", "plan_key"]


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
