"""Settling a parsed request: missing fields are asked for (or defaulted under --yes, and only
the two that have a safe default), uncertain ones confirmed or edited, nothing invented."""

from __future__ import annotations

import pytest

from tripsmt.planner.db.queries import TravelDB
from tripsmt.planner.errors import SpecError
from tripsmt.planner.extract import parse_request
from tripsmt.planner.extract.request import CHEAPEST
from tripsmt.planner.paths import demo_db
from tripsmt.planner.settle import Conversation, parse_edit, settle


@pytest.fixture(scope="module")
def db():
    return TravelDB(demo_db())


class Script:
    """A person who answers from a list and remembers what was said to them."""

    def __init__(self, *answers: str):
        self.answers = list(answers)
        self.questions: list[str] = []
        self.said: list[object] = []

    def talk(self) -> Conversation:
        def ask(q: str) -> str:
            self.questions.append(q)
            if not self.answers:
                raise EOFError
            return self.answers.pop(0)

        return Conversation(ask=ask, say=self.said.append)


NO_BUDGET = "3 days from Chicago to Denver, March 16-18 2022, for 2 people"
NO_PEOPLE = "We want 3 days from Chicago to Denver, March 16-18 2022, budget $1,500"  # "we": how many?
# names no traveller at all: in TravelPlanner's words ("a travel plan") its convention is one traveller
NOBODY = "Please create a travel plan: 3 days from Chicago to Denver, March 16-18 2022, budget $1,500"


def test_missing_budget_is_asked_and_empty_means_the_cheapest(db):
    person = Script("")
    req = settle(parse_request(NO_BUDGET, db), person.talk())
    assert "budget" in person.questions[0].lower()
    assert req.fields["budget"].value == CHEAPEST and req.fields["budget"].source == "user"
    assert req.to_spec().budget is None


def test_missing_people_is_asked_in_words(db):
    person = Script("two of us")
    req = settle(parse_request(NO_PEOPLE, db), person.talk())
    assert req.fields["people_number"].value == 2 and req.fields["people_number"].source == "user"


def test_a_bad_answer_is_explained_and_asked_again(db):
    person = Script("lots", "3")
    req = settle(parse_request(NO_PEOPLE, db), person.talk())
    assert len(person.questions) == 2 and req.fields["people_number"].value == 3
    assert any("whole number" in str(s) for s in person.said)


def test_yes_takes_the_safe_defaults_and_says_so(db):
    req = settle(parse_request(NO_BUDGET, db), None, yes=True)
    f = req.fields["budget"]
    assert (f.value, f.source) == (CHEAPEST, "default") and "cheapest" in f.note
    req = settle(parse_request(NO_PEOPLE, db), None, yes=True)
    f = req.fields["people_number"]
    assert (f.value, f.source) == (1, "default") and "one traveller" in f.note


def test_a_request_that_names_no_traveller_is_one_by_default_to_confirm(db):
    req = parse_request(NOBODY, db)
    f = req.fields["people_number"]
    assert (f.value, f.source, f.uncertain) == (1, "default", True) and "people_number" not in req.missing
    with pytest.raises(SpecError, match=r"travellers \(people_number\)"):
        settle(req, None)  # no person, no --yes: the default is not taken silently
    assert settle(req, None, yes=True).fields["people_number"].value == 1
    person = Script("travellers 3", "yes")
    assert settle(req, person.talk()).fields["people_number"].value == 3


def test_a_request_that_names_no_traveller_in_other_words_asks_the_count(db):
    req = parse_request("3 days from Chicago to Denver, March 16-18 2022, budget $1,500", db)
    assert "people_number" in req.missing
    person = Script("2")
    assert settle(req, person.talk()).fields["people_number"].value == 2
    assert "how many" in person.questions[0].lower()


def test_without_a_person_a_missing_field_is_an_error_naming_it(db):
    with pytest.raises(SpecError, match=r"budget \(budget\)") as info:
        settle(parse_request(NO_BUDGET, db), None)
    assert "--yes (planning the cheapest trip)" in info.value.hint and "terminal" in info.value.hint
    with pytest.raises(SpecError, match="from") as info:
        settle(parse_request("a week in Denver for 2, budget 3000, from 2022-03-10", db), None, yes=True)
    assert "--yes" not in info.value.hint  # a field without a default: --yes does not help


