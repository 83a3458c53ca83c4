"""The step->code API (tripsmt.planner.tools.paper) on the tiny fixture databases.

The end-to-end tests execute a program written in the shape of the paper's per-section code
(destination, dates, transportation, flights, driving, restaurants, attractions, accommodations,
budget) against ``toolbox(db)``, as the sandbox runs generated code.
"""

from __future__ import annotations

import math
from fractions import Fraction

import pytest
import z3

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import TripsmtError
from tripsmt.planner.tools import (
    TOOLBOX_NAMES,
    ToolError,
    api_docs,
    convert_to_int,
    get_arrivals_list,
    get_city_list,
    toolbox,
)

DATES3 = ["2022-03-01", "2022-03-02", "2022-03-03"]
DATES5 = [f"2022-03-0{i}" for i in range(1, 6)]


@pytest.fixture(scope="module")
def tb(tiny_db):
    return toolbox(TravelDB(tiny_db))


def value(term, *constraints):
    """The value of ``term`` in a model of ``constraints`` (a Python number, bool or str)."""
    s = z3.Solver()
    s.add(*constraints)
    assert s.check() == z3.sat
    v = s.model().eval(term, model_completion=True)
    if z3.is_int_value(v):
        return v.as_long()
    if z3.is_rational_value(v):
        f = v.as_fraction()
        return int(f) if f.denominator == 1 else f
    if z3.is_true(v) or z3.is_false(v):
        return z3.is_true(v)
    if z3.is_string_value(v):
        return v.as_string()
    raise AssertionError(f"not a constant: {v}")


# --------------------------------------------------------------------------- namespace
def test_toolbox_namespace_is_exactly_the_paper_names(tb, tiny_db):
    assert set(tb) == set(TOOLBOX_NAMES)
    assert set(toolbox(tiny_db)) == set(TOOLBOX_NAMES)  # a path works too
    for name, obj in tb.items():
        assert not isinstance(obj, type(math)), name
        assert not hasattr(obj, "db") and not hasattr(obj, "conn"), name


def test_tool_error_is_a_tripsmt_error_and_a_value_error(tb):
    with pytest.raises(ToolError) as exc:
        tb["FlightSearch"].run("Alpah", "Beta", "2022-03-01")
    assert isinstance(exc.value, TripsmtError) and isinstance(exc.value, ValueError)
    assert "unknown city 'Alpah'" in str(exc.value) and "'Alpha'" in str(exc.value)


# --------------------------------------------------------------------------- CitySearch
def test_city_search_lists_connected_cities_first(tb):
    # Beta has flights and drives both ways; Gamma's only drive to Alpha is multi-day; Delta nothing
    assert tb["CitySearch"].run("Eastland", "Alpha", DATES3) == ["Beta", "Delta", "Gamma"]
    assert tb["CitySearch"].run("eastland", "Alpha") == ["Beta", "Delta", "Gamma"]
    assert tb["CitySearch"].run("Westland", "Alpha", DATES3) == ["Alpha"]  # the caller removes the origin


def test_city_search_orders_by_both_ways_then_one_way(multi_db):
    cs = toolbox(TravelDB(multi_db))["CitySearch"]
    # Beta: flight out only; Gamma: flight back only -> both one-way, alphabetical
    assert cs.run("Eastland", "Alpha", DATES5) == ["Beta", "Gamma"]


def test_city_search_errors(tb):
    with pytest.raises(ToolError, match="unknown state 'Eastlnd'.*'Eastland'"):
        tb["CitySearch"].run("Eastlnd", "Alpha", DATES3)
    with pytest.raises(ToolError, match="is a city, not a state"):
        tb["CitySearch"].run("Beta", "Alpha", DATES3)
    with pytest.raises(ToolError, match="ISO date"):
        tb["CitySearch"].run("Eastland", "Alpha", ["March 1"])


# --------------------------------------------------------------------------- FlightSearch
def test_flight_search_run(tb):
    rows = tb["FlightSearch"].run("Alpha", "Beta", "2022-03-01")
    assert [r["FlightNumber"] for r in rows] == ["F002", "F001"]
    assert rows[0]["Price"] == 60 and rows[0]["ArrTime"] == "20:30" and rows[0]["FlightDate"] == "2022-03-01"
    assert rows[0]["Nonstop"] is True  # TravelPlanner's rows are single direct flights
    assert tb["FlightSearch"].run("Alpha", "Beta", "2022-03-02") == []
    with pytest.raises(ToolError, match="ISO date"):
        tb["FlightSearch"].run("Alpha", "Beta", "03/01/2022")


