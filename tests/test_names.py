"""tripsmt.planner.names: near-match hints."""

from __future__ import annotations

from tripsmt.planner.names import did_you_mean, near_matches, same_ignoring_case

CITIES = ["New York", "Newark", "Denver", "Dallas", "St. Petersburg"]


def test_near_matches():
    assert near_matches("Denvr", CITIES) == ["Denver"]
    assert near_matches("denver", CITIES)[0] == "Denver"  # case does not count
    assert near_matches("york", CITIES) == ["New York"]  # a part of the name
    assert near_matches("Zzyzx", CITIES) == [] and near_matches("", CITIES) == []
    assert len(near_matches("Da", CITIES + [f"Da{i}" for i in range(10)], n=3)) == 3


def test_did_you_mean():
    assert did_you_mean("Denvr", CITIES) == "did you mean 'Denver'?"
    assert did_you_mean("Newyork", CITIES) == "did you mean 'New York' or 'Newark'?"
    assert did_you_mean("Zzyzx", CITIES) is None


def test_same_ignoring_case():
    assert same_ignoring_case("denver", CITIES) == "Denver"
    assert same_ignoring_case("Denver", CITIES) == "Denver"
    assert same_ignoring_case("a", ["A", "a "]) == "A"
    assert same_ignoring_case("x", ["X", "X"]) == "X"  # one name, listed twice
    assert same_ignoring_case("ab", ["AB", "Ab"]) is None  # two names: no guess
