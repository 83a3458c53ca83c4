"""Dates, spans, lengths and the year rule (planner/extract/dates.py)."""

from __future__ import annotations

import datetime as dt

import pytest
from tripsmt.planner.extract.dates import DateContext, find_dates, find_length
from tripsmt.planner.extract.text import Text

D = dt.date
TODAY = D(2026, 1, 10)
#: a database with dated flights in March 2022 (TravelPlanner's), and one with a weekly schedule (the demo)
DATED = DateContext(TODAY, (D(2022, 3, 1), D(2022, 3, 31)))
WEEKLY = DateContext(TODAY, None)


@pytest.mark.parametrize(
    "text, start, end",
    [
        ("March 3rd to 7th, 2022", D(2022, 3, 3), D(2022, 3, 7)),
        ("from the 8th to the 10th of March, 2022", D(2022, 3, 8), D(2022, 3, 10)),
        ("Mar 3-7 2022", D(2022, 3, 3), D(2022, 3, 7)),
        ("march 4 through march 6, 2022", D(2022, 3, 4), D(2022, 3, 6)),
        ("Mar 12 - Mar 18 2022", D(2022, 3, 12), D(2022, 3, 18)),
        ("March 30 – April 1, 2026", D(2026, 3, 30), D(2026, 4, 1)),
        ("December 30 to January 2, 2027", D(2026, 12, 30), D(2027, 1, 2)),
        ("8-10 March 2022", D(2022, 3, 8), D(2022, 3, 10)),
        ("between the 14th and the 18th of March 2022", D(2022, 3, 14), D(2022, 3, 18)),
        ("the 3rd through the 5th of March 2026", D(2026, 3, 3), D(2026, 3, 5)),
        ("3/22/2022-3/24/2022", D(2022, 3, 22), D(2022, 3, 24)),
        ("2022-03-07 to 2022-03-09", D(2022, 3, 7), D(2022, 3, 9)),
        ("14.03.2022 – 16.03.2022", D(2022, 3, 14), D(2022, 3, 16)),
        ("14/03/2026 to 16/03/2026", D(2026, 3, 14), D(2026, 3, 16)),
        ("in March: the 6th to the 8th, 2026", D(2026, 3, 6), D(2026, 3, 8)),
        ("3 days in March 2022 (the 14th to the 16th)", D(2022, 3, 14), D(2022, 3, 16)),
        ("leaving on 17 April 2026 and coming back on the 19th", D(2026, 4, 17), D(2026, 4, 19)),
        ("The trip will begin on March 8th and conclude on March 14th, 2022", D(2022, 3, 8), D(2022, 3, 14)),
        ("March 3 2022 – March 5 2022", D(2022, 3, 3), D(2022, 3, 5)),
    ],
)
def test_spans(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end)
    assert not r.year_default


@pytest.mark.parametrize(
    "text, start",
    [
        ("starting March 3, 2022 for five days", D(2022, 3, 3)),
        ("3 days from 2022-03-18", D(2022, 3, 18)),
        ("starting the fifth of March 2022", D(2022, 3, 5)),
        ("leaving on the 2nd of March 2022", D(2022, 3, 2)),
        ("from May 4, 2026", D(2026, 5, 4)),
        ("beginning 14 March 2026", D(2026, 3, 14)),
        ("3/11/22", D(2022, 3, 11)),
        ("for a week in March 2022 (from the 5th)", D(2022, 3, 5)),
        ("Friday, April 10, 2026", D(2026, 4, 10)),
    ],
)
def test_single_dates(text, start):
    r = find_dates(Text(text), DATED)
    assert r.start == start and r.end is None


def test_a_missing_year_comes_from_the_databases_flight_dates_with_a_note_not_a_flag():
    # the database's flights lie in one year: that year is assumed and said, not asked on every request
    r = find_dates(Text("Mar 3-7"), DATED)
    assert (r.start, r.end) == (D(2022, 3, 3), D(2022, 3, 7))
    assert r.year_default and not r.uncertain and "2022" in r.notes[0]
    # over two years of flights the year is a guess to confirm
    two_years = DateContext(TODAY, (D(2022, 12, 1), D(2023, 1, 31)))
    assert find_dates(Text("Mar 3-7"), two_years).uncertain


def test_a_stated_year_the_database_does_not_cover_is_kept_aside():
    r = find_dates(Text("March 10-12, 2021"), DATED)
    assert r.outside == 2021 and not r.year_default
    assert find_dates(Text("March 10-12, 2022"), DATED).outside is None
    assert find_dates(Text("March 10-12, 2026"), WEEKLY).outside is None  # a weekly schedule: any year


