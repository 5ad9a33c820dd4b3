"""vpp.io.json_text: the outer levels one item per line, the same document as json.dumps."""

from __future__ import annotations

import json
import math

from vpp.io.json_text import json_text


def test_the_same_document_as_json_dumps():
    doc = {"meta": {"boat": "YD-41", "tws_kn": [6.0, 8.0], "nested": {"a": [1, {"b": None}]}, "n": 3},
           "polar": [{"tws_kn": 6.0, "twa_deg": 52.0, "status": "ok", "x": 1e-300}, {"status": "failed: x=y"}],
           "empty": [], "none": {}, "int_keys": {1: "a", 2.5: "b"}, "text": "quote \" and ünïcode"}
    for depth in (0, 1, 2, 3, 5):
        assert json.loads(json_text(doc, depth)) == json.loads(json.dumps(doc))


def test_one_line_per_point_at_depth_two():
    doc = {"meta": {"boat": "b"}, "polar": [{"v": float(k), "w": [k, k + 1]} for k in range(5)]}
    lines = json_text(doc).splitlines()
    assert sum(1 for line in lines if line.lstrip().startswith('{"v"')) == 5
    assert json_text(doc).endswith("]\n}\n")


def test_non_finite_numbers_as_json_dumps_writes_them():
    assert math.isnan(json.loads(json_text({"a": [float("nan")]}))["a"][0])