def test_flight_get_info_concrete(tb):
    fs = tb["FlightSearch"]
    info = fs.run_for_all_cities_and_dates("Alpha", ["Beta"], ["Beta"], DATES3)
    assert [f.flight_number for f in info.options("Alpha", "Beta", 0)] == ["F002", "F001"]
    assert info.flight("Beta", "Alpha", "2022-03-03", 0).flight_number == "F003"
    prices, n = fs.get_info(info, "Alpha", "Beta", 0, "Price")
    assert value(n) == 2
    assert [value(fs.get_info_for_index(prices, i)) for i in (-1, 0, 1, 2)] == [0, 60, 100, 0]
    arr, _ = fs.get_info(info, "Alpha", "Beta", "2022-03-01", "ArrTime")
    assert value(fs.get_info_for_index(arr, 0)) == Fraction(41, 2)  # 20:30
    dep, _ = fs.get_info(info, "Alpha", "Beta", 0, "deptime")  # keys are case- and underscore-blind
    assert value(dep[1]) == 8
    dur, _ = fs.get_info(info, "Alpha", "Beta", 0, "Duration")
    assert value(fs.get_info_for_index(dur, 0)) == Fraction(3, 2)
    _, none = fs.get_info(info, "Alpha", "Beta", 1, "Price")  # no flight on 03-02
    assert value(none) == 0
    _, back = fs.get_info(info, "Beta", "Alpha", 2, "Price")
    assert value(back) == 1


def test_flight_get_info_with_z3_terms(tb):
    fs = tb["FlightSearch"]
    cities = ["Delta", "Beta", "Gamma"]
    info = fs.run_for_all_cities_and_dates("Alpha", cities, ["Beta", "Gamma"], DATES3)
    city, day, idx = z3.Int("city_0"), z3.Int("day"), z3.Int("idx")
    prices, n = fs.get_info(info, "Alpha", city, day, "Price")
    price = fs.get_info_for_index(prices, idx)
    assert value(n, city == 1, day == 0) == 2
    assert value(price, city == 1, day == 0, idx == 1) == 100
    assert value(n, city == 1, day == 1) == 0
    assert value(n, city == 2, day == 0) == 0  # nothing flies to Gamma
    assert value(price, city == 1, day == 0, idx == -1) == 0
    # the solver picks the flight: cheapest under 80 is F002 at index 0
    s = z3.Solver()
    s.add(city == 1, day == 0, idx >= 0, idx < n, price < 80)
    assert s.check() == z3.sat and s.model()[idx].as_long() == 0
    # -1 names the origin for transport tools (get_city_list writes the origin as -1)
    _, back = fs.get_info(info, city, z3.IntVal(-1), day, "Price")
    assert value(back, city == 1, day == 2) == 1


def test_flight_get_info_errors(tb):
    fs = tb["FlightSearch"]
    info = fs.run_for_all_cities_and_dates("Alpha", ["Beta", "Gamma"], ["Beta"], DATES3)
    with pytest.raises(ToolError, match="unknown key 'Cost_total'.*'Price'"):
        fs.get_info(info, "Alpha", "Beta", 0, "Cost_total")
    with pytest.raises(ToolError, match="not covered by this info"):
        fs.get_info(info, "Alpha", "Gamma", 0, "Price")
    with pytest.raises(ToolError, match="not among the selected"):
        fs.get_info(info, "Alpha", 1, 0, "Price")
    with pytest.raises(ToolError, match="outside"):
        fs.get_info(info, "Alpha", "Beta", 7, "Price")
    with pytest.raises(ToolError, match="not in the cities list"):
        fs.run_for_all_cities_and_dates("Alpha", ["Beta"], ["Gamma"], DATES3)
    with pytest.raises(ToolError, match="unknown city"):
        fs.run_for_all_cities_and_dates("Alpha", ["Bta"], ["Bta"], DATES3)
    with pytest.raises(ToolError, match="run_for_all_cities_and_dates"):
        fs.get_info({}, "Alpha", "Beta", 0, "Price")
    with pytest.raises(ToolError, match="values returned by FlightSearch.get_info"):
        fs.get_info_for_index([60, 100], 0)
    prices, _ = fs.get_info(info, "Alpha", "Beta", 0, "Price")
    with pytest.raises(ToolError, match="cannot be looped over"):
        list(prices)


