"""Bad input raises trackride.InputError (a ValueError) naming the file, line and field; a
failed computation a ComputationError; an impossible output an OutputError; never a panic."""

import pathlib
import warnings

import pytest

import trackride
from conftest import DATA, ROOT

BAD = ROOT / "crates" / "trackride" / "tests" / "data" / "bad_vehicles"


def raises(cls, call, **attributes):
    with pytest.raises(cls) as caught:
        call()
    error = caught.value
    assert isinstance(error, trackride.TrackrideError)
    for name, expected in attributes.items():
        assert getattr(error, name) == expected, (name, getattr(error, name), str(error))
    return error


def test_a_negative_mass_names_file_line_and_field():
    path = BAD / "hull_mass_negative.toml"
    e = raises(trackride.InputError, lambda: trackride.Vehicle.load(path), file=str(path), field="hull.mass_kg",
               line=5)
    assert isinstance(e, ValueError) and "must be positive" in str(e)


def test_a_syntax_error_names_file_and_line():
    path = BAD / "syntax_error.toml"
    e = raises(trackride.InputError, lambda: trackride.Vehicle.load(path), file=str(path))
    assert e.line is not None and e.kind == "Vehicle"


def test_an_unknown_field_in_a_toml_text_names_its_table():
    text = (BAD / "unknown_field_station.toml").read_text()
    e = raises(trackride.InputError, lambda: trackride.Vehicle.from_toml(text, "mine.toml"), file="mine.toml")
    assert "wheel_diamter_m" in str(e) and e.line is not None


def test_an_unknown_preset_lists_the_presets():
    e = raises(trackride.InputError, lambda: trackride.Vehicle.preset("m113a3"), field="name")
    assert "m113a1" in str(e)


def test_a_missing_file_is_an_input_error():
    raises(trackride.InputError, lambda: trackride.Vehicle.load("/no/such/vehicle.toml"))


def test_an_override_of_an_unknown_field(a1):
    raises(trackride.InputError, lambda: a1.with_overrides({"hull.mas_kg": 1.0}), field="hull.mas_kg")


def test_an_override_that_makes_the_vehicle_invalid(a1):
    raises(trackride.InputError, lambda: a1.with_overrides({"hull.mass_kg": -5}), field="hull.mass_kg")


def test_an_override_the_model_never_reads(a1):
    v = a1.with_overrides({"track.inter_wheel_stiffness_n_per_m": 50000})
    e = raises(trackride.InputError, lambda: trackride.modes(v, model="I"),
               field="track.inter_wheel_stiffness_n_per_m")
    assert "does not read" in str(e)


@pytest.mark.parametrize("call, field", [
    (lambda v: trackride.modes(v, model="V"), "model"),
    (lambda v: trackride.modes(v, model="IV", damping="-5"), "damping"),
    (lambda v: trackride.modes(v, model="IV", linkage_reading="poetic"), "linkage_reading"),
    (lambda v: trackride.frf(v, model="IV", outputs="hull-bouncy"), "outputs"),
    (lambda v: trackride.frf(v, model="IV", input="sideways"), "input"),
    (lambda v: trackride.frf(v, model="IV", grid="1:x"), "grid"),
    (lambda v: trackride.frf(v, model="IV", bump_stops="sometimes"), "bump_stops"),
    (lambda v: trackride.ride(v, model="IV", terrain="moon"), "terrain"),
    (lambda v: trackride.ride(v, model="IV", terrain="pasture", linearization="fuzzy"), "linearization"),
    (lambda v: trackride.ride(v, model="IV", terrain="pasture", amplitude_m=0.02), "amplitude_m"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10), "obstacle"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="ramp", height=0.1), "obstacle"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="block", height=0.1), "length"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="semicircle", height=0.1,
                                   integrator="euler"), "integrator"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="semicircle", height=0.1,
                                   dampers="magic"), "dampers"),
    (lambda v: trackride.ride_limit(v, model="IV", terrain="pasture", speeds=[]), "speeds"),
    (lambda v: trackride.ride_limit(v, model="IV", terrain="pasture", speeds=[5, 2000]), "speeds"),
    (lambda v: trackride.frf(v, model="IV", log_grid="a:1:100:50"), "log_grid"),
    (lambda v: trackride.frf(v, model="IV", log_grid="1:100:50:"), "log_grid"),
    (lambda v: trackride.frf(v, model="IV", input="moving", speed_kmh=5000), "speed_kmh"),
    (lambda v: trackride.ride(v, model="IV", terrain="pasture", bands=[(5, 5)]), "bands"),
    (lambda v: trackride.ride(v, model="IV", terrain="pasture", bands=[(float("nan"), 5)]), "bands"),
    (lambda v: trackride.monte_carlo(v, model="I", terrain="pasture", speed_kmh=0), "speed_kmh"),
    (lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="semicircle", height=0.1,
                                   contact_model="sticky"), "contact_model"),
    (lambda v: trackride.define_sweep(v, model="IV", vary=["hull.mass_kg=8000:9000:2"], bands=[(8, 4)]), "bands"),
])
def test_bad_arguments_name_their_argument(a1, call, field):
    e = raises(trackride.InputError, lambda: call(a1), field=field)
    assert isinstance(e, ValueError)


