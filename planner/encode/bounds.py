"""Lower bounds on a trip's cost, one per *skeleton* (the route and the day of every leg), for
proving a plan the best under an objective.

"Cost" here is the objective's value: the trip's price in cents (the default), its minutes on
the way, or any sum of (Bool, weight) pairs over the same options (:class:`CostBounds` takes the
pairs; ``tripsmt.planner.objective`` builds them).

Z3 finds cheap plans quickly, but proving that none is cheaper is another matter: the
pseudo-Boolean budget only counts what is already chosen, so the solver has to wander through
thousands of routes and day splits before the costs it cannot avoid add up. Given a skeleton,
though, a trip's cost splits into parts that are nearly independent, and each has an easy
minimum:

* **leg j** from place a to place b on day d: the cheapest option of that leg, among those
  allowing ``x`` meals in the city left and ``y`` in the city reached that day (the transport's
  times decide where a travel day's meals are eaten, :func:`timeline.meal_splits`), per transport
  class (a self-driving trip never flies or takes a taxi);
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
allows (:func:`~tripsmt.planner.encode.timeline.meal_splits`), meals at the origin cost nothing;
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

from tripsmt.planner.encode import dates, timeline
from tripsmt.planner.encode.legs import legs
from tripsmt.planner.encode.encoding import Encoding
from tripsmt.planner.rules import MEALS

INF = float("inf")
#: meals on a travel day
PER_DAY = len(MEALS)
#: meal counts 0 … PER_DAY
WIDTH = PER_DAY + 1
SELF_DRIVING, OTHER = 1, 0


def _grid() -> list[list[float]]:
    return [[INF] * WIDTH for _ in range(WIDTH)]


@dataclass(frozen=True)
class Skeleton:
    """A route (destination slot -> city) and the day of every leg (``days[j]`` for leg j)."""

    route: tuple[str, ...]
    days: tuple[int, ...]
    bound: int  # cents: no plan with this skeleton costs less


class CostBounds:
    """Per-skeleton lower bounds for one encoded problem (see the module docstring)."""

    def __init__(self, p: Encoding, excluded: set[int], travel_meals: bool, classes: bool,
                 cuisines: list[str], pairs: list | None = None):
        self.p = p
        self.travel_meals = travel_meals
        self.k, self.d = p.k, p.days
        self._leg_days: dict[int, range] = {}
        self.cities = list(p.v["candidates"])
        index = {c: i for i, c in enumerate(self.cities)}
        pairs = p.cost_pairs() if pairs is None else pairs
        coef = coefficients(p, pairs)
        # leg tables: G[j][class][(from slot city, to slot city, day)][x][y] = the least weight of
        # an option allowing x meals in the city left and y in the city reached that day
        self.G: list[list[dict]] = [[{}, {}] for _ in range(self.k + 1)]
        self.coef = coef
        #: attractions each city offers (one a day there: a feasibility bound, they cost nothing)
        self.sights = [len(p.v["attractions"][c]) if "attractions" in p.v else INF for c in self.cities]
        #: the options themselves, for bounds under caps: options[j][(a, b)] = [(option, class, splits)]
        self.options: list[dict] = [{} for _ in range(self.k + 1)]
        for j, opts in enumerate(legs(p)):
            days = self.leg_days(j)
            table = self.G[j]
            for o in opts:
                if o.vid in excluded:
                    continue
                sp = timeline.meal_splits(p.rules, o.depart_minute, o.arrival_minute, skipping=not travel_meals)
                cls = SELF_DRIVING if (classes and o.mode == "self-driving") else OTHER
                a = -1 if j == 0 else index[o.origin]
                b = -1 if j == self.k else index[o.destination]
                self.options[j].setdefault((a, b), []).append((o, cls, sp))
                cost = coef.get(o.vid, 0)
                rows = table[cls]
                for day in ((o.day,) if o.day is not None else days):
                    row = rows.get((a, b, day))
                    if row is None:
                        row = rows[(a, b, day)] = _grid()
                    for x, y in sp:
                        if cost < row[x][y]:
                            row[x][y] = cost
        self.classes = (OTHER, SELF_DRIVING) if classes else (OTHER,)
        # the same rows by the city a leg leaves: out[j][class][a] = [(b, day, row), ...]
        self.out: list[list[dict]] = [[{}, {}] for _ in range(self.k + 1)]
        for j, by_class in enumerate(self.G):
            for cls, table in enumerate(by_class):
                for (a, b, day), row in table.items():
                    self.out[j][cls].setdefault(a, []).append((b, day, row))
        # city tables: S[c][n][x_in][x_out] = stay for n nights + the cheapest meals there, reached
        # with x_in of the arrival day's meals there and left with x_out of the departure day's
        weights = _stay_weights(p, pairs)
        self.stay_weight = weights or {}
        max_nights = self.d - self.k
        #: the usable stays of each city: (Bool, minimum nights), not excluded by any rule
        self.stays = [[(v, a.minimum_nights) for a, v in p.v["stays"][c] if var_id(p, v) not in excluded]
                      for c in self.cities]
        self.stay = [[INF] + [min((self.stay_weight.get((var_id(p, v), n), 0) for v, least in self.stays[ci]
                                   if least <= n), default=INF) for n in range(1, max_nights + 1)]
                     for ci in range(len(self.cities))]
        #: cuisines some meal of every plan serves; restaurants as (cents, mask of those served)
        self.cuisines = list(cuisines)
        self.meal_items = [
            sorted(((coef.get(var_id(p, v), 0), sum(1 << b for b, x in enumerate(self.cuisines) if x in r.cuisines), v)
                    for r, v in p.v["restaurants"][c]), key=lambda t: t[0])  # stable: the encoder's order in a tie
            for c in self.cities
        ]
        self.restaurants = [sorted((w, mask) for w, mask, _ in items) for items in self.meal_items]
        self._covering: dict[int, list[list[float]]] = {}
        self.S = []
        for ci in range(len(self.cities)):
            prefix = list(itertools.accumulate((cents for cents, _ in self.restaurants[ci]), initial=0))
            by_nights: list = [None]
            for n in range(1, max_nights + 1):
                table = _grid()
                for x_in, x_out in itertools.product(range(WIDTH), repeat=2):
                    meals = self.meals(n, x_in, x_out)
                    if self.stay[ci][n] < INF and meals < len(prefix):
                        table[x_in][x_out] = self.stay[ci][n] + prefix[meals]
                by_nights.append(table)
            self.S.append(by_nights)
        self._completions()

    def meals(self, nights: int, x_in: int, x_out: int) -> int:
        """Meals in a city stayed in for ``nights``, reached with ``x_in`` of the arrival day's
        meals there and left with ``x_out`` of the departure day's meals still there."""
        return PER_DAY * (nights - 1) + x_in + x_out

    # ------------------------------------------------------------------ building
    @classmethod
    def build(cls, p: Encoding, excluded: set[int] = frozenset(), *, travel_meals: bool = True,
              classes: bool = True, cuisines: list[str] = (), pairs: list | None = None) -> CostBounds | None:
        """Bounds for ``p``, or None when its encoding is not one these bounds can read.

        ``excluded``: ids of option / stay Bools false in every plan (root-level consequences);
        ``travel_meals``: whether travel-day meals are always eaten when they can be (no fallback
        may skip them); ``classes``: whether a self-driving trip is known to never fly or take a
        taxi; ``cuisines``: cuisines some meal of every plan is known to serve; ``pairs``: the
        objective's (Bool, weight) pairs (default: the cost in cents).
        """
        pairs = p.cost_pairs() if pairs is None else pairs
        if p.costs or any(key not in p.v for key in ("candidates", "route", "leg_day", "stays", "restaurants")):
            return None
        if p.k < 1 or any(c < 0 for _, c in pairs):
            return None
        return cls(p, set(excluded), travel_meals, classes, list(cuisines), pairs)

    def leg_days(self, j: int) -> range:
        """Days on which leg j can happen (the first on day 0, the last on the last day)."""
        if j not in self._leg_days:
            self._leg_days[j] = dates.day_range(self.p, j)
        return self._leg_days[j]

    def _slot(self, c: int, nights: int):
        return self.S[c][nights] if 1 <= nights < len(self.S[c]) else None

    def _completions(self) -> None:
        """V[class][i][(city, day)][x]: the cheapest rest of the trip from arriving in slot i's
        city on ``day`` with x meals there that day (cities may repeat: a relaxation)."""
        k, width = self.k, WIDTH
        self.V = [[{} for _ in range(k)] for _ in range(2)]
        for cls in self.classes:
            for i in range(k - 1, -1, -1):
                cur = self.V[cls][i]
                # leaving[(a, day)][x]: the cheapest rest of the trip leaving a on day with x of
                # the day's meals still there, over every next city
                leaving: dict[tuple[int, int], list[float]] = {}
                for (a, b, day), g in self.G[i + 1][cls].items():
                    if i == k - 1:
                        after = [min(g[x]) for x in range(width)]
                    else:
                        nxt = self.V[cls][i + 1].get((b, day))
                        if nxt is None:
                            continue
                        after = [min(g[x][y] + nxt[y] for y in range(width)) for x in range(width)]
                    known = leaving.get((a, day))
                    leaving[a, day] = after if known is None else [min(u, v) for u, v in zip(known, after)]
                for (a, day), after in leaving.items():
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
    def skeletons(self, below: Callable[[], float] = lambda: INF,
                  refine: Callable[[tuple[int, ...], tuple[int, ...]], float] | None = None) -> Iterator[Skeleton]:
        """Every skeleton whose bound is below ``below()`` (re-read as it falls), cheapest bound
        first; each once. A* over partial routes with the completions as the (exact, for
        routes that may repeat cities) estimate. ``refine(city indices, days)``: a dearer, higher
        bound of a whole skeleton (default: with the cuisines, when there are any)."""
        k, width = self.k, WIDTH
        heap: list = []
        tie = itertools.count()
        for cls in self.classes:
            for (_, b, day), g in self.G[0][cls].items():
                rest = self.V[cls][0].get((b, day))
                if rest is None:
                    continue
                for x in range(width):
                    first = _arriving(g, x)
                    if first + rest[x] < INF:
                        heapq.heappush(heap, (first + rest[x], next(tie), first, cls, (b,), (day,), x))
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
                if x is not None and (self.cuisines or refine is not None):
                    # the refined bound is dearer to compute: only for skeletons that get this far,
                    # then back into the queue at that (higher, still valid) bound
                    if key not in refined:
                        refined.add(key)
                        exact = max(f, (refine or self._bound)(route[:k], days))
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
                    step = min(table[x][z] + g[z][y] for z in range(width))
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
        width, full = WIDTH, (1 << len(self.cuisines)) - 1
        places = [-1, *cs, -1]
        best = INF
        for cls in self.classes:
            g0 = self.G[0][cls].get((-1, places[1], days[0]))
            if g0 is None:
                continue
            f = {(x, 0): _arriving(g0, x) for x in range(width) if _arriving(g0, x) < INF}
            for i in range(self.k):
                c, nights = cs[i], days[i + 1] - days[i]
                g = self.G[i + 1][cls].get((places[i + 1], places[i + 2], days[i + 1]))
                if g is None or not 1 <= nights < len(self.stay[c]) or self.stay[c][nights] == INF:
                    f = {}
                    break
                covering, nxt = self._cover(c), {}
                for (x, done), spent in f.items():
                    for z, y in itertools.product(range(width), repeat=2):
                        q = self.meals(nights, x, z)
                        if g[z][y] == INF or q >= len(covering):
                            continue
                        row, rest = covering[q], full & ~done
                        part = rest
                        while True:  # every subset of the cuisines not yet covered
                            if row[part] < INF:
                                key = (y, done | part)
                                value = spent + self.stay[c][nights] + row[part] + g[z][y]
                                if value < nxt.get(key, INF):
                                    nxt[key] = value
                            if part == 0:
                                break
                            part = (part - 1) & rest
                f = nxt
            best = min(best, min((v for (_, done), v in f.items() if done == full), default=INF))
        return best

    def bound_within(self, route: tuple[str, ...], days: tuple[int, ...],
                     caps: list[tuple[CostBounds, int]] = ()) -> tuple[float, list[z3.BoolRef]]:
        """This measure's bound for one skeleton among the plans whose other measures stay within
        ``caps`` ((their bounds, their cap)), and a *witness*: the leg options and stays of a plan
        that would meet it (a hint for the solver, which must still find the plan).

        The same dynamic programme as :meth:`bound_of`, over the skeleton's leg options one by one
        rather than their minima, carrying each capped measure's least sum so far (its stays and
        meals at their own least: a relaxation, the same restaurants serve every measure) and
        dropping a partial plan past a cap. INF: no plan of the skeleton fits."""
        index = {c: i for i, c in enumerate(self.cities)}
        cs = tuple(index[c] for c in route)
        full = (1 << len(self.cuisines)) - 1
        places = [-1, *cs, -1]
        others = [b for b, _ in caps]
        limits = [v for _, v in caps]
        tables = [self] + others
        best, witness = INF, []
        for cls in self.classes:
            def opts(j: int, cls: int = cls):
                return [(o, sp, self._sight_choices(o), self.coef.get(o.vid, 0), tuple(b.coef.get(o.vid, 0) for b in others))
                        for o, c, sp in self.options[j].get((places[j], places[j + 1]), ())
                        if c == cls and o.day in (None, days[j])]

            # state (meals in the city reached that day, whether its sight is there, cuisines
            # served, capped sums) -> value, and how it was reached: back[state] = (previous
            # state, the leg's option)
            f: dict[tuple, float] = {}
            back: list[dict[tuple, tuple]] = [{}]
            for o, sp, sights, w, ws in opts(0):
                if all(a <= v for a, v in zip(ws, limits)):
                    for (_, y), (_, there) in itertools.product(sp, sights):
                        key = (y, there, 0, ws)
                        if w < f.get(key, INF):
                            f[key] = w
                            back[0][key] = (None, o, 0, 0)
            for i in range(self.k):
                c, nights = cs[i], days[i + 1] - days[i]
                if any(not 1 <= nights < len(b.stay[c]) or b.stay[c][nights] == INF for b in tables):
                    return INF, []
                covers = [b._cover(c) for b in tables]
                nxt: dict[tuple, float] = {}
                step: dict[tuple, tuple] = {}
                leg = opts(i + 1)
                for state, spent in f.items():
                    x, seen, done, sums = state
                    rest = full & ~done
                    for o, sp, sights, w, ws in leg:
                        for (z, y), (before, there) in itertools.product(sp, sights):
                            q = self.meals(nights, x, z)
                            if any(q >= len(cover) for cover in covers) or nights - 1 + seen + before > self.sights[c]:
                                continue
                            part = rest
                            while True:  # every subset of the cuisines not yet covered
                                here = [b.stay[c][nights] + cover[q][part] for b, cover in zip(tables, covers)]
                                if here[0] < INF:
                                    total = tuple(a + h + wo for a, h, wo in zip(sums, here[1:], ws))
                                    if all(t <= v for t, v in zip(total, limits)):
                                        key = (y, there, done | part, total)
                                        value = spent + here[0] + w
                                        if value < nxt.get(key, INF):
                                            nxt[key] = value
                                            step[key] = (state, o, q, part)
                                if part == 0:
                                    break
                                part = (part - 1) & rest
                f = _pareto(nxt)
                back.append(step)
                if not f:
                    break
            done_states = [(v, key) for key, v in f.items() if key[2] == full]
            if done_states and min(done_states)[0] < best:
                best, key = min(done_states)
                chosen = []
                for j in range(self.k, -1, -1):
                    key, o, q, part = back[j][key]
                    chosen.append(o.var)
                    if j > 0:  # the city before leg j: its stay and its meals
                        i = j - 1
                        chosen.append(self._stay_choice(cs[i], days[i + 1] - days[i], others))
                        chosen += self._meal_choice(cs[i], q, part)
                witness = chosen
        return best, [v for v in witness if v is not None]

    def _meal_choice(self, c: int, q: int, part: int) -> list[z3.BoolRef]:
        """The restaurants of city c a plan with q meals there serving the cuisines ``part`` would
        use at this measure's least (for the witness): the cheapest serving each cuisine, then the
        cheapest others; none when that choice is not the least."""
        items = self.meal_items[c]  # (weight, mask, Bool), cheapest first, in the encoder's order
        picked: list[int] = []
        for bit in range(len(self.cuisines)):
            if part & (1 << bit) and not any(items[n][1] & (1 << bit) for n in picked):
                serving = [n for n, (_, mask, _) in enumerate(items) if mask & (1 << bit) and n not in picked]
                if not serving:
                    return []
                picked.append(serving[0])
        picked += [n for n in range(len(items)) if n not in picked][: max(0, q - len(picked))]
        if len(picked) != q or sum(items[n][0] for n in picked) != self._cover(c)[q][part]:
            return []
        return [items[n][2] for n in picked]

    def _sight_choices(self, o) -> list[tuple[int, int]]:
        """Where an option lets its day's sight be: (1, 0) in the city left, (0, 1) in the city
        reached, (0, 0) on the way - or anywhere, or nowhere, when a fallback may skip it."""
        where = o.where[timeline.ITEMS.index("attraction")] if o.where else frozenset({timeline.OLD, timeline.NEW})
        out = [(int(place == timeline.OLD), int(place == timeline.NEW)) for place in sorted(where)] or [(0, 0)]
        if not self.travel_meals and (0, 0) not in out:
            out.append((0, 0))
        return out

    def _stay_choice(self, c: int, nights: int, others: list[CostBounds]):
        """The usable stay of city c for ``nights`` least by this measure, then by the others."""
        usable = [(tuple(b.stay_weight.get((var_id(self.p, v), nights), 0) for b in [self, *others]), n, v)
                  for n, (v, least) in enumerate(self.stays[c]) if least <= nights]
        return min(usable, key=lambda t: t[:2])[2] if usable else None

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