def test_flight_strings_nonstop_and_next_day(xmas_db):
    fs = toolbox(TravelDB(xmas_db))["FlightSearch"]
    dates = ["2023-12-24", "2023-12-25"]  # a Sunday and a Monday: weekly schedule
    info = fs.run_for_all_cities_and_dates("Paris", ["London", "Dubai"], ["London", "Dubai"], dates)
    c0, c1, d, i = z3.Ints("c0 c1 d i")
    airlines, n = fs.get_info(info, c0, c1, d, "Airline")
    assert value(n, c0 == 0, c1 == 1, d == 0) == 2
    term = fs.get_info_for_index(airlines, i)
    picked = [value(term, c0 == 0, c1 == 1, d == 0, i == k) for k in (0, 1)]
    assert sorted(picked) == ["Emirates", "Turkish Airlines"]  # cheapest first: TK3 (300+60) then EK4
    assert picked[0] == "Turkish Airlines"
    # string terms compare with Python strings, and check_exists takes a list of accepted values
    assert value(term == "Emirates", c0 == 0, c1 == 1, d == 0, i == 1) is True
    ok = fs.check_exists(["Emirates", "Qatar Airways"], airlines, i)
    assert value(ok, c0 == 0, c1 == 1, d == 0, i == 1) is True
    assert value(ok, c0 == 0, c1 == 1, d == 0, i == 0) is False
    assert value(ok, c0 == 0, c1 == 1, d == 0, i == -1) is False
    nonstop, _ = fs.get_info(info, "London", "Dubai", 0, "Nonstop")
    assert [value(fs.get_info_for_index(nonstop, k)) for k in (0, 1, -1)] == [False, True, False]
    arr, _ = fs.get_info(info, "London", "Dubai", 0, "ArrTime")
    assert value(fs.get_info_for_index(arr, 1)) == Fraction(24 * 60 + 6 * 60 + 50, 60)  # 06:50 next day
    prices, _ = fs.get_info(info, "Paris", "London", 1, "Price")  # Monday: weekday 0 price
    assert [value(prices[k]) for k in (0, 1)] == [100, 120]
    with pytest.raises(ToolError, match="check_exists"):
        rules, _ = fs.get_info(info, "Paris", "London", 1, "FlightNumber")
        fs.check_exists(3, rules, 0)


# --------------------------------------------------------------------------- DistanceSearch
def test_distance_search(tb):
    ds = tb["DistanceSearch"]
    run = ds.run("Alpha", "Beta")
    assert run["Distance"] == 900 and run["SelfDrivingCost"] == 45 and run["TaxiCost"] == 900
    assert ds.run("Gamma", "Alpha") is None  # multi-day drive is not usable
    assert ds.run("Alpha", "Delta") is None
    info = ds.run_for_all_cities("Alpha", ["Beta", "Gamma"], ["Beta", "Gamma"])
    assert info.route("Beta", "Gamma").distance_km == 100 and info.route("Gamma", "Alpha") is None
    c0, c1 = z3.Ints("c0 c1")
    dist, n = ds.get_info(info, "Alpha", c0, "Distance")
    assert (value(dist, c0 == 0), value(n, c0 == 0)) == (900, 1)
    assert (value(dist, c0 == 1), value(n, c0 == 1)) == (0, 0)  # Alpha -> Gamma: no route
    dur, _ = ds.get_info(info, c0, c1, "Duration")
    assert value(dur, c0 == 0, c1 == 1) == Fraction(13, 12)  # 1 hour 5 mins
    _, back = ds.get_info(info, c1, "Alpha", "Distance")
    assert value(back, c1 == 1) == 0  # Gamma -> Alpha is multi-day
    taxi, _ = ds.get_info(info, c0, -1, "TaxiCost")
    assert value(taxi, c0 == 0) == 905
    with pytest.raises(ToolError, match="unknown key 'Km'.*'Distance'"):
        ds.get_info(info, "Alpha", "Beta", "Km")


# --------------------------------------------------------------------------- places
def test_attraction_search(tb):
    at = tb["AttractionSearch"]
    assert len(at.run("Beta")) == 4 and at.run("Delta") == []
    info = at.run_for_all_cities(["Beta", "Gamma", "Delta"], ["Beta", "Delta"])
    where = z3.Int("where")
    n = at.get_info(info, where)
    assert value(n, where == 0) == 4
    assert value(n, where == 2) == 0  # Delta: selected, but it has no attraction
    assert value(n, where == -1) == 0
    assert value(at.get_info(info, -1)) == 0
    assert value(at.get_info(info, "Beta")) == 4
    names, m = at.get_info(info, where, "Name")
    assert value(at.get_info_for_index(names, 0), where == 0) == "Beta Museum 0"
    with pytest.raises(ToolError, match="not among the selected"):
        at.get_info(info, 1)


