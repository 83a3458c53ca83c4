"""bench parse: scoring rules (a gold null is right only when reported missing), the queries
file, calibration of model answers, and the corpus figures as a regression floor."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tripsmt.planner.bench import parse as bench
from tripsmt.planner.errors import SpecError

from .conftest import FakeBackend

REQUESTS = Path(__file__).resolve().parents[1] / "data" / "requests"


def q(text, **gold):
    base = {"query": text, "org": None, "dest": None, "days": None, "visiting_city_number": None, "date": None,
            "people_number": None, "budget": None,
            "local_constraint": {"house rule": None, "cuisine": None, "room type": None, "transportation": None},
            "today": "2026-01-10"}
    lc = gold.pop("lc", {})
    base.update(gold)
    base["local_constraint"].update(lc)
    return base


def test_a_gold_null_is_right_only_when_the_field_is_missing(demo):
    good = q("We go from Chicago to Denver, 3 days", org="Chicago", dest="Denver", days=3, visiting_city_number=1)
    wrong = q("Chicago to Denver, 3 days, 2 people", org="Chicago", dest="Denver", days=3, visiting_city_number=1)
    res = bench.run([good, wrong], lambda _q: demo)
    a, b = res.results
    assert a.all_right and a.right["people_number"] and a.right["budget"]
    assert not b.right["people_number"] and not b.all_right  # gold null, but a count was reported
    assert b.silent_errors == ["people_number"]
    d = res.to_dict()
    assert d["all_fields_right"] == 0.5 and d["field_accuracy"]["people_number"] == 0.5
    assert d["right_or_flagged"] == 0.5 and d["silent_errors"] == 1
    assert d["misses"] == [{"id": 2, "field": "people_number", "gold": None, "got": 2, "flagged": False}]


def test_wishes_compare_as_sets_and_null_means_no_wish(demo):
    gold = q("Chicago to Denver, pets and kids under 10 welcome, Italian or Chinese food",
             org="Chicago", dest="Denver", visiting_city_number=1,
             lc={"house rule": ["children under 10", "pets"], "cuisine": ["Chinese", "Italian"]})
    r = bench.run([gold], lambda _q: demo).results[0]
    assert r.right["house_rule"] and r.right["cuisine"] and r.right["room_type"]
    assert bench.right("house_rule", "pets", ["pets"]) and not bench.right("house_rule", None, "pets")


def test_load_queries_errors_name_the_line(tmp_path):
    p = tmp_path / "q.jsonl"
    p.write_text('{"query": "x", "org": null}\n')
    with pytest.raises(SpecError, match=r"q.jsonl:1: the gold lacks dest"):
        bench.load_queries(p)
    p.write_text("not json\n")
    with pytest.raises(SpecError, match=r":1 is not valid JSON"):
        bench.load_queries(p)
    with pytest.raises(SpecError, match="does not exist"):
        bench.load_queries(tmp_path / "none.jsonl")


def test_calibration_and_recommended_threshold():
    pairs = [(0.95, True)] * 12 + [(0.7, False)] * 3 + [(0.6, True)] * 2
    assert bench.recommend(pairs) == 0.95
    assert bench.recommend([(0.99, True)] * 5) is None  # too few answers to trust
    assert bench.recommend([(0.9, True)] * 20 + [(0.99, False)] * 2) is None  # wrong even when sure
    cal = {c["threshold"]: c for c in bench.calibration(pairs)}
    assert cal[0.9]["kept"] == 12 and cal[0.9]["precision"] == 1.0 and cal[0.5]["kept"] == 17


def test_fused_bench_counts_model_answers(demo):
    gold = q("Chicago to Denver, flying is not really for us", org="Chicago", dest="Denver",
             visiting_city_number=1, lc={"transportation": "no flight"})
    res = bench.run([gold], lambda _q: demo, mode="fused", backend=FakeBackend(prefer={"transportation": "no flight"}))
    stats = res.to_dict()["model_questions"]
    t = stats["by_field"]["transportation"]
    assert stats["asked"] == 1 and t["model_right"] == 1 and t["extractor_right"] == 0 and t["accepted"] == 0
    assert res.to_dict()["model"] == "fake-model"


def _db_for(demo, tp):
    return lambda q: demo if q.get("db") == "demo" else tp


def test_demo_half_of_the_dev_corpus(demo):
    """The dev corpus's demo-database requests (no ../shared needed); a floor, not a target."""
    qs = [x for x in bench.load_queries(REQUESTS / "dev.jsonl") if x["db"] == "demo"]
    res = bench.run(qs, lambda _q: demo)
    assert len(qs) >= 30
    assert res.all_fields_right() >= 0.97, res.misses()
    assert res.timing()["p95"] < 0.25  # milliseconds per request, not seconds (generous for a busy machine)


