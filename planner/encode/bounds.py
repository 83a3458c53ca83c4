"""Lower bounds on a trip's cost, one per *skeleton* (the route and the day of every leg), for
proving a plan the cheapest.

Z3 finds cheap plans quickly, but proving that none is cheaper is another matter: the
pseudo-Boolean budget only counts what is already chosen, so the solver has to wander through
thousands of routes and day splits before the costs it cannot avoid add up. Given a skeleton,
though, a trip's cost splits into parts that are nearly independent, and each has an easy
minimum:

* **leg j** from place a to place b on day d: the cheapest option of that leg, among those
  allowing ``x`` meals in the city reached that day (the arrival time decides where a travel
  day's meals are eaten), per transport class (a self-driving trip never flies or takes a taxi);
* **a city for n nights**: its cheapest usable stay for n nights (not excluded by a rule, minimum
  nights at most n) plus its cheapest ``3(n-1) + meals on the two travel days`` restaurants
  (each meal a different restaurant);
* **the cuisines** every plan serves: between them, the route's cities must serve each (a
  per-city knapsack gives the cheapest q restaurants serving a set of cuisines).

Minimising over the meal splits is a tiny dynamic programme per skeleton; a backward pass gives,
for every partial route, the cheapest way to finish it (without the cuisines), so
:meth:`CostBounds.skeletons` lists the skeletons in increasing bound (best first, without
visiting the others, the cuisines added when a skeleton reaches the front) until the bound
reaches the best plan found. Each bound is a true lower bound of every plan with that skeleton
under the encoding; the solver (``tripsmt.planner.solve``) proves each listed skeleton's cheapest
plan with Z3, and every plan it meets is checked against its skeleton's bound.

What a bound assumes of the encoding (each a labelled constraint of a section): every leg takes
exactly one of its options; a visited city has exactly one stay, for all its nights; meals on
stay days are in that day's city, a travel day's meals in the city left or reached as the arrival
allows (:data:`~tripsmt.planner.encode.encoding.MEALS`), meals at the origin cost nothing;
every meal in a city is a different one of its restaurants. Parts it cannot read (a cost pair of
an unknown shape) count as zero, so an unfamiliar encoding gets weaker bounds, never wrong
ones; one it cannot read at all (UnsatChristmas's fixed prices) gets none (:meth:`build` is None).
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import z3

from tripsmt.planner.encode import dates
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.encode.encoding import MEALS, Encoding

INF = float("inf")
#: meals on a travel day
PER_DAY = len(MEALS)
SELF_DRIVING, OTHER = 1, 0


def new_city_meals(arrival_minute: int) -> range:
    """How many of a travel day's meals may be eaten in the city reached, given the arrival.

    The restaurant section's rule: meal m is in the new city when arriving before its
    ``new_before``, in the old one when arriving after its ``old_after``, and once in the new
    city never back - so the new-city meals are the last few of the day.
    """
    first_lo, first_hi = 0, PER_DAY  # index of the first meal in the new city
    for m, (_, new_before, old_after) in enumerate(MEALS):
        if arrival_minute < new_before:
            first_hi = min(first_hi, m)
        if arrival_minute > old_after:
            first_lo = max(first_lo, m + 1)
    if first_lo > first_hi:
        return range(0)
    return range(PER_DAY - first_hi, PER_DAY - first_lo + 1)


@dataclass(frozen=True)
class Skeleton:
    """A route (destination slot -> city) and the day of every leg (``days[j]`` for leg j)."""

    route: tuple[str, ...]
    days: tuple[int, ...]
    bound: int  # cents: no plan with this skeleton costs less


class CostBounds:
    """Per-skeleton lower bounds for one encoded problem (see the module docstring)."""

    def __init__(self, p: Encoding, excluded: set[int], travel_meals: bool, classes: bool,
                 cuisines: list[str]):
        self.p = p
        self.travel_meals = travel_meals
        self.k, self.d = p.k, p.days
        self.cities = list(p.v["candidates"])
        index = {c: i for i, c in enumerate(self.cities)}
        coef = _coefficients(p)
        # leg tables: G[j][class][(from slot city, to slot city, day)] = cents by new-city meals
        self.G: list[list[dict]] = [[{}, {}] for _ in range(self.k + 1)]
        for j, opts in enumerate(legs(p)):
            for o in opts:
                if o.var.get_id() in excluded:
                    continue
                meals = new_city_meals(o.arrival_minute) if travel_meals else range(PER_DAY + 1)
                cls = SELF_DRIVING if (classes and o.mode == "self-driving") else OTHER
                a = -1 if j == 0 else index[o.origin]
                b = -1 if j == self.k else index[o.destination]
                cost = coef.get(o.var.get_id(), 0)
                for day in ([o.day] if o.day is not None else self.leg_days(j)):
                    row = self.G[j][cls].setdefault((a, b, day), [INF] * (PER_DAY + 1))
                    for x in meals:
                        row[x] = min(row[x], cost)
        self.classes = (OTHER, SELF_DRIVING) if classes else (OTHER,)
        # the same rows by the city a leg leaves: out[j][class][a] = [(b, day, row), ...]
        self.out: list[list[dict]] = [[{}, {}] for _ in range(self.k + 1)]
        for j, by_class in enumerate(self.G):
            for cls, table in enumerate(by_class):
                for (a, b, day), row in table.items():
                    self.out[j][cls].setdefault(a, []).append((b, day, row))
        # city tables: S[c][n][x_in][x_out] = stay for n nights + the cheapest meals there
        stays = _stay_costs(p, excluded)
        max_nights = self.d - self.k
        self.stay = [[INF] + [stays(c, n) for n in range(1, max_nights + 1)] for c in self.cities]
        #: cuisines some meal of every plan serves; restaurants as (cents, mask of those served)
        self.cuisines = list(cuisines)
        self.restaurants = [
            sorted((coef.get(v.get_id(), 0), sum(1 << b for b, x in enumerate(self.cuisines) if x in r.cuisines))
                   for r, v in p.v["restaurants"][c])
            for c in self.cities
        ]
        self._covering: dict[int, list[list[float]]] = {}
        self.S = []
        for ci in range(len(self.cities)):
            prefix = list(itertools.accumulate((cents for cents, _ in self.restaurants[ci]), initial=0))
            by_nights: list = [None]
            for n in range(1, max_nights + 1):
                table = [[INF] * (PER_DAY + 1) for _ in range(PER_DAY + 1)]
                for x_in, x_out in itertools.product(range(PER_DAY + 1), repeat=2):
                    meals = self.meals(n, x_in, x_out)
                    if self.stay[ci][n] < INF and meals < len(prefix):
                        table[x_in][x_out] = self.stay[ci][n] + prefix[meals]
                by_nights.append(table)
            self.S.append(by_nights)
        self._completions()

    def meals(self, nights: int, x_in: int, x_out: int) -> int:
        """Meals in a city stayed in for ``nights``, reached with ``x_in`` of the arrival day's
        meals there and left with ``x_out`` of the departure day's in the next place."""
        return PER_DAY * (nights - 1) + ((x_in + PER_DAY - x_out) if self.travel_meals else 0)

    # ------------------------------------------------------------------ building
    @classmethod
    def build(cls, p: Encoding, excluded: set[int] = frozenset(), *, travel_meals: bool = True,
              classes: bool = True, cuisines: list[str] = ()) -> CostBounds | None:
        """Bounds for ``p``, or None when its encoding is not one these bounds can read.

        ``excluded``: ids of option / stay Bools false in every plan (root-level consequences);
        ``travel_meals``: whether travel-day meals are always eaten (no fallback may skip them);
        ``classes``: whether a self-driving trip is known to never fly or take a taxi;
        ``cuisines``: cuisines some meal of every plan is known to serve.
        """
        if p.costs or any(key not in p.v for key in ("candidates", "route", "leg_day", "stays", "restaurants")):
            return None
        if p.k < 1 or any(c < 0 for _, c in p.cost_pairs()):
            return None
        return cls(p, set(excluded), travel_meals, classes, list(cuisines))

    def leg_days(self, j: int) -> range:
        """Days on which leg j can happen (the first on day 0, the last on the last day)."""
        return dates.day_range(self.p, j)

    def _slot(self, c: int, nights: int):
        return self.S[c][nights] if 1 <= nights < len(self.S[c]) else None

    def _completions(self) -> None:
        """V[class][i][(city, day)][x]: the cheapest rest of the trip from arriving in slot i's
        city on ``day`` with x meals there that day (cities may repeat: a relaxation)."""
        k, width = self.k, PER_DAY + 1
        self.V = [[{} for _ in range(k)] for _ in range(2)]
        for cls in self.classes:
            for i in range(k - 1, -1, -1):
                cur = self.V[cls][i]
                for (a, b, day), g in self.G[i + 1][cls].items():
                    after = [g[y] for y in range(width)] if i == k - 1 else None
                    if after is None:
                        nxt = self.V[cls][i + 1].get((b, day))
                        if nxt is None:
                            continue
                        after = [g[y] + nxt[y] for y in range(width)]
                    if min(after) == INF:
                        continue
                    for t in self.leg_days(i):
                        table = self._slot(a, day - t)
                        if table is None:
                            continue
                        row = cur.setdefault((a, t), [INF] * width)
                        for x in range(width):
                            row[x] = min(row[x], min(table[x][y] + after[y] for y in range(width)))

    # ------------------------------------------------------------------ queries
    def skeletons(self, below: Callable[[], float] = lambda: INF) -> Iterator[Skeleton]:
        """Every skeleton whose bound is below ``below()`` (re-read as it falls), cheapest bound
        first; each once. A* over partial routes with the completions as the (exact, for
        routes that may repeat cities) estimate."""
        k, width = self.k, PER_DAY + 1
        heap: list = []
        tie = itertools.count()
        for cls in self.classes:
            for (_, b, day), g in self.G[0][cls].items():
                rest = self.V[cls][0].get((b, day))
                if rest is None:
                    continue
                for x in range(width):
                    if g[x] + rest[x] < INF:
                        heapq.heappush(heap, (g[x] + rest[x], next(tie), g[x], cls, (b,), (day,), x))
        seen: set = set()
        refined: set = set()
        while heap:
            f, _, spent, cls, route, days, x = heapq.heappop(heap)
            if f >= below():
                return
            i = len(route)
            if i > k:  # complete (route has the origin appended as a marker): x is None once refined
                key = (route[:k], days)
                if key in seen:
                    continue
                if x is not None and self.cuisines:
                    # the bound with the cuisines is dearer to compute: only for skeletons that get
                    # this far, then back into the queue at that (higher, still valid) bound
                    if key not in refined:
                        refined.add(key)
                        exact = self._bound(route[:k], days)
                        if exact < INF:
                            heapq.heappush(heap, (exact, next(tie), exact, cls, route, days, None))
                    continue
                seen.add(key)
                yield Skeleton(tuple(self.cities[c] for c in route[:k]), days, int(f))
                continue
            a, t = route[-1], days[-1]
            for b, day, g in self.out[i][cls].get(a, ()):
                if i < k and b in route:
                    continue
                table = self._slot(a, day - t)
                if table is None:
                    continue
                rest = self.V[cls][i].get((b, day)) if i < k else [0] * width
                if rest is None:
                    continue
                for y in range(width):
                    step = table[x][y] + g[y]
                    if step + rest[y] < INF:
                        heapq.heappush(heap, (spent + step + rest[y], next(tie), spent + step, cls,
                                              route + (b,), days + (day,), y))

    def bound_of(self, route: tuple[str, ...], days: tuple[int, ...]) -> float:
        """The bound of one skeleton (INF: no plan has it)."""
        index = {c: i for i, c in enumerate(self.cities)}
        return self._bound(tuple(index[c] for c in route), tuple(days))

    def _bound(self, cs: tuple[int, ...], days: tuple[int, ...]) -> float:
        """A skeleton's bound with the cuisines: each must be served in some city of the route.
        A DP over the slots with state (meals in the next city that day, cuisines covered)."""
        width, full = PER_DAY + 1, (1 << len(self.cuisines)) - 1
        places = [-1, *cs, -1]
        best = INF
        for cls in self.classes:
            g0 = self.G[0][cls].get((-1, places[1], days[0]))
            if g0 is None:
                continue
            f = {(x, 0): g0[x] for x in range(width) if g0[x] < INF}
            for i in range(self.k):
                c, nights = cs[i], days[i + 1] - days[i]
                g = self.G[i + 1][cls].get((places[i + 1], places[i + 2], days[i + 1]))
                if g is None or not 1 <= nights < len(self.stay[c]) or self.stay[c][nights] == INF:
                    f = {}
                    break
                covering, nxt = self._cover(c), {}
                for (x, done), spent in f.items():
                    for y in range(width):
                        q = self.meals(nights, x, y)
                        if g[y] == INF or q >= len(covering):
                            continue
                        row, rest = covering[q], full & ~done
                        part = rest
                        while True:  # every subset of the cuisines not yet covered
                            if row[part] < INF:
                                key = (y, done | part)
                                value = spent + self.stay[c][nights] + row[part] + g[y]
                                if value < nxt.get(key, INF):
                                    nxt[key] = value
                            if part == 0:
                                break
                            part = (part - 1) & rest
                f = nxt
            best = min(best, min((v for (_, done), v in f.items() if done == full), default=INF))
        return best

    def _cover(self, c: int) -> list[list[float]]:
        """table[q][T]: the cheapest q different restaurants of city c serving every cuisine of
        the bit mask T (a 0/1 knapsack over its restaurants, then the minimum over supersets)."""
        if c not in self._covering:
            full = 1 << len(self.cuisines)
            items = self.restaurants[c]
            most = min(len(items), PER_DAY * self.d)
            dp = [[INF] * full for _ in range(most + 1)]
            dp[0][0] = 0
            for cents, mask in items:
                for q in range(most - 1, -1, -1):
                    row, up = dp[q], dp[q + 1]
                    for m in range(full):
                        up[m | mask] = min(up[m | mask], row[m] + cents)
            for row in dp:  # served T: the cheapest choice serving T or more
                for bit in range(len(self.cuisines)):
                    for m in range(full):
                        if not m & (1 << bit):
                            row[m] = min(row[m], row[m | (1 << bit)])
            self._covering[c] = dp
        return self._covering[c]

    def skeleton_of(self, model: z3.ModelRef) -> tuple[tuple[str, ...], tuple[int, ...]]:
        """The route and leg days of the plan ``model`` describes."""
        def true(b) -> bool:
            return z3.is_true(model.eval(b, model_completion=True))

        route = tuple(next(c for ci, c in enumerate(self.cities) if true(self.p.v["route"][i][ci]))
                      for i in range(self.k))
        days = tuple(model.eval(t, model_completion=True).as_long() for t in self.p.v["leg_day"])
        return route, days


