"""tripsmt.planner.limits: every number and date read one way, with its bounds."""

from __future__ import annotations

import math

import pytest

from tripsmt.planner import limits
from tripsmt.planner.errors import SpecError


@pytest.mark.parametrize("value, expected", [(3, 3), (3.0, 3), ("3", 3), (" 7 ", 7), ("-2", -2)])
def test_whole_reads_integers(value, expected):
    assert limits.whole(value, "days", -10, 10) == expected


@pytest.mark.parametrize("value, needle", [
    ("3²", "must be an integer"), ("٣", "must be an integer"), ("３", "must be an integer"), (True, "must be an integer"),
    (3.5, "must be an integer"), (math.inf, "must be an integer"), ("9" * 2000, "must be an integer"),
    (10**2000, "between 1 and 30, got a 2001-digit number"), (0, "between 1 and 30"), ("", "must be an integer"),
])
def test_whole_refuses(value, needle):
    with pytest.raises(SpecError, match=needle):
        limits.whole(value, "days", 1, 30)


@pytest.mark.parametrize("value, expected", [(1500, 1500.0), ("$1,500", 1500.0), ("1500.5", 1500.5), ("1e3", 1000.0)])
def test_amount_reads_money(value, expected):
    assert limits.amount(value, "budget", 0, 1e9, money=True) == expected


@pytest.mark.parametrize("value, needle", [
    (1e308, "between"), (math.inf, "finite"), (math.nan, "finite"), ("1e999", "finite"), (10**400, "finite"),
    ("three", "must be a number"), (None, "must be a number"), (-5, "between"),
])
def test_amount_refuses(value, needle):
    with pytest.raises(SpecError, match=needle):
        limits.amount(value, "budget", 0, 1e9, money=True)


@pytest.mark.parametrize("text, needle", [
    ("9999-12-31", "year must be between"), ("0001-01-01", "year must be between"), ("2022-02-30", "not a valid"),
    ("２０２２-03-01", "not a valid"), ("20220301", "not a valid"), (5, "not a valid"),
])
def test_trip_date_refuses(text, needle):
    with pytest.raises(SpecError, match=needle):
        limits.trip_date(text)
    assert limits.trip_date("2022-03-01").isoformat() == "2022-03-01"


def test_request_text_is_bounded():
    assert limits.request_text("3 days") == "3 days"
    with pytest.raises(SpecError, match="reads at most 2,000"):
        limits.request_text("9" * 100_000)
