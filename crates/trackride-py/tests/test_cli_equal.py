"""The package's results against the CLI's JSON for the same inputs, equal to the last bit.

Both call the same library; these tests check that the package reads its options as the CLI
reads its flags (names, defaults) and hands the results over unchanged.
"""

import csv
import io
import json
import subprocess

import numpy as np
import pytest

import trackride


def run_cli(cli, *args, cwd=None):
    done = subprocess.run([cli, *args], capture_output=True, text=True, cwd=cwd, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def cli_json(cli, *args):
    return json.loads(run_cli(cli, *args, "--format", "json"))


def plain(value):
    """numpy arrays as lists of Python floats, recursively (what json.loads gives)."""
    if isinstance(value, np.ndarray):
        return [float(x) for x in value]
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value


def same(python_part, cli_document, keys=None):
    """The keys of the package's part equal the CLI's, exactly (floats compared with ==)."""
    mine = plain(python_part)
    keys = keys or list(mine)
    assert {k: mine[k] for k in keys} == {k: cli_document[k] for k in keys}


def test_modes(cli, a1):
    doc = cli_json(cli, "modes", "--vehicle", "m113a1", "--model", "IV")
    same(trackride.modes(a1, model="IV").raw, doc, ["vehicle", "model", "damping", "coordinates", "modes"])
    doc = cli_json(cli, "modes", "--vehicle", "m113a2", "--model", "III", "--damping", "30000")
    same(trackride.modes(trackride.Vehicle.preset("m113a2"), model="III", damping=30000).raw, doc,
         ["damping", "modes"])


def test_frf_linear_and_linearized(cli, a1):
    doc = cli_json(cli, "frf", "--vehicle", "m113a1", "--model", "IV")
    same(trackride.frf(a1, model="IV").raw["response"], doc)
    doc = cli_json(cli, "frf", "--vehicle", "m113a1", "--model", "IV", "--linearize", "--grid", "0.5:15:0.5",
                   "--outputs", "hull-bounce,wheel-1,arm-rotation-2")
    f = trackride.frf(a1, model="IV", linearize=True, grid="0.5:15:0.5", outputs="hull-bounce,wheel-1,arm-rotation-2")
    same(f.raw["response"], doc)
    doc = cli_json(cli, "frf", "--vehicle", "m113a1", "--model", "II", "--input", "moving", "--speed-kmh", "20",
                   "--log-grid", "0.5:20:30")
    same(trackride.frf(a1, model="II", input="moving", speed_kmh=20, log_grid="0.5:20:30").raw["response"], doc)


def test_peaks_with_overrides(cli, a1):
    doc = cli_json(cli, "peaks", "--vehicle", "m113a1", "--model", "IV", "--linearize",
                   "--set", "stations[*].trailing_arm.k_theta_nm_per_rad=9000")
    v = a1.with_overrides({"stations[*].trailing_arm.k_theta_nm_per_rad": 9000})
    same(trackride.peaks(v, model="IV", linearize=True).raw, doc, ["vehicle", "model", "peaks"])


def test_validate_linearization(cli, a1):
    doc = cli_json(cli, "validate-linearization", "--vehicle", "m113a1", "--model", "IV", "--grid", "2,8")
    same(trackride.validate_linearization(a1, model="IV", grid=[2, 8]).raw["comparison"], doc,
         ["amplitude_m", "frequencies_hz", "outputs", "settled"])


def test_ride_and_psd(cli, a1):
    doc = cli_json(cli, "ride", "--vehicle", "m113a1", "--model", "IV", "--terrain", "pasture", "--speeds", "5:25:10",
                   "--band", "4:8")
    same(trackride.ride(a1, model="IV", terrain="pasture", speeds="5:25:10", bands=[(4, 8)]).raw["report"], doc)
    doc = cli_json(cli, "ride", "--vehicle", "m113a1", "--model", "III", "--terrain", "belgian-pave",
                   "--linearization", "harmonic", "--speed-kmh", "20", "--max-hz", "30")
    r = trackride.ride(a1, model="III", terrain="belgian-pave", linearization="harmonic", speed_kmh=20, max_hz=30)
    same(r.raw["report"], doc)
    doc = cli_json(cli, "psd", "--vehicle", "m113a1", "--model", "IV", "--terrain", "plowed-field",
                   "--roughness-scale", "0.5")
    same(trackride.psd(a1, model="IV", terrain="plowed-field", roughness_scale=0.5).raw["spectra"], doc)


def test_ride_limit(cli, a1):
    doc = cli_json(cli, "ride-limit", "--vehicle", "m113a1", "--model", "IV", "--terrain", "pasture",
                   "--speeds", "2:30:4", "--roughness-scales", "0.5,1")
    r = trackride.ride_limit(a1, model="IV", terrain="pasture", speeds="2:30:4", roughness_scales=[0.5, 1])
    mine = plain(r.raw)
    assert mine["limit_w"] == doc["limit_w"] and mine["band_hz"] == doc["band_hz"]
    for p, c in zip(mine["curve"], doc["curve"]):
        expected = {k: v for k, v in c.items() if k not in ("not_reached_up_to_kmh", "note")}
        assert p["point"] == expected
        assert (p["not_reached_up_to_kmh"], p["note"]) == (c["not_reached_up_to_kmh"], c["note"])


def test_harmonic(cli, a1):
    doc = cli_json(cli, "harmonic", "--vehicle", "m113a1", "--model", "IV", "--freqs", "1,2.5,11", "--comfort")
    h = trackride.harmonic(a1, model="IV", freqs=[1, 2.5, 11], comfort=True)
    same(h.raw["response"], doc)


def test_monte_carlo(cli, a1):
    doc = cli_json(cli, "monte-carlo", "--vehicle", "m113a1", "--model", "I", "--terrain", "pasture", "--length", "120")
    m = trackride.monte_carlo(a1, model="I", terrain="pasture", length=120)
    same(m.raw, doc, ["speed_kmh", "readings"])


def test_transient_summary_and_record(cli, a1, tmp_path):
    out = tmp_path / "run"
    run_cli(cli, "transient", "--vehicle", "m113a1", "--model", "IV", "--obstacle", "block", "--height", "0.1",
            "--length", "0.6", "--speed-kmh", "12", "--out", str(out))
    summary = json.loads((out / "summary.json").read_text())
    t = trackride.transient(a1, model="IV", obstacle="block", height=0.1, length=0.6, speed_kmh=12)
    same(t.raw, summary, ["speed_kmh", "options", "integrator_stats", "channels"])
    assert plain(t.raw["driver_seat"]) == summary["driver_seat"]
    rows = list(csv.reader(io.StringIO((out / "transient.csv").read_text()), delimiter=","))
    header = [h for h in rows[0] if not h.startswith("#")]
    body = [r for r in rows[1:] if r and not r[0].startswith("#")]
    if rows[0][0].startswith("#"):  # the run comment first
        header, body = body[0], body[1:]
    assert header[1:] == list(t.channels)
    # The CSV holds 10 significant digits: the package's values, so rounded, are the file's.
    for k in (0, len(body) // 2, len(body) - 1):
        for name, text in zip(header[1:], body[k][1:]):
            assert float(f"{t.channels[name][k]:.9e}") == float(text), (name, k)


def test_terrain_synthesis(cli, tmp_path):
    out = tmp_path / "profile.csv"
    run_cli(cli, "terrain", "synth", "pasture", "--length", "100", "--seed", "7", "--out", str(out))
    lines = [l for l in out.read_text().splitlines() if l and not l.startswith("#")][1:]
    p = trackride.terrain.synthesize("pasture", length=100, seed=7)
    assert len(lines) == p.distance_m.size
    for line, x, h in zip(lines, p.distance_m, p.height_m):
        dx, dh = line.split(",")
        assert float(dx) == round(x, 4) and float(dh) == float(f"{h:.6e}")


def test_sweep_is_the_cli_file_byte_for_byte(cli, tmp_path):
    from conftest import DATA
    study = tmp_path / "study.toml"
    study.write_text((DATA / "sweep_200.toml").read_text())
    out = tmp_path / "cli.csv"
    subprocess.run([cli, "sweep-study", "study.toml", "--out", "cli.csv"], cwd=tmp_path, check=True,
                   capture_output=True, timeout=600)
    import os
    here = os.getcwd()
    os.chdir(tmp_path)
    try:
        mine = trackride.sweep("study.toml").csv()
        shard = trackride.sweep("study.toml", shard=(2, 3)).csv()
    finally:
        os.chdir(here)
    assert mine == out.read_text()
    subprocess.run([cli, "sweep-study", "study.toml", "--shard", "2/3", "--out", "shard.csv"], cwd=tmp_path,
                   check=True, capture_output=True, timeout=600)
    assert shard == (tmp_path / "shard.csv").read_text()


SWEEP_FLAGS = ["--vehicle", "m113a1", "--model", "IV", "--set", "hull.mass_kg=9000",
               "--vary", "shock_absorbers[1].c1_ns_per_m=20000:60000:10", "--vary", "track.inter_wheel_stiffness_n_per_m=40000:90000:5",
               "--terrains", "pasture,belgian-pave", "--speeds", "10,20", "--metrics", "total_w,iso_vertical_wk_m_s2,pitch_hz",
               "--band", "4:8", "--linearization", "linear"]


def flag_sweep(vehicle):
    return trackride.define_sweep(
        vehicle.with_overrides({"hull.mass_kg": 9000}), model="IV",
        vary=["shock_absorbers[1].c1_ns_per_m=20000:60000:10", ("track.inter_wheel_stiffness_n_per_m", 40000, 90000, 5)],
        terrains=["pasture", "belgian-pave"], speeds=[10, 20], metrics=["total_w", "iso_vertical_wk_m_s2", "pitch_hz"],
        bands=[(4, 8)], linearization="linear")


def test_a_vehicle_sweep_is_the_cli_sweep_file_byte_for_byte(cli, a1, tmp_path):
    out = tmp_path / "cli.csv"
    run_cli(cli, "sweep", *SWEEP_FLAGS, "--out", str(out))
    s = flag_sweep(a1)
    assert s.case_count == 200
    assert trackride.sweep(s).csv() == out.read_text()
    run_cli(cli, "sweep", *SWEEP_FLAGS, "--shard", "3/4", "--out", str(tmp_path / "shard.csv"))
    assert trackride.sweep(s, shard=(3, 4)).csv() == (tmp_path / "shard.csv").read_text()
