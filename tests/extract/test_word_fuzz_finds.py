"""The classes of crash the word fuzz test (test_fuzz_words.py) found, each written out as ten phrasings.

Each reads without an exception and as the rest of the request says; what the odd word makes unsure is asked.
``ASK`` = the field must be flagged; any other value must be read exactly (see tests/extract/test_classes.py).
"""

from __future__ import annotations

import pytest

from tests.extract.test_classes import ASK, _cases, _days, check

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