def test_restaurant_search(tb):
    rs = tb["RestaurantSearch"]
    assert [r["Price"] for r in rs.run("Beta")] == [10, 15, 20, 25, 30, 40]
    price_info, cuisine_info = rs.run_for_all_cities(["Beta", "Gamma"], ["Beta", "Gamma"])
    where, idx = z3.Ints("where idx")
    prices, n = rs.get_info(price_info, where, "Price")
    assert value(n, where == 1) == 6 and value(n, where == -1) == 0
    assert value(rs.get_info_for_index(prices, idx), where == 0, idx == 1) == 15
    assert value(rs.get_info_for_index(prices, idx), where == -1, idx == -1) == 0
    cuisines, _ = rs.get_info(cuisine_info, where, "Cuisines")
    italian = rs.check_exists("Italian", cuisines, idx)
    s = z3.Solver()
    s.add(where == 0, idx >= 0, idx < n, italian)
    assert s.check() == z3.sat and s.model()[idx].as_long() == 4  # "Italian, Pizza" costs 30: 5th cheapest
    assert value(rs.check_exists("italian", cuisines, 4), where == 0) is True  # case-blind
    assert value(rs.check_exists("Italian", cuisines, idx), where == -1, idx == -1) is False
    assert value(rs.check_exists("Mediterranean", cuisines, idx), where == 0, idx == 0) is False
    # either object answers every key
    same, _ = rs.get_info(cuisine_info, "Beta", "Price")
    assert value(same[5]) == 40
    with pytest.raises(ToolError, match="check_exists"):
        rs.get_info_for_index(cuisines, 0)
    with pytest.raises(ToolError, match="unknown key"):
        rs.get_info(price_info, where, "Stars")


def test_accommodation_search(tb):
    acc = tb["AccommodationSearch"]
    assert [a["Name"] for a in acc.run("Beta")] == ["Beta Bunk", "Beta Room", "Beta Loft"]
    info, constraints = acc.run_for_all_cities(["Beta", "Gamma"], ["Beta", "Gamma"])
    assert [a.name for a in info.options("Beta")] == ["Beta Bunk", "Beta Room", "Beta Loft"]
    city, idx = z3.Ints("city idx")
    prices, n = acc.get_info(info, city, "Price")
    assert value(n, city == 0) == 3 and value(n, city == 1) == 1
    assert [value(prices[i], city == 0) for i in range(3)] == [20, 50, 200]
    occ, _ = acc.get_info(info, city, "Maximum_occupancy")
    nights, _ = acc.get_info(info, city, "minimum_nights")
    assert [value(nights[i], city == 0) for i in range(3)] == [5, 2, 1]
    rooms = convert_to_int(z3.RealVal(3) / acc.get_info_for_index(occ, idx))
    assert [value(rooms, city == 0, idx == i) for i in range(3)] == [2, 3, 1]  # ceil(3/2), 3/1, ceil(3/4)
    types, _ = acc.get_info(constraints, city, "Room_types")
    assert value(acc.get_info_for_index(types, 1), city == 0) == "Private room"
    entire = acc.check_exists("Entire home/apt", types, idx)
    assert [value(entire, city == 0, idx == i) for i in range(3)] == [False, False, True]
    not_shared = acc.check_exists("not shared room", types, idx)  # the spec's wording works too
    assert [value(not_shared, city == 0, idx == i) for i in range(3)] == [False, True, True]
    rules, _ = acc.get_info(constraints, city, "House_rules")
    no_parties = acc.check_exists("No parties", rules, idx)
    assert [value(no_parties, city == 0, idx == i) for i in range(3)] == [False, True, False]
    assert value(acc.check_exists("No visitors", rules, 0), city == 1) is True
    with pytest.raises(ToolError, match="'No parties'"):
        acc.check_exists("parties", rules, idx)


# --------------------------------------------------------------------------- helpers
def test_get_city_list():
    assert [value(t) for t in get_city_list([0], 3, [0, 2])] == [-1, 0, 0, -1]
    c = z3.Ints("c0 c1")
    d = z3.Ints("d0 d1 d2")
    cl = get_city_list(c, 5, d)
    assert len(cl) == 6
    fixed = [c[0] == 3, c[1] == 7, d[0] == 0, d[1] == 2, d[2] == 4]
    # start of day 0 at home; days 1-2 start in city 0; days 3-4 in city 1; back home after day 4
    assert [value(t, *fixed) for t in cl] == [-1, 3, 3, 7, 7, -1]
    with pytest.raises(ToolError, match="2 cities need 3 departure dates"):
        get_city_list(c, 5, d[:2])


