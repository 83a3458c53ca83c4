"""tripsmt.planner.clock: dates, times of day, durations."""

from __future__ import annotations

import datetime as dt

import pytest

from tripsmt.planner.clock import hhmm, is_iso_date, iso_date, minute_of_day, parse_duration_minutes


def test_iso_date_is_strict():
    assert iso_date("2022-03-16") == dt.date(2022, 3, 16) and iso_date(" 2022-03-16 ") == dt.date(2022, 3, 16)
    for bad in ["20220316", "2022-W11-3", "2022-3-16", "2022-02-30", "16/03/2022", "", None, 20220316, ["x"]]:
        with pytest.raises(ValueError):
            iso_date(bad)
        assert not is_iso_date(bad)


def test_times_of_day():
    assert minute_of_day("8:05") == 485 and minute_of_day(" 23:59 ") == 1439 and minute_of_day("24:00") == 1440
    for bad in ["25:00", "8:60", "8h05", "", None]:
        with pytest.raises(ValueError):
            minute_of_day(bad)
    assert hhmm(485) == "08:05" and hhmm(1440 + 5) == "00:05" and hhmm(-5) == "23:55"


def test_durations():
    assert parse_duration_minutes("10 hours 55 mins") == 655
    assert parse_duration_minutes("1 day 3 hours") == 27 * 60
    assert parse_duration_minutes("0 hours 47 minutes") == 47 and parse_duration_minutes("6hr45min") == 405
    for bad in ["", "   ", "soon", None]:
        with pytest.raises(ValueError):
            parse_duration_minutes(bad)