def test_uncertain_fields_are_confirmed_or_edited(db):
    text = "5 days from Chicago to Colorado, March 10-14 2022, 2 people, budget $4,000"  # city count: a default
    req = parse_request(text, db)
    assert "visiting_city_number" in req.uncertain
    person = Script("budget 4500", "yes")
    done = settle(req, person.talk())
    assert done.fields["budget"].value == 4500 and done.fields["budget"].source == "user"
    assert not done.uncertain  # the person saw the table and said yes: nothing is left unconfirmed
    assert done.fields["visiting_city_number"].source == req.fields["visiting_city_number"].source
    with pytest.raises(SpecError, match="cancelled"):
        settle(req, Script("no").talk())
    unconfirmed = settle(req, None, yes=True)
    assert unconfirmed.fields["budget"].value == 4000 and "visiting_city_number" in unconfirmed.uncertain  # --yes


def test_a_date_answered_in_words_is_read_as_the_question_suggests(db):
    req = parse_request("4 days from Chicago to Denver for 2 people, budget $2,000", db)
    person = Script("whenever", "March 10 2022", "yes")
    done = settle(req, person.talk())
    assert done.fields["date"].value == ["2022-03-10", "2022-03-11", "2022-03-12", "2022-03-13"]
    assert any("could not read 'whenever' as a date" in str(x) for x in person.said)
    span = req.with_value("date", "March 10-12, 2022")
    assert span.fields["date"].value == ["2022-03-10", "2022-03-11", "2022-03-12"] and span.fields["days"].value == 3


def test_an_absent_person_ends_the_questions(db):
    with pytest.raises(EOFError):
        settle(parse_request(NO_PEOPLE, db), Script().talk())


@pytest.mark.parametrize("text, want", [
    ("budget 2500", ("budget", "2500")), ("travellers = 3", ("people_number", "3")),
    ("room type: private room", ("room_type", "private room")), ("from Denver", ("org", "Denver")),
    ("hello", (None, "hello")),
])
def test_parse_edit(text, want):
    assert parse_edit(text) == want


def test_a_four_day_state_trip_asks_how_many_cities_and_says_why(db):
    # 4 days has no usual number of cities (3 -> 1, 5 -> 2, 7 -> 3): asked, and the answer may be in words
    req = parse_request("4 days in Texas from Denver, March 10-13 2026, 2 people, $3,000", db)
    assert req.missing == ["visiting_city_number"]
    person = Script("2 cities", "yes")
    out = settle(req, person.talk())
    assert out.value("visiting_city_number") == 2 and out.fields["visiting_city_number"].source == "user"
    assert "How many cities?" in person.questions[0] and "4-day trip" in person.questions[0]
    with pytest.raises(SpecError, match="cities"):
        settle(req, None)


def test_a_two_day_state_trip_has_room_for_one_city(db):
    req = parse_request("2 days in Texas from Denver, March 10-11 2026, 2 people, $1,000", db)
    f = req.fields["visiting_city_number"]
    assert f.value == 1 and f.source == "default" and "one city" in f.note


NO_DAYS = "From Chicago to Denver starting March 16 2022, for 2 people, budget $1,500"


@pytest.mark.parametrize("answer", ["3 days", "3", "three", "3 Days"])
def test_the_days_question_takes_the_answer_its_example_shows(db, answer):
    person = Script(answer, "March 16 2022", "yes", "yes")
    req = settle(parse_request(NO_DAYS, db), person.talk())
    assert "e.g. '3 days'" in person.questions[0] or "days" in person.questions[0].lower()
    assert req.fields["days"].value == 3 and req.fields["days"].source == "user"


@pytest.mark.parametrize("request_text, field", [
    ("budget -$500, 3 days from Chicago to Denver, March 16-18 2022, for 2 people", "budget"),
    ("$1e308 for 3 days from Chicago to Denver, March 16-18 2022, for 2 people", "budget"),
    ("for -3 days from Chicago to Denver starting March 16 2022, for 2 people, $900", "days"),
])
def test_an_impossible_amount_or_length_is_asked_never_read(db, request_text, field):
    req = parse_request(request_text, db)
    assert [p.field for p in req.problems] == [field] and req.fields[field].value is None
    with pytest.raises(SpecError, match="negative|exponent"):
        settle(req, None, yes=True)  # --yes without a person: refused, not planned as the cheapest trip
    person = Script("$900" if field == "budget" else "3 days", "yes")
    assert settle(req, person.talk()).fields[field].value in (900, 3)