def test_get_arrivals_list():
    d = z3.Ints("d0 d1 d2")
    arrivals = get_arrivals_list([z3.RealVal(9.5), z3.RealVal(13), 22], 5, d)
    fixed = [d[0] == 0, d[1] == 3, d[2] == 4]
    assert [value(a, *fixed) for a in arrivals] == [Fraction(19, 2), -1, -1, 13, 22]
    assert [value(a) for a in get_arrivals_list([20.5, 13.5], 3, [0, 2])] == [Fraction(41, 2), -1, Fraction(27, 2)]
    # the paper's attraction rule picks the right city on every day
    cl = get_city_list([0], 3, [0, 2])
    arr = get_arrivals_list([20.5, 13.5], 3, [0, 2])
    assert [value(z3.If(arr[i] > 18, cl[i], cl[i + 1])) for i in range(3)] == [-1, 0, -1]
    with pytest.raises(ToolError, match="one per transportation"):
        get_arrivals_list([1, 2], 3, d)


def test_convert_to_int_is_a_ceiling():
    assert value(convert_to_int(2.5)) == 3 and value(convert_to_int(3)) == 3 and value(convert_to_int(-2.5)) == -2
    x = z3.Real("x")
    up = convert_to_int(x)
    assert [value(up, x == v) for v in (2, 2.5, 0.1, -0.5, -3)] == [2, 3, 1, 0, -3]
    i = z3.Int("i")
    assert convert_to_int(i) is i
    occ = z3.If(i == 0, z3.IntVal(4), z3.If(i == 1, z3.IntVal(1), z3.IntVal(2)))
    rooms = convert_to_int(z3.RealVal(3) / occ)
    assert not any(a.decl().kind() == z3.Z3_OP_TO_INT for a in _subterms(rooms))  # pushed into the If
    assert [value(rooms, i == k) for k in (0, 1, 2)] == [1, 3, 2]
    with pytest.raises(ToolError):
        convert_to_int(True)


def _subterms(t):
    yield t
    for ch in t.children():
        yield from _subterms(ch)


def test_api_docs_cover_every_call_with_an_example():
    docs = api_docs()
    for name in TOOLBOX_NAMES[:6]:
        assert f"{name}.run" in docs
    for key in ("FlightSearch.run_for_all_cities_and_dates", "FlightSearch.get_info", "FlightSearch.get_info_for_index",
                "DistanceSearch.get_info", "RestaurantSearch.check_exists", "AccommodationSearch.check_exists",
                "AttractionSearch.get_info", "get_arrivals_list", "get_city_list", "convert_to_int"):
        assert key in docs and "Example:" in docs[key], key
    assert docs["FlightSearch.get_info"].startswith("FlightSearch.get_info(flight_info, from_term, to_term, date_term, key)")
    assert all("``" not in d for d in docs.values())