@pytest.mark.shared
def test_dev_corpus_and_travelplanner_floors(demo, tp, shared):
    for path, floor in ((REQUESTS / "dev.jsonl", 0.97), (shared / "travelplanner" / "queries" / "train.jsonl", 0.95),
                        (shared / "travelplanner" / "queries" / "validation_dev.jsonl", 0.95)):
        res = bench.run(bench.load_queries(path), _db_for(demo, tp))
        assert res.all_fields_right() >= floor, (path.name, res.misses())
        # every miss is flagged (missing or uncertain): no wrong value slips through unasked
        assert res.to_dict()["silent_errors"] == 0, (path.name, res.misses())


def test_corpus_files_are_well_formed():
    for name in ("dev.jsonl", "heldout.jsonl"):
        rows = [json.loads(line) for line in (REQUESTS / name).read_text().splitlines()]
        assert len(rows) >= 75
        for r in rows:
            assert r["db"] in ("demo", "travelplanner") and r["query"]
            if r["date"] is not None:
                assert len(r["date"]) == r["days"]
    ids = [json.loads(line)["id"] for name in ("dev.jsonl", "heldout.jsonl")
           for line in (REQUESTS / name).read_text().splitlines()]
    assert len(ids) == len(set(ids)) >= 150


def test_calibration_asks_everything_and_keeps_nothing(demo):
    gold = q("Chicago to Denver, we'd rather not fly", org="Chicago", dest="Denver", visiting_city_number=1,
             lc={"transportation": "no flight"})
    be = FakeBackend(prefer={"transportation": "none", "house_rule": "pets"})
    res = bench.run([gold], lambda _q: demo, mode="fused", backend=be, calibrate=True)
    asked = {c["template"].rsplit("/", 1)[-1] for c in be.calls}
    assert asked == {"house_rule", "room_type", "transportation", "org", "dest"}
    r = res.results[0]
    assert r.all_right  # the model's (wrong, confident) answers were measured, not kept
    by = res.to_dict()["model_questions"]["by_field"]
    assert by["transportation"]["model_right"] == 0 and by["transportation"]["extractor_right"] == 1
    with pytest.raises(SpecError, match="fused"):
        bench.run([gold], lambda _q: demo, calibrate=True)


def test_flag_figures_overall_and_per_class(demo):
    # right and unflagged; right but flagged (a count read from "me" beside "my family"); missing and right (gold null)
    a = q("We go from Chicago to Denver, 3 days, 2 people", org="Chicago", dest="Denver", days=3,
          visiting_city_number=1, people_number=2)
    a["classes"] = ["people"]
    b = q("plan me a trip from Chicago to Denver, 3 days, my family may come", org="Chicago", dest="Denver", days=3,
          visiting_city_number=1, people_number=1)
    b["classes"] = ["people", "terse"]
    res = bench.run([a, b], lambda _q: demo)
    d = res.to_dict()
    ra, rb = res.results
    assert ra.flags_on_right == [] and "people_number" in rb.flags_on_right
    assert "date" in ra.useful_flags and "budget" in ra.useful_flags  # missing: the person is asked
    flagged = sum(sum(r.flagged.values()) for r in res.results)
    useful = len(ra.useful_flags) + len(rb.useful_flags)
    assert d["flagged_fields"] == flagged and d["flag_precision"] == round(useful / flagged, 4)
    assert d["flags_on_right_fields"] == len(rb.flags_on_right) >= 1
    assert set(d["by_class"]) == {"people", "terse"}
    assert d["by_class"]["people"]["queries"] == 2 and d["by_class"]["terse"]["queries"] == 1
    assert d["by_class"]["terse"]["flags_on_right_fields"] == len(rb.flags_on_right)
    assert d["by_class"]["people"]["silent_errors"] == d["silent_errors"]