def _coefficients(p: Encoding) -> dict[int, int]:
    """Bool id -> cents, for the cost pairs whose Bool is a plain variable (options, restaurants)."""
    out: dict[int, int] = {}
    for b, c in p.cost_pairs():
        if z3.is_const(b):
            out[b.get_id()] = out.get(b.get_id(), 0) + c
    return out


def _stay_costs(p: Encoding, excluded: set[int]) -> Callable[[str, int], float]:
    """(city, nights) -> the cheapest usable stay for that many nights, read from the
    accommodation section's pairs ``(And(stay, nights == n), cents)``; 0 for every city when a
    pair has another shape (a weaker bound, never a wrong one)."""
    stay_of = {v.get_id(): (c, a) for c in p.v["candidates"] for a, v in p.v["stays"][c]}
    costs: dict[tuple[int, int], int] = {}
    for b, cents in p.pb_costs.get("accommodations", []):
        parsed = _stay_pair(b, stay_of)
        if parsed is None:
            return lambda city, nights: 0
        costs[parsed] = costs.get(parsed, 0) + cents

    def cheapest(city: str, nights: int) -> float:
        usable = [costs.get((v.get_id(), nights), 0) for a, v in p.v["stays"][city]
                  if v.get_id() not in excluded and a.minimum_nights <= nights]
        return min(usable, default=INF)

    return cheapest


def _stay_pair(b, stay_of) -> tuple[int, int] | None:
    if not (z3.is_and(b) and b.num_args() == 2):
        return None
    v, eq = b.arg(0), b.arg(1)
    if v.get_id() not in stay_of or not z3.is_eq(eq) or not z3.is_int_value(eq.arg(1)):
        return None
    return v.get_id(), eq.arg(1).as_long()