PAPER_STYLE = r"""
k = len(selected)
n_trans = k + 1
days = len(query_json['date'])
people = query_json['people_number']
s = SolverClass()
variables = {}

# Destination cities: pin each city variable to its position in `cities`
variables['city'] = [Int('city_' + str(i)) for i in range(k)]
for i, name in enumerate(selected):
    s.assert_and_track(variables['city'][i] == cities.index(name), 'visit city in cities list ' + str(i))

# Departure dates: day 0 first, the last day last, strictly increasing in between
variables['departure_dates'] = [Int('departure_dates_transportation_' + str(i)) for i in range(n_trans)]
dd = variables['departure_dates']
s.assert_and_track(dd[0] == 0, 'travel start date')
s.assert_and_track(dd[-1] == days - 1, 'travel end date')
for i in range(1, n_trans):
    s.assert_and_track(dd[i] > dd[i - 1], 'valid travel date ' + str(i))

# Transportation methods: one per leg; no self-driving once a flight or a taxi is taken
for m in ('flight', 'self-driving', 'taxi'):
    variables[m] = [Bool(m + '_travel_' + str(i)) for i in range(n_trans)]
for i in range(n_trans):
    f, d, t = variables['flight'][i], variables['self-driving'][i], variables['taxi'][i]
    s.assert_and_track(Or(f, d, t), 'some transportation for leg ' + str(i))
    s.assert_and_track(Not(Or(And(f, d), And(f, t), And(d, t))), 'one transportation for leg ' + str(i))
s.assert_and_track(Implies(Or(*(variables['flight'] + variables['taxi'])), Not(Or(*variables['self-driving']))),
                   'no self-driving if taken flight or taxi')
if only_flights:
    for i in range(n_trans):
        s.assert_and_track(variables['flight'][i], 'flight for transportation ' + str(i))

# Flights
ends = [origin] + variables['city'] + [origin]
flight_info = FlightSearch.run_for_all_cities_and_dates(origin, cities, selected, query_json['date'])
variables['flight_index'] = [Int('flight_{}_index'.format(i)) for i in range(n_trans)]
flight_price, flight_arrtime = [], []
for i in range(n_trans):
    prices, n = FlightSearch.get_info(flight_info, ends[i], ends[i + 1], dd[i], 'Price')
    idx = variables['flight_index'][i]
    s.assert_and_track(Implies(variables['flight'][i], And(idx >= 0, idx < n)), 'valid flight index for flight ' + str(i))
    s.assert_and_track(Implies(Not(variables['flight'][i]), idx == -1), 'no flight index for flight ' + str(i))
    flight_price.append(people * FlightSearch.get_info_for_index(prices, idx))
    arr, _ = FlightSearch.get_info(flight_info, ends[i], ends[i + 1], dd[i], 'ArrTime')
    flight_arrtime.append(FlightSearch.get_info_for_index(arr, idx))

# Driving
driving_info = DistanceSearch.run_for_all_cities(origin, cities, selected)
self_driving_price, taxi_price, driving_arrtime = [], [], []
for i in range(n_trans):
    dist, n = DistanceSearch.get_info(driving_info, ends[i], ends[i + 1], 'Distance')
    s.assert_and_track(Implies(Or(variables['self-driving'][i], variables['taxi'][i]), n > 0),
                       'driving is possible for transportation ' + str(i))
    self_driving_price.append(0.05 * dist * math.ceil(people / 5))
    taxi_price.append(dist * math.ceil(people / 4))
    duration, _ = DistanceSearch.get_info(driving_info, ends[i], ends[i + 1], 'Duration')
    driving_arrtime.append(duration)

# Restaurants
arrives = get_arrivals_list([If(variables['flight'][i], flight_arrtime[i], driving_arrtime[i]) for i in range(n_trans)],
                            days, dd)
city_list = get_city_list(variables['city'], days, dd)
restaurant_price, restaurant_cuisines = RestaurantSearch.run_for_all_cities(cities, selected)
variables['restaurant_in_which_city'] = [Int('restaurant_' + str(i)) for i in range(3 * days)]
thresholds = {0: (10, 5), 1: (15, 10), 2: (22, 17)}  # meal: (arrive after -> old city, arrive before -> new city)
for i, where in enumerate(variables['restaurant_in_which_city']):
    day, meal = i // 3, i % 3
    late, early = thresholds[meal]
    s.assert_and_track(Or(where == city_list[day], where == city_list[day + 1]), 'eat in which city ' + str(i))
    s.assert_and_track(Implies(arrives[day] > late, where == city_list[day]), 'eat before leaving ' + str(i))
    s.assert_and_track(Implies(arrives[day] < early, where == city_list[day + 1]), 'eat after arriving ' + str(i))
variables['restaurant_index'] = [Int('restaurant_{}_index'.format(i)) for i in range(3 * days)]
all_restaurant_price = 0
for i, idx in enumerate(variables['restaurant_index']):
    where = variables['restaurant_in_which_city'][i]
    prices, n = RestaurantSearch.get_info(restaurant_price, where, 'Price')
    s.assert_and_track(Implies(where != -1, And(idx >= 0, idx < n)), 'valid restaurant index ' + str(i))
    s.assert_and_track(Implies(where == -1, idx == -1), 'no restaurant at the origin ' + str(i))
    for j in range(i):
        s.assert_and_track(Implies(And(where != -1, where == variables['restaurant_in_which_city'][j]),
                                   idx != variables['restaurant_index'][j]), 'non repeating restaurant index {} {}'.format(i, j))
    all_restaurant_price += people * If(where != -1, RestaurantSearch.get_info_for_index(prices, idx), 0)
for cuisine in query_json['local_constraint'].get('cuisine') or []:
    count = 0
    for i, idx in enumerate(variables['restaurant_index']):
        cuisines, _ = RestaurantSearch.get_info(restaurant_cuisines, variables['restaurant_in_which_city'][i], 'Cuisines')
        count += If(RestaurantSearch.check_exists(cuisine, cuisines, idx), 1, 0)
    s.assert_and_track(count > 0, cuisine + ' type restaurant is visited')

# Attractions
attraction_info = AttractionSearch.run_for_all_cities(cities, selected)
variables['attraction_in_which_city'] = [Int('attraction_' + str(i)) for i in range(days)]
variables['attraction_index'] = [Int('attraction_{}_index'.format(i)) for i in range(days)]
for i, where in enumerate(variables['attraction_in_which_city']):
    s.assert_and_track(where == If(arrives[i] > 18, city_list[i], city_list[i + 1]), 'attraction in which city ' + str(i))
    idx = variables['attraction_index'][i]
    n = AttractionSearch.get_info(attraction_info, where)
    s.assert_and_track(Implies(where != -1, And(idx >= 0, idx < n)), 'valid attraction index ' + str(i))
    s.assert_and_track(Implies(where == -1, idx == -1), 'no attraction at the origin ' + str(i))
    for j in range(i):
        s.assert_and_track(Implies(And(where != -1, where == variables['attraction_in_which_city'][j]),
                                   idx != variables['attraction_index'][j]), 'non repeating attraction index {} {}'.format(i, j))

# Accommodations
accommodation_info, accommodation_constraints = AccommodationSearch.run_for_all_cities(cities, selected)
variables['accommodation_index'] = [Int('accommodation_{}_index'.format(i)) for i in range(k)]
all_accommodation_price = 0
for i, idx in enumerate(variables['accommodation_index']):
    city = variables['city'][i]
    prices, n = AccommodationSearch.get_info(accommodation_info, city, 'Price')
    s.assert_and_track(And(idx >= 0, idx < n), 'valid accommodation index ' + str(i))
    occupancy, _ = AccommodationSearch.get_info(accommodation_info, city, 'Maximum_occupancy')
    num_room = convert_to_int(RealVal(people) / AccommodationSearch.get_info_for_index(occupancy, idx))
    nights = dd[i + 1] - dd[i]
    all_accommodation_price += nights * num_room * AccommodationSearch.get_info_for_index(prices, idx)
    minimum, _ = AccommodationSearch.get_info(accommodation_info, city, 'Minimum_nights')
    s.assert_and_track(AccommodationSearch.get_info_for_index(minimum, idx) <= nights, 'minimum nights satisfied ' + str(i))
    if room_type:
        types, _ = AccommodationSearch.get_info(accommodation_constraints, city, 'Room_types')
        s.assert_and_track(AccommodationSearch.check_exists(room_type, types, idx) == True,
                           room_type + ' type accommodation visited ' + str(i))
    if house_rule:
        rules, _ = AccommodationSearch.get_info(accommodation_constraints, city, 'House_rules')
        s.assert_and_track(AccommodationSearch.check_exists(house_rule, rules, idx) == False,
                           house_rule + ' rule accommodation not visited ' + str(i))

# Budget
variables['budget_limit'] = RealVal(query_json['budget'])
spent = 0
for i in range(n_trans):
    spent += If(variables['flight'][i], flight_price[i],
                If(variables['self-driving'][i], self_driving_price[i], If(variables['taxi'][i], taxi_price[i], 10000)))
spent += all_restaurant_price
spent += all_accommodation_price
s.assert_and_track(spent <= variables['budget_limit'], 'budget enough')
result = s.check()
"""