def _pareto(states: dict[tuple, float]) -> dict[tuple, float]:
    """Of the states (meals there, its sight there, cuisines served, capped sums) -> value, those
    no other state with the same meals and sight and at least the same cuisines beats in every
    sum and in the value."""
    by_meals: dict[tuple, list] = {}
    for key, _ in sorted(states.items(), key=lambda kv: kv[1]):
        *where, done, sums = key
        kept = by_meals.setdefault(tuple(where), [])
        if not any(d | done == d and all(a <= b for a, b in zip(s, sums)) for d, s in kept):
            kept.append((done, sums))
        else:
            del states[key]
    return states


def _arriving(g: list[list[float]], y: int) -> float:
    """The first leg's least weight reaching the first city with y meals there (the meals left
    at the origin are not planned: any number of them)."""
    return min(g[x][y] for x in range(WIDTH))


def var_id(p: Encoding, v) -> int:
    """Z3's id of the variable ``v`` of ``p``, read once (``get_id`` through the Python layer is
    slow, and the bounds look up every option and restaurant for every measure)."""
    cache = p.v.setdefault("_var_ids", {})
    hit = cache.get(id(v))
    if hit is None:
        hit = cache[id(v)] = (v.get_id(), v)  # v kept alive with its id
    return hit[0]


