"""``--cross-check N``: a seeded sample of converged points re-solved with IPOPT alone, the largest
difference reported in the metadata and on stderr."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

import vpp
from vpp.cli import main
from vpp.solve.cross_check import cross_check, sx_equilibrium

CONFIGS = Path(__file__).resolve().parents[2] / "configs"
KW = dict(tws=[10], twa=[60, 120], sail_sets=["upwind", "A2"], waves=None)


@pytest.fixture(scope="module")
def yd41():
    return vpp.load_boat(CONFIGS / "yd41.yaml")


@pytest.fixture(scope="module")
def polar(yd41):
    return vpp.solve_polar(yd41, cross_check=100, **KW)


def test_every_point_reproduces_and_the_sample_is_all_of_them(polar):
    c = polar.meta["cross_check"]
    assert c["points"] == len(polar.table) == 4 and c["ipopt_failed"] == 0 and c["beaten"] == 0
    assert abs(c["max_difference_pct"]) < 0.01  # the same optimum, within IPOPT's tolerance


def test_a_falsified_answer_is_found_with_its_size(yd41, polar):
    """A reported speed 2 % below the true answer: the cross-check reports +2 % (IPOPT's minus ours)
    at that very point."""
    table = polar.table.copy()
    i = int((table["point"] == "grid").idxmax())
    table.loc[i, "boat_speed_kn"] *= 0.98
    seas = {t * 0.514444: (0.0, 1.0) for t in KW["tws"]}
    c = cross_check(table, polar.solutions, 100, sx_equilibrium(yd41, None, None), seas)
    assert c["max_difference_pct"] == pytest.approx(100 * 0.02 / 0.98, rel=1e-3)
    assert c["worst"]["twa_deg"] == pytest.approx(table.loc[i, "twa_deg"]) and c["beaten"] == 1


def test_the_sample_is_seeded_and_at_most_n(yd41, polar):
    seas = {t * 0.514444: (0.0, 1.0) for t in KW["tws"]}
    eq = sx_equilibrium(yd41, None, None)
    a = cross_check(polar.table, polar.solutions, 2, eq, seas)
    b = cross_check(polar.table, polar.solutions, 2, eq, seas)
    assert a["points"] == 2 and a["worst"] == b["worst"]


def test_the_command_reports_it_on_stderr_and_in_the_json(tmp_path):
    r = CliRunner().invoke(main, ["polar", str(CONFIGS / "yd41.yaml"), "--tws", "10", "--twa", "90",
                                  "--sail-set", "upwind", "--cross-check", "3", "--out", str(tmp_path),
                                  "--format", "json", "--quiet"])
    assert r.exit_code == 0, r.output
    assert "cross-check: 3 point(s) re-solved with IPOPT alone" in r.output and "largest difference" in r.output
    meta = json.loads(next(tmp_path.glob("*.json")).read_text())["meta"]
    assert meta["cross_check"]["points"] == 3


def test_a_negative_count_is_an_input_error(tmp_path):
    r = CliRunner().invoke(main, ["polar", str(CONFIGS / "yd41.yaml"), "--cross-check", "-1", "--out", str(tmp_path)])
    assert r.exit_code == 2 and "--cross-check" in r.output
