"""The Python package against the CLI (docs/python.md): each function's result is the CLI's
JSON (or CSV) for the same inputs, value by value, and bad input raises InputError with the
CLI's message, file, key and reason.

Tolerance: relative 1e-12 on every number (the bound the package promises). Both sides run the
same Rust function on the same input files, and the CLI writes f64 as the shortest text that
reads back to the same f64 (serde_json, Rust's Display), so they should agree exactly; 1e-12
leaves room only for a text round trip that is not exact, not for a second computation.

The CLI is `target/debug/rackdrill` of this checkout (built by `cargo test`), or the binary
named by RACKDRILL_BIN.
"""

import csv
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import rackdrill

REPO = Path(__file__).resolve().parents[2]
BIN = os.environ.get("RACKDRILL_BIN", str(REPO / "target" / "debug" / "rackdrill"))
WELLS = REPO / "assets" / "wells"
SCENARIOS = REPO / "assets" / "scenarios"
RTOL = 1e-12

# Largest relative difference seen by `close`, reported at the end of the session (conftest.py).
MAX_SEEN = {"rel": 0.0, "count": 0}


def cli(*args, expect=0):
    """Runs the CLI in the repository root; returns (stdout, stderr)."""
    p = subprocess.run([BIN, *map(str, args)], cwd=REPO, capture_output=True, text=True)
    assert p.returncode == expect, p.stderr
    return p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args, "--json")[0])


def close(got, want, where):
    """got == want to RTOL (relative; exact zeros, NaN for NaN)."""
    MAX_SEEN["count"] += 1
    if want is None or got is None:
        assert got is want, f"{where}: {got!r} != {want!r}"
        return
    got, want = float(got), float(want)
    if math.isnan(want):
        assert math.isnan(got), f"{where}: {got} != NaN"
        return
    rel = abs(got - want) / abs(want) if want != 0.0 else abs(got)
    MAX_SEEN["rel"] = max(MAX_SEEN["rel"], rel)
    assert rel <= RTOL, f"{where}: {got!r} != {want!r} (rel {rel:.3e})"


def same(got, want, where="$"):
    """Walks a result and a JSON document together: same keys in the same order, numbers to
    RTOL, strings and booleans equal."""
    if isinstance(want, dict):
        assert isinstance(got, dict), where
        assert list(got) == list(want), f"{where}: keys {list(got)} != {list(want)}"
        for k in want:
            same(got[k], want[k], f"{where}.{k}")
    elif isinstance(want, list):
        assert len(got) == len(want), f"{where}: length {len(got)} != {len(want)}"
        for i, (g, w) in enumerate(zip(got, want)):
            same(g, w, f"{where}[{i}]")
    elif isinstance(want, (bool, str)):
        assert got == want, f"{where}: {got!r} != {want!r}"
    else:
        close(got, want, where)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


# --- torque and drag -------------------------------------------------------------------------

TD_CASES = [
    # survey, profile, mu, wob, tob, formulation
    (WELLS / "example_survey.csv", None, 0.3, 100e3, 8e3, "johancsik"),
    (WELLS / "example_survey.xml", None, None, 250e3, 8e3, "seed"),
    (None, WELLS / "horizontal_profile.toml", 0.2, 0.0, 0.0, "johancsik"),
]


@pytest.mark.parametrize("survey,profile,mu,wob,tob,formulation", TD_CASES)
def test_torque_drag_returns_the_cli_numbers(survey, profile, mu, wob, tob, formulation):
    string = WELLS / ("horizontal_string.toml" if profile else "example_string.toml")
    args = ["torque-drag", "--string", string, "--wob", wob, "--tob", tob,
            "--formulation", formulation]
    args += ["--survey", survey] if survey else ["--profile", profile]
    if mu is not None:
        args += ["--mu", mu]
    want = cli_json(*args)
    got = rackdrill.torque_drag(survey, string, mu, wob=wob, tob=tob,
                                formulation=formulation, profile=profile)
    st = got["stations"]
    assert isinstance(st["md"], np.ndarray) and st["md"].dtype == np.float64
    assert len(st["md"]) == len(want["stations"]) > 10
    for i, w in enumerate(want["stations"]):
        for k in ("md", "inc", "azi", "tvd"):
            close(st[k][i], w[k], f"stations[{i}].{k}")
        for op in ("hoisting", "lowering", "rotating"):
            close(st["tension"][op][i], w["tension"][op], f"stations[{i}].tension.{op}")
        close(st["torque"]["rotating"][i], w["torque"]["rotating"], f"stations[{i}].torque")
        assert st["buckling"][i] == w["buckling"], i
    same(got["hook_load"], want["hook_load"], "hook_load")
    close(got["surface_torque"], want["surface_torque"], "surface_torque")


