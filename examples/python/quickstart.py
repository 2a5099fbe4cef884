"""trackride from Python: a vehicle, its modes, its transmissibility (plotted), the absorbed
power against speed over a random terrain, and the ride-limited speed.

    pip install ./crates/trackride-py matplotlib
    python examples/python/quickstart.py [OUT_DIR]

Writes OUT_DIR/transmissibility.png (and absorbed_power.png) when matplotlib is installed.
"""

import pathlib
import sys

import trackride

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
out.mkdir(parents=True, exist_ok=True)

# The M113 A1 with softer torsion bars (9 kN m/rad instead of 9.884).
vehicle = trackride.Vehicle.preset("m113a1").with_overrides({"stations[*].trailing_arm.k_theta_nm_per_rad": 9000})

modes = trackride.modes(vehicle, model="IV")
print(modes.to_pandas()[["label", "undamped_hz", "damped_hz", "damping_ratio"]].round(3))

# Transmissibility of the locally linearized model (thesis §4.6), in-phase input.
frf = trackride.frf(vehicle, model="IV", linearize=True, grid="0.2:20:0.1")
for peak in trackride.peaks(vehicle, model="IV", linearize=True):
    print(f"{peak.output:24s} {peak.peak:4s} peak {peak.transmissibility:.3f} at {peak.frequency_hz:.1f} Hz")

# Absorbed power at the driver's seat over pasture against speed, and the 6 W ride limit.
ride = trackride.ride(vehicle, model="IV", terrain="pasture", speeds="5:40:5")
print(ride.to_pandas()[["total_10hz_w", "total_w", "iso_vertical_wk_m_s2"]].round(3))
limit = trackride.ride_limit(vehicle, model="IV", terrain="pasture", speeds="2:40:2")
print(f"ride-limited speed (6 W, 0.1-10 Hz): {limit.speed_kmh[0]:.2f} km/h")

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib not installed: no plots")
else:
    fig, ax = plt.subplots()
    for name, response in frf.outputs.items():
        ax.plot(frf.frequency_hz, response.magnitude, label=name)
    ax.set(xlabel="frequency (Hz)", ylabel="transmissibility", title="M113 A1, Model IV, linearized")
    ax.legend()
    fig.savefig(out / "transmissibility.png", dpi=100)
    fig, ax = plt.subplots()
    ax.plot(ride.speed_kmh, ride.total_10hz_w, marker="o")
    ax.axhline(6.0, linestyle="--")
    ax.set(xlabel="speed (km/h)", ylabel="absorbed power 0.1-10 Hz (W)", title="pasture")
    fig.savefig(out / "absorbed_power.png", dpi=100)
    print(f"plots written to {out}")