def run_paper_style(db_path, origin, cities, selected, dates, budget, *, people=1, only_flights=False,
                    solver="Solver", minimize=False, room_type=None, house_rule=None, cuisine=None):
    ns = {n: getattr(z3, n) for n in dir(z3) if not n.startswith("_")}
    ns.update(toolbox(TravelDB(db_path)))
    ns.update(
        math=math, origin=origin, cities=cities, selected=selected, only_flights=only_flights,
        room_type=room_type, house_rule=house_rule, SolverClass=getattr(z3, solver),
        query_json={"date": dates, "people_number": people, "budget": budget,
                    "local_constraint": {"cuisine": cuisine}},
    )
    code = PAPER_STYLE
    if minimize:
        code = code.replace("result = s.check()", "s.minimize(spent)\nresult = s.check()")
    exec(code, ns)
    return ns


def model_ints(ns, name):
    m = ns["s"].model()
    return [m.eval(v, model_completion=True).as_long() for v in ns["variables"][name]]


def test_paper_style_budget_forces_the_cheap_late_flight(tiny_db):
    ns = run_paper_style(tiny_db, "Alpha", ["Beta"], ["Beta"], DATES3, 350, only_flights=True)
    assert ns["result"] == z3.sat
    idx = model_ints(ns, "flight_index")
    info = ns["flight_info"]
    assert info.flight("Alpha", "Beta", 0, idx[0]).flight_number == "F002"
    assert info.flight("Beta", "Alpha", 2, idx[1]).flight_number == "F003"
    m = ns["s"].model()
    assert m.eval(ns["flight_price"][0]).as_fraction() == 60
    # arriving 20:30, the first day's breakfast, lunch and attraction are at home (-1); dinner
    # (before 22:00) may be either side, whichever model Z3 finds
    assert model_ints(ns, "restaurant_in_which_city")[:2] == [-1, -1]
    assert model_ints(ns, "attraction_in_which_city")[0] == -1
    stay = model_ints(ns, "accommodation_index")[0]
    assert ns["accommodation_info"].option("Beta", stay).name == "Beta Room"  # 2 nights, the bunk needs 5


