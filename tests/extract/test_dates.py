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
        ("4 nights", 5, False), ("7 days, or a 5-day trip", 7, True),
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
    assert (r.start, r.end) == (D(2022, 3, 9), D(2022, 3, 12)) and not r.uncertain  # today is known: no guess
    r = find_dates(Text("the 11th to the 13th of this month"), today)
    assert (r.start, r.end) == (D(2022, 3, 11), D(2022, 3, 13))


def test_a_week_from_a_day_and_a_span_without_a_month():
    r, _, _ = find_length(Text("for a week from the 13th of March"))
    assert r.days == 7
    r, _, _ = find_length(Text("Pittsburgh to Cleveland, the 5th-7th"))
    assert r.days == 3 and "no month" in r.note
    assert find_dates(Text("Pittsburgh to Cleveland, the 5th-7th"), DATED) is None


# ---------------------------------------------------------------- classes of phrasing (round 2)
# Each class was written down with other ways people say the same thing before the corpus was
# read for more; the examples here are ours.

@pytest.mark.parametrize(
    "text",
    ["denver to reno march 7-10, 2 ppl, 2000", "leaving 3/7, two of us, 2000 total-ish",
     "3/4-3/6 4 girls 2000", "Mar 12-14, 1900 for everything", "march 3 to 5, 2000"],
)
def test_a_number_that_is_no_plausible_year_is_no_year(text):
    # a trip is not planned for 2000: beside a date such a number is an amount, and the date keeps the rule's year
    r = find_dates(Text(text), DATED)
    assert r.start.year == 2022 and r.outside is None and r.year_default
    assert "2000" not in Text(text).quote_span(r.span) and "1900" not in Text(text).quote_span(r.span)


def test_a_plausible_other_year_is_still_a_year():
    assert find_dates(Text("march 3-5, 2023"), DATED).outside == 2023
    assert find_dates(Text("March 3rd 2021 to the 5th"), DATED).outside == 2021
    # a year four years before today, in a database with a weekly schedule, is the year written
    assert find_dates(Text("March 16-18 2022"), WEEKLY).start == D(2022, 3, 16)


@pytest.mark.parametrize("text, month", [("dec 20-23", 12), ("oct 14-16", 10), ("sept 30-oct 2", 9),
                                         ("January 3 to 5", 1)])
def test_a_month_without_a_year_is_in_the_year_the_database_covers(text, month):
    r = find_dates(Text(text), DATED)  # flights in March 2022 only: December is December 2022, not 2021
    assert r.start == D(2022, month, r.start.day) and not r.uncertain


@pytest.mark.parametrize(
    "text, today, start, end",
    [
        ("tmrw thru sunday", D(2022, 3, 17), D(2022, 3, 18), D(2022, 3, 20)),
        ("2morrow to tues", D(2022, 3, 17), D(2022, 3, 18), D(2022, 3, 22)),
        ("this fri-sun", D(2022, 3, 7), D(2022, 3, 11), D(2022, 3, 13)),
        ("this coming thurs to sat", D(2022, 3, 10), D(2022, 3, 17), D(2022, 3, 19)),
        ("mon-fri next week", D(2022, 3, 2), D(2022, 3, 7), D(2022, 3, 11)),
        ("next week, tuesday to thursday", D(2022, 3, 2), D(2022, 3, 8), D(2022, 3, 10)),
    ],
)
def test_relative_spans(text, today, start, end):
    r = find_dates(Text(text), DateContext(today, (D(2022, 3, 1), D(2022, 3, 31))))
    assert (r.start, r.end) == (start, end) and not r.uncertain


def test_relative_single_days():
    ctx = DateContext(D(2022, 3, 12), (D(2022, 3, 1), D(2022, 3, 31)))  # a Saturday
    assert find_dates(Text("leaving tmrw for 3 days"), ctx).start == D(2022, 3, 13)
    assert find_dates(Text("this coming Monday for three days"), ctx).start == D(2022, 3, 14)
    assert find_dates(Text("today we're planning a trip"), ctx) is None  # "today" dates a trip only after a start word
    assert find_dates(Text("leaving today, back tuesday"), ctx).end == D(2022, 3, 15)
    r = find_dates(Text("next friday"), ctx)
    assert r.start == D(2022, 3, 18) and r.uncertain  # this week's or the next? asked
    assert find_dates(Text("it's Saturday today and we'd go wednesday"), ctx) is None