def test_a_missing_year_without_dated_flights_is_the_next_such_date_from_today():
    assert find_dates(Text("from apr 3"), WEEKLY).start == D(2026, 4, 3)
    assert find_dates(Text("January 5 to 7"), WEEKLY).start == D(2027, 1, 5)  # already past on 2026-01-10
    r = find_dates(Text("March 9"), WEEKLY)
    assert r.year_default and r.uncertain


def test_next_weekday_is_the_first_after_today_and_uncertain():
    r = find_dates(Text("starting next Friday"), WEEKLY)
    assert r.start == D(2026, 1, 16) and r.uncertain


def test_day_month_order():
    # only the day-first reading gives a short span
    r = find_dates(Text("05/03/2022 to 07/03/2022"), WEEKLY)
    assert (r.start, r.end) == (D(2022, 3, 5), D(2022, 3, 7))
    # only the month-first reading lies in the database's flight dates: settled, not a guess
    r = find_dates(Text("3/11/2022"), DATED)
    assert r.start == D(2022, 3, 11) and not r.uncertain
    # nothing settles it: month first (American), marked uncertain
    r = find_dates(Text("4/2/2026"), WEEKLY)
    assert r.start == D(2026, 4, 2) and r.uncertain
    assert not find_dates(Text("3/3/2022"), WEEKLY).uncertain  # both orders agree


@pytest.mark.parametrize("text", ["mid-March", "next month", "we may 2 people", "for 3 days", "in early March 2022",
                                  "a budget of $1,500"])
def test_no_date(text):
    assert find_dates(Text(text), DATED) is None


@pytest.mark.parametrize(
    "text, days, uncertain",
    [
        ("a 5-day trip", 5, False), ("five days", 5, False), ("seven-day", 7, False), ("3 day trp", 3, False),
        ("a week-long trip", 7, False), ("for a week", 7, False), ("one-week solo trip", 7, False),
        ("4 nights", 5, True), ("7 days, or a 5-day trip", 7, True),
        ("a week from Boston to Texas", 7, False), ("two weeks from Denver", 14, False),
    ],
)
def test_lengths(text, days, uncertain):
    r, _, _ = find_length(Text(text))
    assert r.days == days and r.uncertain is uncertain


def test_next_week_and_weekend_give_no_length():
    assert find_length(Text("next week"))[0] is None
    assert find_length(Text("leaving a week from Friday"))[0] is None  # a date, not a length
    assert find_length(Text("a week from today"))[0] is None
    r, notes, _ = find_length(Text("a long weekend in Denver"))
    assert r is None and "weekend" in notes[0]


@pytest.mark.parametrize(
    "text, start, end",
    [
        # lists of days
        ("the 15th, 16th and 17th of March", D(2022, 3, 15), D(2022, 3, 17)),
        ("March 16, 17 and 18", D(2022, 3, 16), D(2022, 3, 18)),
        ("mar 25 26 27 28", D(2022, 3, 25), D(2022, 3, 28)),
        ("3/7 3/8", D(2022, 3, 7), D(2022, 3, 8)),
        # spans with weekdays, and a day that takes the start's month
        ("Thursday the 24th to Saturday the 26th of March", D(2022, 3, 24), D(2022, 3, 26)),
        ("Sunday the 20th of March until Thursday the 24th: Newark", D(2022, 3, 20), D(2022, 3, 24)),
        ("Friday 4 to Monday 7 March", D(2022, 3, 4), D(2022, 3, 7)),
        ("Arriving Friday March 11, leaving Tuesday March 15: Boston", D(2022, 3, 11), D(2022, 3, 15)),
        ("3/10 thru 3/12", D(2022, 3, 10), D(2022, 3, 12)),
    ],
)
def test_lists_of_days_and_weekday_spans(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end)


def test_a_relative_span_and_this_month():
    today = DateContext(D(2022, 3, 8), (D(2022, 3, 1), D(2022, 3, 31)))  # a Tuesday
    r = find_dates(Text("tomorrow thru saturday"), today)
    assert (r.start, r.end) == (D(2022, 3, 9), D(2022, 3, 12)) and r.uncertain
    r = find_dates(Text("the 11th to the 13th of this month"), today)
    assert (r.start, r.end) == (D(2022, 3, 11), D(2022, 3, 13))


def test_a_week_from_a_day_and_a_span_without_a_month():
    r, _, _ = find_length(Text("for a week from the 13th of March"))
    assert r.days == 7
    r, _, _ = find_length(Text("Pittsburgh to Cleveland, the 5th-7th"))
    assert r.days == 3 and "no month" in r.note
    assert find_dates(Text("Pittsburgh to Cleveland, the 5th-7th"), DATED) is None