# --- run -------------------------------------------------------------------------------------

RUN_CASES = [
    # scenario, model, extra CLI arguments / keyword arguments
    ("tripping_out.toml", "analytical", {}),
    ("vertical_stick_slip.toml", "analytical", {"duration": 21.0}),
    ("tripping_out.toml", "both", {"duration": 0.5}),
]


@pytest.mark.parametrize("scenario,model,kw", RUN_CASES)
def test_run_returns_the_cli_document_and_series(tmp_path, scenario, model, kw):
    path = SCENARIOS / scenario
    args = ["run", path, "--model", model, "--csv", tmp_path / "series.csv"]
    for k, v in kw.items():
        args += [f"--{k}", v]
    want = cli_json(*args)
    got = rackdrill.run(path, model, **kw)
    series = got.pop("records")["prototype"] if model == "both" else got.pop("record")
    units = got.pop("record_units")
    if model == "both":
        units = units["prototype"]
    same(got, want)
    # The CSV of the run (the prototype's with --model both): `name [unit]` columns.
    header, rows = read_csv(tmp_path / "series.csv")
    assert header == [f"{n} [{u}]" for n, u in units.items()]
    assert len(rows) == len(series["time"]) > 1
    for j, name in enumerate(series):
        assert isinstance(series[name], np.ndarray)
        for i in range(0, len(rows), max(1, len(rows) // 50)):
            close(series[name][i], rows[i][j], f"{name}[{i}]")


# --- validate --------------------------------------------------------------------------------

def test_validate_returns_the_cli_report():
    want = cli_json("validate", "--case", "derrick")
    got = rackdrill.validate(case="derrick")
    assert want["cases"][0]["metrics"], "the derrick case has rows"
    same(got, want)


# --- sweep -----------------------------------------------------------------------------------

@pytest.mark.parametrize("shard", [None, "1/3"])
def test_sweep_returns_the_cli_map(tmp_path, shard):
    path = SCENARIOS / "vertical_stick_slip.toml"
    args = ["sweep", path, "--speeds", "6:24:2", "--wobs", "60000:140000:2",
            "--duration", "21", "--out", tmp_path / "map.csv"]
    if shard:
        args += ["--shard", shard]
    cli(*args)
    header, rows = read_csv(tmp_path / "map.csv")
    # --wobs and --speeds are the spellings of these two keys, WOB outermost.
    grid = {"axial.applied_wob": (60000, 140000, 2), "drive.top_speed": (6, 24, 2)}
    got = rackdrill.sweep(path, grid, duration=21.0, shard=shard)
    assert got["keys"] == list(grid)
    assert header == (["point", *grid] + [f"{n} [{u}]" for n, u in got["units"].items()]
                      + ["error"])
    # Shard 1/3 of the 4 points: points 0 and 3.
    assert len(rows) == len(got["rows"]) == (2 if shard else 4)
    columns = got["columns"]
    for i, row in enumerate(rows):
        for j, name in enumerate(header[:-1]):
            name = name.split(" [")[0]
            close(columns[name][i], float(row[j]) if row[j] else math.nan, f"{name}[{i}]")
        assert (columns["error"][i] is None) == (row[-1] == ""), i


@pytest.fixture(scope="module")
def dask_client():
    """A LocalCluster of 2 worker processes of one thread each (docs/python.md, "Dask").
    CI sets RACKDRILL_REQUIRE_DASK so that a missing Dask fails instead of skipping."""
    if os.environ.get("RACKDRILL_REQUIRE_DASK"):
        import dask.distributed as distributed
    else:
        distributed = pytest.importorskip("dask.distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


def test_sweep_on_a_local_dask_cluster_gives_the_local_rows(dask_client, tmp_path):
    """Every point is an independent, deterministic run: the rows do not depend on which
    process ran them, so the Dask study's rows equal the local study's exactly."""
    path = SCENARIOS / "tripping_out.toml"
    grid = {"rig.engaged_motors": (4, 8, 3), "operation.hoisting_speed": [0.3, 0.5]}
    local = rackdrill.sweep(path, grid, duration=6.0)
    seen = []
    on_dask = rackdrill.sweep(path, grid, dask_client, duration=6.0, chunk=2,
                              progress=lambda done, total: seen.append((done, total)))
    assert len(local["rows"]) == 6 and all(r["error"] is None for r in local["rows"])
    assert on_dask["rows"] == local["rows"]
    assert [r["rig.engaged_motors"] for r in on_dask["rows"]] == [4, 4, 6, 6, 8, 8]
    assert seen == [(1, 3), (2, 3), (3, 3)]
    # The CLI's rows for the same study.
    out = cli_json("sweep", path, "--set", "rig.engaged_motors=4:8:3",
                   "--set", "operation.hoisting_speed=0.3,0.5", "--duration", "6",
                   "--out", tmp_path / "cli.csv")
    same(on_dask["rows"], out["rows"])


# --- errors ----------------------------------------------------------------------------------

def test_bad_scenario_key_raises_input_error_with_file_key_and_reason(tmp_path):
    bad = tmp_path / "bad.toml"
    text = (SCENARIOS / "tripping_out.toml").read_text()
    assert "pipe_od = " in text
    lines = [("pipe_od = -0.127" if ln.strip().startswith("pipe_od") else ln)
             for ln in text.splitlines()]
    bad.write_text("\n".join(lines) + "\n")
    _, stderr = cli("run", bad, expect=2)
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.run(bad)
    assert isinstance(e.value, ValueError) and isinstance(e.value, rackdrill.Error)
    assert e.value.file == str(bad)
    assert e.value.key == "drillstring.pipe_od"
    assert e.value.reason and e.value.reason in str(e.value)
    assert e.value.exit_code == 2
    assert stderr.strip() == f"rackdrill: error: {e.value}"


def test_bad_survey_rows_and_stations_name_the_line_and_the_field(tmp_path):
    csv_file = tmp_path / "bad.csv"
    csv_file.write_text("md,inc,azi\n0,0,0\n100,5,10\n90,6,10\n")
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.torque_drag(csv_file, WELLS / "example_string.toml")
    assert (e.value.file, e.value.key) == (str(csv_file), "line 4")
    _, stderr = cli("torque-drag", "--survey", csv_file,
                    "--string", WELLS / "example_string.toml", expect=2)
    assert stderr.strip() == f"rackdrill: error: {e.value}"

    xml = tmp_path / "bad.xml"
    text = (WELLS / "example_survey.xml").read_text()
    first = text.index("<incl")
    second = text.index("<incl", first + 1)
    end = text.index("</incl>", second)
    xml.write_text(text[:text.index(">", second) + 1] + "abc" + text[end:])
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.torque_drag(xml, WELLS / "example_string.toml")
    assert e.value.file == str(xml)
    assert e.value.key.startswith("station 2 ") and e.value.key.endswith(": incl"), e.value.key


def test_missing_file_and_bad_arguments_raise_input_error(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.run(missing)
    assert (e.value.file, e.value.key) == (str(missing), None)
    assert "cannot read" in e.value.reason
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.run(SCENARIOS / "tripping_out.toml", model="quick")
    assert e.value.key == "model" and "analytical, prototype, both" in e.value.reason
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.validate(case="nope")
    assert "derrick" in str(e.value)
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.sweep(SCENARIOS / "vertical_stick_slip.toml", {"drive.top_speed": (6, 4, 2)})
    assert e.value.key == "grid" and "below MIN" in e.value.reason
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.sweep(SCENARIOS / "horizontal_stick_slip.toml",
                        {"axial.applied_wob": (1e5, 1e5, 1)})
    assert e.value.key == "well"
    with pytest.raises(rackdrill.InputError) as e:
        rackdrill.sweep(SCENARIOS / "tripping_out.toml", {"rig.engaged_motors": (4, 8, 4)})
    assert e.value.key == "rig.engaged_motors" and "whole" in e.value.reason