def _pair_info(p: Encoding, b) -> tuple[int | None, tuple[int, int] | None, bool]:
    """(the Bool's id when it is a plain variable, (stay id, nights) when it is a stay pair, whether
    it is either): read once per Bool of an encoding (reading Z3 terms is the slow part of
    building bounds, and every measure's pairs share the same Bools)."""
    cache = p.v.setdefault("_pair_info", {})
    hit = cache.get(id(b))
    if hit is not None:
        return hit[0]
    ctx, ast = b.ctx_ref(), b.as_ast()
    if z3.Z3_get_ast_kind(ctx, ast) == z3.Z3_APP_AST and z3.Z3_get_app_num_args(ctx, z3.Z3_to_app(ctx, ast)) == 0:
        info = (z3.Z3_get_ast_id(ctx, ast), None, True)  # a plain variable (pairs hold no constants)
    else:
        stay_of = p.v.setdefault("_stay_ids", {var_id(p, v) for c in p.v["candidates"] for _, v in p.v["stays"][c]})
        parsed = _stay_pair(b, stay_of)
        info = (None, parsed, parsed is not None)
    cache[id(b)] = (info, b)  # b kept alive with its id
    return info


def coefficients(p: Encoding, pairs) -> dict[int, int]:
    """Bool id -> weight, for the pairs whose Bool is a plain variable (options, restaurants)."""
    out: dict[int, int] = {}
    for b, c in pairs:
        const, _, _ = _pair_info(p, b)
        if const is not None:
            out[const] = out.get(const, 0) + c
    return out


def _stay_weights(p: Encoding, pairs) -> dict[tuple[int, int], int] | None:
    """(stay id, nights) -> weight, read from the pairs ``(And(stay, nights == n), weight)`` (the
    accommodation section's form); None when a pair that is not a plain variable has another shape
    (every stay then counts 0: a weaker bound, never a wrong one)."""
    costs: dict[tuple[int, int], int] = {}
    for b, cents in pairs:
        const, parsed, known = _pair_info(p, b)
        if const is not None:
            continue
        if not known:
            return None
        costs[parsed] = costs.get(parsed, 0) + cents
    return costs


def _stay_pair(b, stay_of) -> tuple[int, int] | None:
    if not (z3.is_and(b) and b.num_args() == 2):
        return None
    v, eq = b.arg(0), b.arg(1)
    if v.get_id() not in stay_of or not z3.is_eq(eq) or not z3.is_int_value(eq.arg(1)):
        return None
    return v.get_id(), eq.arg(1).as_long()
