"""Packaging: one import name (``tripsmt``), every package folder listed, resources found
through importlib.resources, and a wheel that works beside an unrelated package named ``cli``."""

from __future__ import annotations

import subprocess
import tomllib
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SETUPTOOLS = PYPROJECT["tool"]["setuptools"]


def test_every_package_folder_is_installed():
    folders = {name: ROOT / path for name, path in SETUPTOOLS["package-dir"].items()}
    found = set()
    for name, folder in folders.items():
        for init in folder.rglob("__init__.py"):
            rel = init.parent.relative_to(folder)
            found.add(".".join([name, *rel.parts]))
    assert found == set(SETUPTOOLS["packages"]), "pyproject's [tool.setuptools] packages is out of date"


def test_no_top_level_cli_or_planner_module():
    assert "cli" not in SETUPTOOLS["packages"] and "planner" not in SETUPTOOLS["packages"]
    assert PYPROJECT["project"]["scripts"]["tripsmt"] == "tripsmt.cli.app:main"


def test_resources_come_from_the_package():
    from tripsmt.planner.paths import demo_db, resource_dir

    assert demo_db().is_file()
    assert (resource_dir("examples") / "demo_trip.json").is_file()


@pytest.mark.slow
def test_wheel_beside_a_package_named_cli(tmp_path):
    """``pip install .`` into a fresh venv that already has a ``cli`` package: both import, the
    demo database and the examples are found, and ``tripsmt solve`` plans the example trip."""
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    py = env_dir / "bin" / "python"
    # the dependencies (z3, typer, …) come from the test's own environment, not a download
    other = tmp_path / "other" / "cli"
    other.mkdir(parents=True)
    (other / "__init__.py").write_text("WHO = 'someone else'\n")
    site = subprocess.run([py, "-c", "import site; print(site.getsitepackages()[0])"], capture_output=True,
                          text=True, check=True).stdout.strip()
    (Path(site) / "other.pth").write_text(str(other.parent) + "\n" + _own_site_packages() + "\n")
    subprocess.run([py, "-m", "pip", "install", "-q", "--no-deps", str(ROOT)],
                   check=True, cwd=tmp_path)
    code = (
        "import cli, tripsmt.cli.app, importlib.resources as r;"
        "print(cli.WHO);"
        "print((r.files('tripsmt.examples') / 'demo_trip.json').is_file())"
    )
    out = subprocess.run([py, "-c", code], capture_output=True, text=True, check=True, cwd=tmp_path).stdout
    assert out.split() == ["someone", "else", "True"]
    example = subprocess.run([py, "-c", "import importlib.resources as r; print(r.files('tripsmt.examples') / 'demo_trip.json')"],
                             capture_output=True, text=True, check=True).stdout.strip()
    res = subprocess.run([env_dir / "bin" / "tripsmt", "solve", example, "--json"], capture_output=True, text=True,
                         cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert '"verified": true' in res.stdout
    assert "site-packages" in subprocess.run(
        [py, "-c", "from tripsmt.planner.paths import demo_db; print(demo_db())"], capture_output=True, text=True,
        check=True).stdout


def _own_site_packages() -> str:
    import sysconfig

    return sysconfig.get_paths()["purelib"]