def test_paper_style_optimize_finds_the_cheapest_plan(tiny_db):
    ns = run_paper_style(tiny_db, "Alpha", ["Beta"], ["Beta"], DATES3, 5000, only_flights=True,
                         solver="Optimize", minimize=True)
    assert ns["result"] == z3.sat
    # F002 60 + F003 80 + four meals in Beta (10+15+20+25) + Beta Room 2 nights x 50
    assert ns["s"].model().eval(ns["spent"]).as_fraction() == 310


def test_paper_style_budget_too_low_is_unsat_with_the_budget_in_the_core(tiny_db):
    ns = run_paper_style(tiny_db, "Alpha", ["Beta"], ["Beta"], DATES3, 300, only_flights=True)
    assert ns["result"] == z3.unsat
    core = {str(c) for c in ns["s"].unsat_core()}
    assert "budget enough" in core
    # with driving allowed, self-driving both ways fits the same budget
    ns = run_paper_style(tiny_db, "Alpha", ["Beta"], ["Beta"], DATES3, 300)
    assert ns["result"] == z3.sat
    m = ns["s"].model()
    assert all(z3.is_true(m.eval(v)) for v in ns["variables"]["self-driving"])


def test_paper_style_multi_city(multi_db):
    cities = toolbox(TravelDB(multi_db))["CitySearch"].run("Eastland", "Alpha", DATES5)
    results = {}
    for order in (["Beta", "Gamma"], ["Gamma", "Beta"]):
        ns = run_paper_style(multi_db, "Alpha", cities, order, DATES5, 2000, cuisine=["Italian", "Mexican"],
                             room_type="entire room", house_rule="No parties")
        results[tuple(order)] = ns
    good = results[("Beta", "Gamma")]
    assert good["result"] == z3.sat
    m = good["s"].model()
    dates = model_ints(good, "departure_dates")
    assert dates[0] == 0 and 0 < dates[1] < 4 and dates[2] == 4
    assert [z3.is_true(m.eval(v)) for v in good["variables"]["flight"]] == [True, False, True]
    assert z3.is_true(m.eval(good["variables"]["taxi"][1]))  # no self-driving once flights are taken
    fi = model_ints(good, "flight_index")
    assert good["flight_info"].flight("Alpha", "Beta", 0, fi[0]).flight_number == "M001"
    assert good["flight_info"].flight("Gamma", "Alpha", 4, fi[2]).flight_number == "M002"
    bad = results[("Gamma", "Beta")]
    assert bad["result"] == z3.unsat
    core = {str(c) for c in bad["s"].unsat_core()}
    # Gamma first has no way in from Alpha (no flight, the drive takes more than a day). Which
    # of the equivalent cores Z3 returns depends on term order, so check what it must contain:
    # the fixed visiting order and a transport constraint
    assert any(c.startswith("visit city in cities list") for c in core), core
    transport = ("valid flight index", "driving is possible", "some transportation", "flight for transportation",
                 "one transportation", "no self-driving")
    assert any(c.startswith(transport) for c in core), core


def test_city_search_prefers_flights_among_drivable_cities(tmp_path):
    from tripsmt.planner.db.writer import Writer

    with Writer(tmp_path / "c.sqlite", kind="fixture", source="test") as w:
        w.states(["S", "T"])
        w.cities([{"name": "Home", "state": "S"}] + [{"name": n, "state": "T"} for n in ("Ay", "Bee", "Cee", "Dee")])
        w.flights([{"flight_number": "X1", "origin": "Home", "destination": "Cee", "date": "2022-03-01",
                    "dep_time": "08:00", "arr_time": "09:00", "price": 50},
                   {"flight_number": "X2", "origin": "Cee", "destination": "Home", "date": "2022-03-03",
                    "dep_time": "08:00", "arr_time": "09:00", "price": 50},
                   {"flight_number": "X3", "origin": "Home", "destination": "Dee", "date": "2022-03-01",
                    "dep_time": "08:00", "arr_time": "09:00", "price": 50}])
        w.driving([{"origin": a, "destination": b, "duration": "3 hours", "distance_km": 300.0}
                   for a, b in [("Home", "Ay"), ("Ay", "Home"), ("Home", "Bee"), ("Home", "Dee"), ("Dee", "Home")]])
        w.finish()
    cs = toolbox(tmp_path / "c.sqlite")["CitySearch"]
    # both ways: Cee (2 flight ways), Dee (1), Ay (0); then Bee (one way); the date window matters
    assert cs.run("T", "Home", DATES3) == ["Cee", "Dee", "Ay", "Bee"]
    assert cs.run("T", "Home", ["2022-03-02"]) == ["Ay", "Dee", "Bee", "Cee"]
