"""The verifier's own reading of plan text, pinned to the official scorer's behaviour."""

from __future__ import annotations

import pytest

from tripsmt.planner.verify.parse import (
    attraction_items,
    day_places,
    flight_number,
    from_to,
    mode_of,
    name_city,
    read_leg,
    sandbox_mode,
    strip_state,
)


@pytest.mark.parametrize(
    "text,expected",
    [
        ("from St. Petersburg to Rockford", ("St. Petersburg", "Rockford")),
        ("Flight Number: F1, from A to B, Departure Time: 10:00", ("A", "B")),
        ("from Toledo to Toronto", ("Toledo", "Toronto")),
        ("from A  to B ,x", ("A", "B ")),  # B keeps its trailing space, as the official regex does
        ("from Minneapolis(Minnesota) to Duluth(Minnesota)", ("Minneapolis(Minnesota)", "Duluth(Minnesota)")),
        ("Self-driving from A to B", ("A", "B")),
        ("Rockford", None),
        ("from Rockford", None),
        ("to A from B", None),
    ],
)
def test_from_to(text, expected):
    assert from_to(text) == expected


@pytest.mark.parametrize(
    "text,expected",
    [
        ("Minneapolis(Minnesota)", "Minneapolis"),
        ("Minneapolis (Minnesota)", "Minneapolis "),  # not stripped: "Minneapolis " is no city
        ("Rockford", "Rockford"),
        ("A(B", "A(B"),
        ("A(B)(C)", "A"),
    ],
)
def test_strip_state(text, expected):
    assert strip_state(text) == expected


@pytest.mark.parametrize(
    "text,expected",
    [
        ("Coco Bambu, Rockford", ("Coco Bambu", "Rockford")),
        ("Peaceful, beautiful home away, Dallas", ("Peaceful, beautiful home away", "Dallas")),
        ("X, Helena(Montana)", ("X", "Helena")),
        ("X,Helena", ("X", "Helena")),
        (", Rockford", ("", "Rockford")),  # the empty name matches every row of the city
        ("X, ", ("X", "")),
        ("X,", None),
        ("no comma", None),
        ("line one\nName, City", ("Name", "City")),
    ],
)
def test_name_city(text, expected):
    assert name_city(text) == expected


def test_attraction_items_drop_the_last_piece():
    assert attraction_items("A, X;B, X;") == ["A, X", "B, X"]
    assert attraction_items("A, X;B, X") == ["A, X"]
    assert attraction_items("A, X") == []
    assert attraction_items("A, X; B, X;") == ["A, X", " B, X"]


def test_modes():
    assert mode_of("Flight Number: F1, by taxi") == "Taxi"
    assert mode_of("Self-driving, and a flight") == "Self-driving"
    assert mode_of("FLIGHT") == "Flight"
    assert mode_of("bus") is None
    assert sandbox_mode("Flight Number: F1, by taxi") == "Flight"
    assert sandbox_mode("taxi") == "Taxi"


def test_flight_number():
    assert flight_number("Flight Number: F3573659, from A to B") == "F3573659"
    assert flight_number("Flight Number: F1") == "F1"
    assert flight_number("flight number: F1, from A to B") is None  # the official split is case-sensitive


def test_day_places_is_a_string_on_non_travel_days():
    assert day_places("from A to B(S)") == ["A", "B"]
    assert day_places("Rockford(Illinois)") == "Rockford"


def test_read_leg():
    leg = read_leg(
        "Flight Number: UC0010, from Paris to London, Departure Time: 8:00, Arrival Time: 09:00, Airline: Air France"
    )
    assert (leg.mode, leg.number, leg.origin, leg.destination) == ("Flight", "UC0010", "Paris", "London")
    assert (leg.dep_time, leg.arr_time, leg.airline) == ("08:00", "09:00", "Air France")
    d = read_leg("Self-driving, from A to B(S), duration: 10 hours 55 mins, distance: 1,144 km, cost: 57")
    assert (d.mode, d.destination, d.duration, d.distance_km, d.cost) == ("Self-driving", "B", "10 hours 55 mins", 1144, 57)
    assert read_leg("-", "from X to Y").origin == "X"
