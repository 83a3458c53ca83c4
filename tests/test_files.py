"""tripsmt.planner.files: reading input files and writing outputs atomically."""

from __future__ import annotations

import io
import os

import pytest

from tripsmt.planner.errors import FileError, SpecError
from tripsmt.planner.files import atomic_write, check_output, parse_json, read_text


def test_read_text(tmp_path, monkeypatch):
    good = tmp_path / "a.json"
    good.write_bytes("\ufeff{\"city\": \"Zürich\"}".encode())
    assert read_text(good, "spec file") == '{"city": "Zürich"}'  # a BOM is dropped
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(b'{"a": 1}')))
    assert read_text("-", "spec file") == '{"a": 1}'


@pytest.mark.parametrize("make, needle", [
    (lambda p: None, "does not exist"),
    (lambda p: p.mkdir(), "is a folder"),
    (lambda p: p.write_bytes(b"abc\x00def"), "is a binary file"),
    (lambda p: p.write_bytes("Zürich".encode("latin-1")), "is not UTF-8 text (bad byte at offset 1)"),
])
def test_read_text_refusals_name_the_file(tmp_path, make, needle):
    path = tmp_path / "in.json"
    make(path)
    with pytest.raises(SpecError) as err:
        read_text(path, "spec file", SpecError)
    assert needle in err.value.message and str(path) in err.value.message


def test_read_text_takes_pipes(tmp_path):
    r, w = os.pipe()
    os.write(w, b'{"a": 1}')
    os.close(w)
    assert read_text(f"/dev/fd/{r}", "spec file") == '{"a": 1}'
    os.close(r)


@pytest.mark.parametrize("text, needle", [
    ("{", "not valid JSON"), ("[" * 100_000 + "]" * 100_000, "nested too deeply"), ("9" * 5000, "cannot be read"),
])
def test_parse_json(text, needle):
    with pytest.raises(SpecError, match=needle):
        parse_json(text, "thing", SpecError)
    assert parse_json('{"budget": 1}', "thing", SpecError) == {"budget": 1}


def test_atomic_write(tmp_path):
    path = tmp_path / "sub" / "out.txt"
    with atomic_write(path) as fh:
        fh.write("one")
        assert not path.exists()  # nothing at the name until the block ends
    assert path.read_text() == "one"
    with pytest.raises(RuntimeError):
        with atomic_write(path) as fh:
            fh.write("two")
            raise RuntimeError("half way")
    assert path.read_text() == "one" and os.listdir(path.parent) == ["out.txt"]
    mode = path.stat().st_mode & 0o777
    assert mode & 0o644 == 0o644  # readable like any file, not the temporary file's 0600


def test_check_output(tmp_path):
    (tmp_path / "folder").mkdir()
    (tmp_path / "file").write_text("x")
    assert check_output(tmp_path / "new" / "deeper" / "x.jsonl") == tmp_path / "new" / "deeper" / "x.jsonl"
    with pytest.raises(FileError, match="is a folder"):
        check_output(tmp_path / "folder")
    with pytest.raises(FileError, match="is not a folder"):
        check_output(tmp_path / "file" / "x.jsonl")
