"""hamr.read_ulog: the two public PX4 logs of tests/flightlog/data read from
Python give what pyulog found in them (reference_pyulog.json, data/README.md),
topics come back as numpy structured arrays, and bad input raises
hamr.InputError as the other functions do."""
import math
import pathlib

import numpy as np
import pytest

import hamr
from conftest import SOURCE, read_json

DATA = SOURCE / "tests" / "flightlog" / "data"
REFERENCE = read_json(DATA / "reference_pyulog.json")
LOGS = sorted(REFERENCE)


@pytest.fixture(scope="module", params=LOGS)
def logged(request):
    return hamr.read_ulog(DATA / request.param), REFERENCE[request.param]  # a pathlib.Path: os.PathLike


def test_header_topics_and_counts(logged):
    log, ref = logged
    assert log.start_timestamp_us == ref["start_timestamp_us"]
    assert log.last_timestamp_us == ref["last_timestamp_us"]
    assert sorted((n, m, rows) for n, m, rows in log.topics if rows > 0) == sorted(tuple(t) for t in ref["topics"])
    assert len(log.params) == ref["parameter_count"]
    assert len(log.messages) == ref["logged_messages"]
    assert len(log.dropouts) == ref["dropouts"]
    assert log.cut_end is None


def test_parameters_and_info(logged):
    log, ref = logged
    for name, value in ref["parameters_selected"].items():
        assert type(log.params[name]) is type(value), name
        assert log.params[name] == value, name
    for key, value in ref["info"].items():
        assert log.info[key] == value, key


def test_actuator_channels_as_structured_arrays(logged):
    log, ref = logged
    for key, series in ref["series"].items():
        name, multi_id = key.split("/")
        a = log.topic(name, int(multi_id))
        assert a.shape == (series["samples"],)
        assert a.dtype.names[0] == "timestamp" and a.dtype["timestamp"] == np.dtype("<u8")
        assert [int(a["timestamp"][0]), int(a["timestamp"][-1])] == series["timestamp_first_last_us"]
        assert not any(n.startswith("_padding") for n in a.dtype.names)
        for field, stats in series["fields"].items():
            v = a[field].astype(np.float64)
            finite = v[~np.isnan(v)]
            assert np.count_nonzero(np.isnan(v)) == stats["nan_count"], field
            if finite.size == 0:
                assert stats["min"] is None and stats["mean"] is None
                continue
            assert finite.min() == stats["min"] and finite.max() == stats["max"], field
            assert math.isclose(finite.mean(), stats["mean"], rel_tol=1e-6), field


def test_nested_formats_and_messages():
    log = hamr.read_ulog(str(DATA / "sample_px4_events.ulg"))
    esc = log.topic("esc_status")
    assert "esc[7].esc_rpm" in esc.dtype.names and esc.dtype["esc[0].esc_rpm"] == np.dtype("<i4")
    assert len(esc) == dict(((n, m), r) for n, m, r in log.topics)[("esc_status", 0)]
    assert all(m["level"] in ("EMERGENCY", "ALERT", "CRITICAL", "ERROR", "WARNING", "NOTICE", "INFO", "DEBUG")
               for m in log.messages)
    assert all(isinstance(m["text"], str) and m["tag"] is None for m in log.messages)
    assert all(isinstance(part, (str, np.ndarray)) for entry in log.multi_info.values() for e in entry for part in e)
    assert set(log.default_params) == {"system", "configuration"}
    with pytest.raises(KeyError, match="no topic 'nothing'"):
        log.topic("nothing")


def test_bad_input_raises_input_error(tmp_path):
    with pytest.raises(hamr.InputError) as e:
        hamr.read_ulog(tmp_path / "missing.ulg")
    assert e.value.element == "file" and "cannot be opened" in e.value.problem
    bad = tmp_path / "bad.ulg"
    bad.write_bytes(b"ULog\x01\x12\x36\x01" + bytes(8))
    with pytest.raises(hamr.InputError, match="header: is not a ULog file") as e:
        hamr.read_ulog(bad)
    assert isinstance(e.value, ValueError) and e.value.file == str(bad)
    cut = tmp_path / "cut.ulg"
    cut.write_bytes((DATA / "sample_px4_events.ulg").read_bytes()[:50_000])
    with pytest.raises(hamr.InputError, match="the log is cut in its definitions section"):
        hamr.read_ulog(cut)
    with pytest.raises(hamr.InputError, match="is a directory"):
        hamr.read_ulog(pathlib.Path(tmp_path))
