"""tripsmt.planner.files: reading input files and writing outputs atomically."""

from __future__ import annotations

import io
import os

import pytest

from tripsmt.planner.errors import FileError, SpecError
from tripsmt.planner import files
from tripsmt.planner.files import atomic_write, check_output, parse_json, read_line, read_text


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


# ------------------------------------------------------------------ special files
def _mknod(path, minor):
    import stat

    try:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
    except PermissionError:
        if os.environ.get("CI", "").lower() == "true":
            raise
        pytest.skip("mknod needs root (CI runs as root)")
    return path


@pytest.mark.parametrize("make, needle", [
    (lambda p: _mknod(p, 3), "is a device"),
    (lambda p: os.mkfifo(p), "is a FIFO"),
    (lambda p: p.mkdir(), "is a folder"),
    (lambda p: p.symlink_to(_mknod(p.with_name("null"), 3)), "is a device"),
    (lambda p: p.symlink_to("nowhere"), "symlink to nothing"),
])
def test_an_output_that_is_not_a_regular_file_is_refused_and_left_alone(tmp_path, make, needle):
    path = tmp_path / "out.sqlite"
    make(path)
    before = os.lstat(path)
    with pytest.raises(FileError, match=needle):
        with atomic_write(path) as fh:
            fh.write("replaced")
    after = os.lstat(path)
    assert (after.st_mode, after.st_ino) == (before.st_mode, before.st_ino)
    assert sorted(os.listdir(tmp_path)) == sorted(p.name for p in tmp_path.iterdir())  # no temporary file


def test_a_symlink_to_a_file_is_written_through(tmp_path):
    (tmp_path / "real.json").write_text("old")
    (tmp_path / "link.json").symlink_to("real.json")
    with atomic_write(tmp_path / "link.json") as fh:
        fh.write("new")
    assert (tmp_path / "link.json").is_symlink() and (tmp_path / "real.json").read_text() == "new"


def test_an_output_that_is_an_input_is_refused(tmp_path):
    from tripsmt.planner.files import check_output

    db = tmp_path / "tp.sqlite"
    db.write_text("db")
    (tmp_path / "alias.sqlite").symlink_to("tp.sqlite")
    os.link(db, tmp_path / "hard.sqlite")
    for out in (db, tmp_path / "alias.sqlite", tmp_path / "hard.sqlite", tmp_path / "." / "tp.sqlite"):
        with pytest.raises(FileError, match="is also an input"):
            check_output(out, "--out", inputs=[db])
    assert check_output(tmp_path / "other.sqlite", "--out", inputs=[db, None, "-"])


def test_a_failed_write_leaves_no_folder_behind(tmp_path):
    with pytest.raises(RuntimeError):
        with atomic_write(tmp_path / "a" / "b" / "out.txt") as fh:
            fh.write("x")
            raise RuntimeError("half way")
    assert list(tmp_path.iterdir()) == []


def test_reads_are_bounded(tmp_path, monkeypatch):
    import tripsmt.planner.files as files

    zero = _mknod(tmp_path / "zero", 5)
    with pytest.raises(SpecError, match="is a device"):
        read_text(zero, "spec file", SpecError)
    (tmp_path / "link.csv").symlink_to("zero")
    with pytest.raises(SpecError, match="is a device"):
        files.input_file(tmp_path / "link.csv", "source file", SpecError)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(SpecError, match="no writer"):
        read_text(fifo, "spec file", SpecError)
    r, w = os.pipe()  # a writer that never writes: given up after IDLE_SECONDS
    monkeypatch.setattr(files, "IDLE_SECONDS", 0.2)
    with pytest.raises(SpecError, match="sent nothing"):
        read_text(f"/dev/fd/{r}", "spec file", SpecError)
    os.close(w)
    os.close(r)
    monkeypatch.setattr(files, "READ_LIMIT", 10)
    (tmp_path / "big.json").write_text("{" + " " * 20 + "}")
    with pytest.raises(SpecError, match="reads at most"):
        read_text(tmp_path / "big.json", "spec file", SpecError)
    with open(zero, "rb") as endless:
        monkeypatch.setattr("sys.stdin", io.TextIOWrapper(endless))
        with pytest.raises(SpecError, match="more than"):
            read_text("-", "spec file", SpecError)
    monkeypatch.setattr("sys.stdin", None)
    with pytest.raises(SpecError, match="standard input is closed"):
        read_text("-", "spec file", SpecError)


def test_user_path_names_a_home_that_cannot_be_found():
    from tripsmt.planner.files import user_path

    with pytest.raises(FileError, match="cannot expand '~nosuchuser'"):
        user_path("~nosuchuser/x.sqlite", "--db")


def test_read_line_is_one_bounded_answer(monkeypatch):
    stream = io.BytesIO(b"yes\r\n" + b"x" * 50 + b"\nnext\n" + b"caf\xc3\xa9 \xff\n" + b"last")
    assert read_line(10, stream) == "yes"
    assert read_line(10, stream) == "x" * 10  # the rest of a long line is skipped, not the next line
    assert read_line(10, stream) == "next"
    assert read_line(10, stream) == "caf\u00e9 \ufffd"  # a bad byte is replaced, never raised on
    assert read_line(10, stream) == "last"
    with pytest.raises(EOFError):
        read_line(10, stream)
    monkeypatch.setattr(files, "READ_LIMIT", 1000)
    with pytest.raises(EOFError):  # a line that never ends (/dev/zero) is the end of input
        read_line(10, io.BytesIO(b"\0" * 5000))
    assert read_line(10, io.StringIO("text stream\n")) == "text strea"
