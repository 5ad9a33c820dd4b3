"""One input path for every user file: boat, batch, study and course files are all read by
:func:`vpp.config.load.read_yaml` (YAML 1.2 core schema, unique keys, bounded size, depth and
alias expansion), and every number on the command line must be finite.

Each case was once read silently wrong or crashed: a course file read as YAML 1.1 (``010`` ->
8 NM, ``1:30`` -> 90 deg, last-wins duplicate keys, an alias bomb reaching gigabytes), ``!!bool
nonsense`` read as false, ``/dev/zero`` read until MemoryError, ``--gamma nan`` a traceback.
"""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from tests.helpers.cli import one_line, run
from vpp.config import yaml12
from vpp.config.load import MAX_FILE_BYTES, read_yaml
from vpp.errors import InputError

ROOT = Path(__file__).resolve().parents[2]
YD41 = ROOT / "configs" / "yd41.yaml"


# ---------------------------------------------------------------- the YAML 1.2 reader itself
@pytest.mark.parametrize("text, words", [("x: !!bool nonsense", "!!bool"), ("x: !!int 1.5", "!!int"),
                                         ("x: !!float abc", "!!float"), ("x: !!int 0b11", "!!int")])
def test_an_explicit_tag_must_hold_its_type(text, words):
    with pytest.raises(yaml12.YamlLimitError) as e:
        yaml12.load(text)
    assert words in str(e.value.problem)


def test_explicit_tags_that_hold_their_type_are_read():
    assert yaml12.load("a: !!bool true\nb: !!int 010\nc: !!float 3\nd: !!float 2.5") == \
        {"a": True, "b": 10, "c": 3.0, "d": 2.5}


def test_a_yaml_1_1_directive_is_refused_and_1_2_is_read():
    with pytest.raises(yaml12.YamlLimitError) as e:
        yaml12.load("%YAML 1.1\n---\nx: 010\n")
    assert "%YAML 1.1" in str(e.value.problem)
    assert yaml12.load("%YAML 1.2\n---\nx: 010\n") == {"x": 10}


# ---------------------------------------------------------------- any file, not only regular ones
def test_dev_zero_is_refused_by_size(tmp_path):
    with pytest.raises(InputError) as e:
        read_yaml("/dev/zero")
    assert f"{MAX_FILE_BYTES:,}" in str(e.value) and "/dev/zero" in str(e.value)


def test_an_endless_fifo_is_refused_by_size(tmp_path):
    fifo = tmp_path / "endless.yaml"
    os.mkfifo(fifo)
    stop = threading.Event()

    def feed():
        try:
            with open(fifo, "wb") as fh:
                while not stop.is_set():
                    fh.write(b"# padding\n" * 10_000)
        except BrokenPipeError:
            pass

    t = threading.Thread(target=feed, daemon=True)
    t.start()
    try:
        with pytest.raises(InputError) as e:
            read_yaml(fifo)
    finally:
        stop.set()
    assert "limit" in str(e.value)


def test_import_orc_of_dev_zero_is_one_line(tmp_path):
    msg = one_line(run("import-orc", "/dev/zero", "-o", tmp_path / "b.yaml"))
    assert "/dev/zero" in msg and "bytes" in msg
    assert not (tmp_path / "b.yaml").exists()


# ---------------------------------------------------------------- course files
def _course(tmp_path, text) -> Path:
    p = tmp_path / "course.yaml"
    p.write_text(text)
    return p


def test_a_course_distance_010_is_ten_miles(tmp_path):
    from vpp.cli.course import _load_course

    c = _load_course(str(_course(tmp_path, "legs:\n  - {bearing: 0, distance: 010}\n")))
    assert c.distance_nm == 10.0  # YAML 1.1 read this as octal: 8 NM


def test_a_course_bearing_1_30_is_refused_not_ninety(tmp_path):
    from vpp.cli.course import _load_course

    with pytest.raises(InputError) as e:
        _load_course(str(_course(tmp_path, "legs:\n  - {bearing: 1:30, distance: 1}\n")))
    assert "bearing" in str(e.value) and "1:30" in str(e.value)


def test_a_course_with_a_key_twice_is_refused(tmp_path):
    from vpp.cli.course import _load_course

    with pytest.raises(InputError) as e:
        _load_course(str(_course(tmp_path, "legs:\n  - {bearing: 0, distance: 1}\nlegs:\n  - {bearing: 0, distance: 2}\n")))
    assert "twice" in str(e.value)


def test_a_course_alias_bomb_is_refused(tmp_path):
    from vpp.cli.course import _load_course

    bomb = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"] + [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]"
                                                        for i in range(1, 9)]
    with pytest.raises(InputError) as e:
        _load_course(str(_course(tmp_path, "\n".join(bomb) + "\nlegs: *a8\n")))
    assert "aliases" in str(e.value)


# ---------------------------------------------------------------- study and batch files
def test_a_study_file_with_a_key_twice_is_refused(tmp_path):
    study = tmp_path / "s.yaml"
    study.write_text(f"boat: {YD41}\nboat: {YD41}\n")
    msg = one_line(run("optimize", study, "--out", tmp_path / "o"))
    assert "twice" in msg and "s.yaml" in msg


def test_a_batch_file_in_yaml_1_1_is_refused(tmp_path):
    spec = tmp_path / "v.yaml"
    spec.write_text(f"%YAML 1.1\n---\nbase: {YD41}\nvariants: []\n")
    msg = one_line(run("batch", spec, "--out", tmp_path / "o"))
    assert "%YAML 1.1" in msg


# ---------------------------------------------------------------- numbers on the command line
@pytest.mark.parametrize("args", [
    ["polar", YD41, "--gamma", "nan"],
    ["polar", YD41, "--wind-sea", "--fetch", "nan"],
    ["polar", YD41, "--hs", "inf", "--tp", "5"],
    ["polar", YD41, "--hs", "1", "--tp", "-inf"],
    ["polar", YD41, "--wave-dir", "1e999"],
    ["compare", YD41, YD41, "--gamma", "nan"],
    ["course", YD41, "--tws", "10", "--fetch", "nan", "--wind-sea"],
    ["waves", YD41, "--speed", "nan", "--hs", "1", "--tp", "5"],
    ["waves", YD41, "--speed", "5", "--hs", "1", "--tp", "5", "--gamma", "inf"],
    ["hydro", YD41, "--speed", "nan", "--heel", "10", "--leeway", "3"],
    ["aero", YD41, "--tws", "10", "--twa", "inf", "--speed", "6", "--heel", "10"],
])
def test_a_non_finite_number_option_is_one_line(args, tmp_path):
    msg = one_line(run(*args, "--out", tmp_path) if args[0] in ("polar", "compare") else run(*args))
    assert "finite" in msg


def test_a_word_for_a_number_option_is_one_line():
    msg = one_line(run("polar", YD41, "--gamma", "three"))
    assert "--gamma" in msg and "three" in msg
