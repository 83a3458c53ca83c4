"""``tripsmt doctor``: the walls a real sandbox child put up on this machine."""

from __future__ import annotations

import json
import os
import sys

import pytest
from typer.testing import CliRunner

from tripsmt.cli.app import app
from tripsmt.planner.sandbox.walls import WALLS

runner = CliRunner()


def test_doctor_json_names_every_wall_with_a_reason_when_it_does_not_stand():
    res = runner.invoke(app, ["doctor", "--json"])
    assert res.exit_code == 0, res.output
    report = json.loads(res.stdout)
    walls = report["sandbox"]["walls"]
    assert list(walls) == list(WALLS)
    for name, wall in walls.items():
        assert isinstance(wall["stands"], bool)
        assert (wall["how"] if wall["stands"] else wall["reason"]), name
    assert walls["python_guard"]["stands"] and walls["resource_limits"]["stands"]
    assert report["sandbox"]["limits"]["RLIMIT_FSIZE"] == 0 and report["system"]["python"]


@pytest.mark.skipif(not sys.platform.startswith("linux") or os.geteuid() != 0,
                    reason="CI's kind of machine: Linux, root")
def test_doctor_on_this_kind_of_machine_shows_the_os_walls_standing():
    walls = json.loads(runner.invoke(app, ["doctor", "--json"]).stdout)["sandbox"]["walls"]
    for name in ("network", "filesystem", "unprivileged_user", "no_new_privileges", "syscall_filter",
                 "dies_with_parent"):
        assert walls[name]["stands"], (name, walls[name]["reason"])


def test_doctor_prints_a_table_for_people():
    res = runner.invoke(app, ["doctor"])
    assert res.exit_code == 0
    assert "the code sandbox on this machine" in res.stdout and "python guard" in res.stdout
    assert "unprivileged user" in res.stdout
