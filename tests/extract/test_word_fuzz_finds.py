"""The classes of crash the word fuzz test (test_fuzz_words.py) found, each written out as ten phrasings.

Each reads without an exception and as the rest of the request says; what the odd word makes unsure is asked.
``ASK`` = the field must be flagged; any other value must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import ASK, _cases, check

pytestmark = pytest.mark.shared

# ---------------------------------------------------------------- dates: an ordinal day of 0 beside dates read
#: '0 september>0st wednesday-wednesday' ended in ValueError ("day is out of range for month", exit 70): the audit of
#: stray numbers made a date of day 0 to see whether "the 0th" lies in the dates read; no month has a day 0, so it
#: is a stray number and the dates are asked
ORDINAL_DAY_ZERO = [
    ("Chicago to Denver March 3-5 2022, 2 people, $1500, back by the 0th", {"date": ASK}),
    ("from Boston to Miami, March 10-12, 2022, leaving the 0th", {"date": ASK}),
    ("Denver to Austin 3/3-3/5/2022 for 3 people, returning on the 0th", {"date": ASK}),
    ("Seattle to Portland, March 8-10 2022, the 0th is fine", {"date": ASK}),
    ("me and my wife, Dallas to Houston, March 11-13 2022, not the 0st", {"date": ASK}),
    ("Reno to Sacramento March 9-11, 2022, 2 ppl, back the 00th", {"date": ASK}),
    ("Phoenix to San Diego 3/18-3/20/2022 3 ppl, we land on the 0nd", {"date": ASK}),
    ("Atlanta to Savannah, March 20-22 2022, 1 person, not the 0rd", {"date": ASK}),
    ("Houston to Austin, 2022-03-14 to 2022-03-16, home by the 0th, 2 of us", {"date": ASK}),
    ("Tulsa to Dallas, March 4-6 2022; the 0th of March won't work", {"date": ASK}),
]


@_cases(ORDINAL_DAY_ZERO)
def test_an_ordinal_day_of_zero_is_a_stray_number(tp, q, want):
    check(tp, q, **want)


# ---------------------------------------------------------------- dates: "tomorrow through <weekday>" beside a date
#: 'first december. ... tmrrw through saturday' ended in IndexError ("no such group", exit 70): a weekday span beside
#: a date is read around that date, from its first weekday; "tomorrow through Saturday" has no first weekday, it
#: counts from today by its own words; the date named besides it makes the dates a question
TOMORROW_SPAN_BESIDE_A_DATE = [
    ("Chicago to Denver, the week of March 14, tomorrow through Saturday, 2 people", {"date": ASK}),
    ("Boston to Miami on March 3rd 2022, tmrw thru sunday", {"date": ASK}),
    ("Seattle to Portland March 8 2022, tmrw through sat, me and my wife", {"date": ASK}),
    ("me and my son, 3/10/2022, tmr - sat, Dallas to Houston", {"date": ASK}),
    ("Reno to Sacramento, 2moro till monday, back by march 20th", {"date": ASK}),
    ("from Atlanta to Savannah tomorrow thru tuesday, the party is March 12", {"date": ASK}),
    ("Tampa to Orlando, 12/1/2022; tomorrow until Thursday, budget $900", {"date": ASK}),
    ("Phoenix to San Diego tomorrow-sunday, we fly March 18, 3 ppl", {"date": ASK}),
    ("Denver to Austin: tmrw to fri, 2022-03-04, 2 adults", {"date": ASK}),
    ("Tulsa to Dallas tomorrow through saturday (March 5), 4 of us", {"date": ASK}),
]


@_cases(TOMORROW_SPAN_BESIDE_A_DATE)
def test_tomorrow_through_a_weekday_beside_a_date(tp, q, want):
    check(tp, q, **want)