@pytest.mark.parametrize(
    "text, start, end",
    [
        ("fri 3/11 - sun 3/13", D(2022, 3, 11), D(2022, 3, 13)),
        ("Thu. 3/3 to Sat. 3/5", D(2022, 3, 3), D(2022, 3, 5)),
        ("tuesday the 8th thru thursday the 10th (march)", D(2022, 3, 8), D(2022, 3, 10)),
        ("in March, from Monday the 7th until Wednesday the 9th", D(2022, 3, 7), D(2022, 3, 9)),
        ("3/19-20", D(2022, 3, 19), D(2022, 3, 20)),
        ("3/26 thru 29", D(2022, 3, 26), D(2022, 3, 29)),
        ("march 19 20", D(2022, 3, 19), D(2022, 3, 20)),
        ("may 6 - 8", D(2022, 5, 6), D(2022, 5, 8)),
        ("3.14-3.16", D(2022, 3, 14), D(2022, 3, 16)),
        ("from 14.03. to 17.03.2022", D(2022, 3, 14), D(2022, 3, 17)),
        ("22.03. until 25.03.", D(2022, 3, 22), D(2022, 3, 25)),
    ],
)
def test_numeric_and_weekday_spans(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end)


@pytest.mark.parametrize(
    "text, start, end",
    [
        ("leaving on Tuesday the 15th of March and coming home on Friday the 18th", D(2022, 3, 15), D(2022, 3, 18)),
        ("we go on Wednesday the 16th of March and come home Saturday the 19th", D(2022, 3, 16), D(2022, 3, 19)),
        ("we start the 14 of March and return the 17", D(2022, 3, 14), D(2022, 3, 17)),
        ("leaving sat march 26 back sun", D(2022, 3, 26), D(2022, 3, 27)),
        ("beginning Friday the 18th of March, back on the Monday", D(2022, 3, 18), D(2022, 3, 21)),
        ("out March 4th, home by tuesday", D(2022, 3, 4), D(2022, 3, 8)),
    ],
)
def test_an_end_given_apart(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end)


@pytest.mark.parametrize("text, start", [("leaving 3/7", D(2022, 3, 7)), ("starting 3/6 for 6 days", D(2022, 3, 6)),
                                         ("from 21.03. for five days", D(2022, 3, 21)), ("on 3/14", D(2022, 3, 14))])
def test_a_numeric_start_after_a_date_word(text, start):
    assert find_dates(Text(text), DATED).start == start


def test_a_number_pair_alone_is_no_date():
    for text in ("rated 4.5 - 4.8 stars", "3/4 of us", "a 1.5 hour drive", "24/7 check-in"):
        assert find_dates(Text(text), DATED) is None, text


@pytest.mark.parametrize("text, start", [("marhc 8-10", D(2022, 3, 8)), ("match 9-11", D(2022, 3, 9)),
                                         ("the 9th of feburary", D(2022, 2, 9)), ("apirl 2 to 4", D(2022, 4, 2))])
def test_a_misspelt_month_beside_a_day_is_read_and_confirmed(text, start):
    r = find_dates(Text(text), DATED)
    assert r.start == start and r.uncertain and "as" in r.notes[0]


def test_a_misspelt_month_needs_a_day_beside_it():
    assert find_dates(Text("watching the match 3 times"), DATED) is None
    assert find_dates(Text("from augusta 3/4-3/6"), DATED).start == D(2022, 3, 4)


@pytest.mark.parametrize(
    "text, start, end",
    [
        ("march 3-4, 2 ppl. actually make that march 3-5", D(2022, 3, 3), D(2022, 3, 5)),
        ("the 10th to the 12th of March - no wait, the 11th to the 13th of March", D(2022, 3, 11), D(2022, 3, 13)),
        ("3/8-3/10 or rather 3/9-3/11", D(2022, 3, 9), D(2022, 3, 11)),
    ],
)
def test_a_self_correction_replaces_the_dates(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end)


@pytest.mark.parametrize(
    "text, days",
    [("for one night", 2), ("a one-night stay", 2), ("two nights", 3), ("5 nights in Miami", 6),
     ("leaving on the 2nd, back on the 4th", 3), ("since the 7 until the 10", 4)],
)
def test_nights_and_a_monthless_start_and_end(text, days):
    r, _, _ = find_length(Text(text))
    assert r.days == days and not r.uncertain


@pytest.mark.parametrize("text", ["we'd love an Italian dinner one night", "friends over one night, so visitors allowed",
                                  "a party one night"])
def test_one_night_of_something_is_no_length(text):
    assert find_length(Text(text))[0] is None


@pytest.mark.parametrize(
    "text, start, end",
    [
        ("the wedding is on the 19th of March, so I fly out March 18 and back March 20", D(2022, 3, 18), D(2022, 3, 20)),
        ("our anniversary is 26 March; we come on Friday the 25th and go home on Monday the 28th",
         D(2022, 3, 25), D(2022, 3, 28)),
        ("two nights, the 11th and 12th of March, going home on the 13th", D(2022, 3, 11), D(2022, 3, 13)),
    ],
)
def test_an_event_inside_the_trip_and_the_nights_listed(text, start, end):
    r = find_dates(Text(text), DATED)
    assert (r.start, r.end) == (start, end) and not r.guess


def test_a_date_outside_the_trip_read_is_asked_about():
    r = find_dates(Text("leaving March 10, back on the 12th. My sister visits on March 30"), DATED)
    assert (r.start, r.end) == (D(2022, 3, 10), D(2022, 3, 12)) and r.uncertain and "March 30" in r.notes[-1]