@pytest.mark.parametrize("call", [
    lambda v: trackride.frf(v, model="IV", grid=[0.0, 1.0]),
    lambda v: trackride.frf(v, model="IV", input="moving"),
    lambda v: trackride.frf(v, model="IV", input="wheel:9"),
    lambda v: trackride.frf(v, model="IV", linearize=True, amplitude=-1.0),
    lambda v: trackride.ride(v, model="IV", terrain="pasture", speed_kmh=-15),
    lambda v: trackride.ride(v, model="IV", terrain="pasture", max_hz=5),
    lambda v: trackride.ride(v, model="IV", terrain="pasture", bands=[(30, 40)]),
    lambda v: trackride.harmonic(v, model="IV", freqs=[-1.0]),
    lambda v: trackride.transient(v, model="IV", speed_kmh=10, obstacle="semicircle", height=0.1,
                                  channels=["no_such_channel"]),
    lambda v: trackride.ride_limit(v, model="IV", terrain="pasture", limit_w=-6),
    lambda v: trackride.terrain.synthesize("pasture", length=-1),
])
def test_impossible_options_are_refused_before_any_work(a1, call):
    e = raises(trackride.InputError, lambda: call(a1))
    assert e.kind and str(e)


def test_a_study_file_with_an_unknown_metric(tmp_path):
    study = tmp_path / "s.toml"
    study.write_text((DATA / "sweep_200.toml").read_text().replace('"pitch_hz"', '"pitch_hertz"'))
    e = raises(trackride.InputError, lambda: trackride.sweep(study))
    assert "pitch_hertz" in str(e)


def test_records_of_a_sweep_must_cover_every_case_once():
    s = trackride.study(DATA / "sweep_200.toml")
    with warnings.catch_warnings():
        records = s.run([0, 1, 2])
    raises(trackride.InputError, lambda: s.csv(records), field="records")
    raises(trackride.InputError, lambda: s.csv(records + records[:1], shard=None), field="records")


def test_a_run_that_cannot_finish_is_a_computation_error(a1):
    e = raises(trackride.ComputationError, lambda: trackride.transient(
        a1, model="IV", speed_kmh=10, obstacle="semicircle", height=0.2, max_seconds=1e-4, duration=100,
        integrator="rk4", dt=1e-5))
    assert isinstance(e, RuntimeError) and "wall-clock" in str(e)


def test_reproduce_refuses_to_replace_a_file(tmp_path):
    target = tmp_path / "not_a_dir"
    target.write_text("keep me")
    e = raises(trackride.OutputError, lambda: trackride.reproduce(target))
    assert isinstance(e, OSError) and target.read_text() == "keep me"


def test_errors_pickle_with_their_attributes():
    import pickle
    try:
        trackride.Vehicle.load(BAD / "hull_mass_negative.toml")
    except trackride.InputError as e:
        again = pickle.loads(pickle.dumps(e))
        assert (type(again), str(again), again.field, again.line) == (type(e), str(e), e.field, e.line)


def test_a_sweep_rebuilt_from_a_changed_file_is_refused(a1, tmp_path):
    import pickle
    vehicle_file = tmp_path / "v.toml"
    vehicle_file.write_text(a1.to_toml())
    study = tmp_path / "s.toml"
    study.write_text((DATA / "sweep_200.toml").read_text().replace('vehicle = "m113a1"', 'vehicle = "v.toml"'))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        s = trackride.study(study)
        sent = pickle.dumps(s)
        assert pickle.loads(sent).spec == s.spec  # the same files: the same sweep
        vehicle_file.write_text(a1.with_overrides({"hull.pitch_inertia_kg_m2": 17000.0}).to_toml())
        e = raises(trackride.InputError, lambda: pickle.loads(sent), field="sweep")
    assert "not the one sent" in str(e)


def test_numpy_numbers_are_override_values(a1):
    import numpy as np
    v = a1.with_overrides({"hull.mass_kg": np.float64(9000.0), "shock_absorbers[1].stations": np.array([1, 2, 5]).tolist()})
    assert v.to_dict()["hull"]["mass_kg"] == 9000.0
    assert a1.with_overrides({"hull.mass_kg": np.int64(9000)}) == v.with_overrides({"shock_absorbers[1].stations": [1, 5]})
