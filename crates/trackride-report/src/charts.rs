//! The figure of each analysis's result: mode shapes, transient accelerations, absorbed power
//! against speed or frequency, terrain spectra, ride-limited speed, absorbed-power density.

use crate::Error;
use crate::output::sig;
use crate::plot::{Axis, Chart, Series, Style};
use trackride::frequency::request::FrequencyResponse;
use trackride::mobility::shock::ShockLimit;
use trackride::modal::Mode;
use trackride::model::{ModelKind, OutputKind};
use trackride::monte_carlo::TimeDomainPower;
use trackride::ride::limit::{LimitWindow, RoughnessPoint};
use trackride::ride::quality::RideQuality;
use trackride::ride::request::{ResponseSpectra, RideAtSpeed};
use trackride::terrain::spectrum::TerrainSpectrum;
use trackride::transient::TransientResult;
use trackride::transient::request::{HarmonicResponse, LinearizationComparison};

/// What a figure's title names: the vehicle, the model (`I` … `IV`) and the terrain.
#[derive(Debug, Clone, Copy)]
pub struct Labels<'a> {
    /// The vehicle's name.
    pub vehicle: &'a str,
    /// The model, `I` … `IV`.
    pub model: &'a str,
    /// The terrain's name.
    pub terrain: &'a str,
}

/// Mode shapes, one series per mode over the coordinates, each scaled to a largest component of 1.
pub fn mode_chart(vehicle: &str, model: ModelKind, coordinates: &[String], modes: &[Mode]) -> Chart {
    let series = modes
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let largest = m.shape.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let scale = if largest > 0.0 { 1.0 / largest } else { 1.0 };
            let points = m.shape.iter().enumerate().map(|(j, v)| ((j + 1) as f64, v * scale)).collect();
            Series::line(format!("{} {} ({} Hz)", m.index, m.label, sig(m.undamped_hz, 3)), points, k)
        })
        .flat_map(|s| [s.clone(), Series { label: String::new(), ..s.styled(Style::Markers) }])
        .collect();
    Chart::new(
        format!("{vehicle} Model {model}: undamped mode shapes"),
        Axis::categorical("coordinate", coordinates.to_vec()),
        Axis::linear("mode shape (largest component = 1; m or rad)"),
        series,
    )
}

/// The driver's vertical acceleration and the hull c.g. bounce acceleration against time.
pub fn acceleration_chart(title: &str, result: &TransientResult) -> Chart {
    let series = [("driver_vertical_acc_m_s2", "driver vertical"), ("y_h_acc_m_s2", "hull c.g. bounce")]
        .iter()
        .enumerate()
        .filter_map(|(k, (name, label))| {
            result
                .channel(name)
                .map(|c| Series::line(*label, result.time.iter().copied().zip(c.values.iter().copied()).collect(), k))
        })
        .collect();
    Chart::new(title, Axis::linear("time (s)"), Axis::linear("acceleration (m/s², positive down)"), series)
}

/// Absorbed power at the driver's seat (W): against speed (km/h, `over_speed`), or per 0.1 Hz
/// bin at the one speed of `results`; `what` heads the title (vehicle, model, terrain).
pub fn ride_chart(what: &str, results: &[RideAtSpeed], over_speed: bool) -> Chart {
    let results: Vec<&RideQuality> = results.iter().map(|r| &r.quality).collect();
    // The band of vertical_w, horizontal_w, total_w and of the per-bin contributions: every bin.
    let band = results.first().map_or(String::new(), |q| {
        let (lo, hi) =
            (q.frequencies_hz.first().copied().unwrap_or(0.0), q.frequencies_hz.last().copied().unwrap_or(0.0));
        // Bin centres to the millihertz, without padding: "0.1-20 Hz".
        let hz = |f: f64| (f * 1000.0).round() / 1000.0;
        format!("{}-{} Hz", hz(lo), hz(hi))
    });
    if over_speed {
        let pick = |f: fn(&RideQuality) -> f64| results.iter().map(|q| (q.speed_kmh, f(q))).collect::<Vec<_>>();
        let mut lines = vec![
            Series::line(format!("vertical, {band}"), pick(|q| q.vertical_w), 0),
            Series::line(format!("fore-aft, {band}"), pick(|q| q.horizontal_w), 1),
            Series::line(format!("total, {band}"), pick(|q| q.total_w), 2),
        ];
        // The total over 0.1–10 Hz (the band of the 6 W criterion), where it was computed.
        let ten = |q: &RideQuality| q.bands.iter().find(|b| b.low_hz == 0.1 && b.high_hz == 10.0).map(|b| b.total_w);
        if results.iter().all(|q| ten(q).is_some()) {
            let points = results.iter().filter_map(|q| Some((q.speed_kmh, ten(q)?))).collect();
            lines.push(Series::line("total, 0.1-10 Hz", points, 3).styled(Style::Dashed));
        }
        let series = lines
            .into_iter()
            .flat_map(|s| [s.clone(), Series { label: String::new(), ..s.styled(Style::Markers) }])
            .collect();
        return Chart::new(
            format!("{what}: absorbed power at the driver's seat, {band}"),
            Axis::linear_from_zero("speed (km/h)"),
            Axis::linear_from_zero("absorbed power (W)"),
            series,
        );
    }
    let mut series = Vec::new();
    if let Some(q) = results.first() {
        let bins = |v: &[f64]| q.frequencies_hz.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
        series.push(Series::line("vertical", bins(&q.vertical_contributions_w), 0).styled(Style::Bars(0.1)));
        series.push(Series::line("fore-aft", bins(&q.horizontal_contributions_w), 1).styled(Style::Bars(0.1)));
    }
    let speed = results.first().map_or(String::new(), |q| format!(" at {} km/h", q.speed_kmh));
    Chart::new(
        format!("{what}{speed}: absorbed power per 0.1 Hz bin, {band}"),
        Axis::linear_from_zero("frequency (Hz)"),
        Axis::linear_from_zero("absorbed power (W)"),
        series,
    )
}

/// The roughness PSD of `spectrum` (named `name`, m³), log-log: a curve over the range of the
/// spatial `frequencies` (cycles/m; a factor 3 either side of a single one) and markers at
/// `frequencies` themselves. An error if the range cannot be gridded (frequencies not positive,
/// or so large that the range overflows).
pub fn spectrum_chart(name: &str, spectrum: &TerrainSpectrum, frequencies: &[f64]) -> crate::Result<Chart> {
    let lo = frequencies.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = frequencies.iter().copied().fold(0.0_f64, f64::max);
    let (lo, hi) = if hi > lo { (lo, hi) } else { (lo / 3.0, lo * 3.0) };
    let grid = trackride::frequency::log_grid(lo, hi, 200).map_err(|_| {
        let compact = trackride::numbers::compact;
        crate::Error::Refused(format!(
            "spatial frequencies from {} to {} cycles/m cannot be drawn on a logarithmic axis",
            compact(lo),
            compact(hi)
        ))
    })?;
    let curve = grid.into_iter().map(|w| (w, spectrum.psd(w))).collect();
    let marks = frequencies.iter().map(|&w| (w, spectrum.psd(w))).collect();
    Ok(Chart::new(
        format!("Roughness spectrum: {name}"),
        Axis::log("spatial frequency Ω (cycles/m)"),
        Axis::log("roughness PSD Φ(Ω) (m³)"),
        vec![Series::line(name, curve, 0), Series::line("listed frequencies", marks, 1).styled(Style::Markers)],
    ))
}

/// The `ride-limit` plot: for one roughness, the swept total absorbed power against speed, the
/// limit (dashed), every speed window over it (a segment on the limit line) and the first
/// crossing; for several, the ride-limited speed against rms elevation with the other window
/// edges as markers (roughnesses without a crossing inside the sweep left out: over the limit
/// already at its lowest speed, or below it at every speed). `band_hz` is the criterion's band
/// (Hz), `limit_w` its limit (W). Refused if no roughness has a crossing to draw.
pub fn limit_chart(
    curve: &[RoughnessPoint],
    labels: &Labels,
    band_hz: (f64, f64),
    limit_w: f64,
) -> Result<Chart, Error> {
    let (vehicle, model) = (labels.vehicle, labels.model);
    let band = format!("{}-{} Hz", band_hz.0, band_hz.1);
    let terrain = |p: &RoughnessPoint| {
        if p.scale == 1.0 { labels.terrain.to_string() } else { format!("{} × {}", labels.terrain, p.scale) }
    };
    if let [point] = curve {
        let sweep = &point.limit.sweep;
        let speeds = || sweep.iter().map(|p| p.0);
        let (lo, hi) = (speeds().fold(f64::INFINITY, f64::min), speeds().fold(0.0_f64, f64::max));
        let mut series = vec![
            Series::line(format!("total absorbed power, {band}"), sweep.clone(), 0),
            Series::line(format!("limit {} W", limit_w), vec![(lo, limit_w), (hi, limit_w)], 1).styled(Style::Dashed),
        ];
        // Each window over the limit as a segment on the limit line, its ends marked.
        for (k, w) in point.limit.windows.iter().enumerate() {
            let n = point.limit.windows.len();
            let label = if k == 0 {
                format!("at or above the limit ({n} speed window{})", if n == 1 { "" } else { "s" })
            } else {
                String::new()
            };
            let ends = vec![(w.from_kmh, limit_w), (w.to_kmh, limit_w)];
            series.push(Series::line(label, ends.clone(), 3));
            series.push(Series::line(String::new(), ends, 3).styled(Style::Markers));
        }
        if let Some(v) = point.limit.speed_kmh {
            series
                .push(Series::line(format!("ride-limited {v:.1} km/h"), vec![(v, limit_w)], 2).styled(Style::Markers));
        }
        return Ok(Chart::new(
            format!("{vehicle}, Model {model}, {}: absorbed power against speed", terrain(point)),
            Axis::linear_from_zero("speed (km/h)"),
            Axis::linear_from_zero("total absorbed power (W)"),
            series,
        ));
    }
    let mut points: Vec<(f64, f64)> = curve
        .iter()
        .filter(|p| !p.limit.above_at_lowest)
        .filter_map(|p| Some((100.0 * p.rms_elevation_m, p.limit.speed_kmh?)))
        .collect();
    if points.is_empty() {
        return Err(Error::Refused(
            "--plot: no roughness scale has a ride-limited speed inside the speed sweep (see the table); widen --speeds or change --roughness-scales"
                .into(),
        ));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let line = Series::line("ride-limited speed", points.clone(), 0);
    let mut series = vec![line, Series::line("computed points", points, 0).styled(Style::Markers)];
    // The other edges of the windows over the limit: where the power falls back below it, and
    // where it reaches it again.
    let edges = |pick: fn(&[LimitWindow]) -> Vec<f64>| -> Vec<(f64, f64)> {
        let mut e: Vec<(f64, f64)> = curve
            .iter()
            .filter(|p| !p.limit.above_at_lowest)
            .flat_map(|p| pick(&p.limit.windows).into_iter().map(move |v| (100.0 * p.rms_elevation_m, v)))
            .collect();
        e.sort_by(|a, b| a.0.total_cmp(&b.0));
        e
    };
    let below = edges(|ws| ws.iter().filter(|w| !w.to_highest).map(|w| w.to_kmh).collect());
    let again = edges(|ws| ws.iter().skip(1).map(|w| w.from_kmh).collect());
    if !below.is_empty() {
        series.push(Series::line("back below the limit", below, 1).styled(Style::Markers));
    }
    if !again.is_empty() {
        series.push(Series::line("over the limit again", again, 3).styled(Style::Markers));
    }
    Ok(Chart::new(
        format!("{vehicle}, Model {model}, scaled {}: ride-limited speed ({} W, {band})", labels.terrain, limit_w),
        Axis::linear("rms elevation, 0.05-5 cycles/m (cm)"),
        Axis::linear_from_zero("ride-limited speed (km/h)"),
        series,
    ))
}

/// The `monte-carlo` plot: absorbed-power density against frequency, vertical and fore-aft,
/// from the time domain's Welch spectra (solid) and, drawn over them, the frequency domain's
/// bins (dashed, in other colours), at `speed_kmh` (km/h); `bin_hz` (Hz) turns the frequency
/// domain's power per bin (W) into a density (W/Hz).
pub fn density_chart(fd: &RideQuality, td: &TimeDomainPower, labels: &Labels, speed_kmh: f64, bin_hz: f64) -> Chart {
    let d = &td.density;
    let welch = |v: &[f64]| d.frequencies_hz.iter().copied().zip(v.iter().copied()).collect();
    let bins = |v: &[f64]| fd.frequencies_hz.iter().zip(v).map(|(f, w)| (*f, w / bin_hz)).collect();
    Chart::new(
        format!(
            "{}, Model {}, {} at {speed_kmh} km/h: where the power is",
            labels.vehicle, labels.model, labels.terrain
        ),
        Axis::linear("frequency (Hz)"),
        Axis::log("absorbed power density (W/Hz)"),
        vec![
            Series::line("vertical, time domain", welch(&d.vertical_w_per_hz), 0),
            Series::line("fore-aft, time domain", welch(&d.horizontal_w_per_hz), 1),
            Series::line("vertical, statistical", bins(&fd.vertical_contributions_w), 2).styled(Style::Dashed),
            Series::line("fore-aft, statistical", bins(&fd.horizontal_contributions_w), 3).styled(Style::Dashed),
        ],
    )
}

/// The magnitude of every output of `response` against frequency (a log frequency axis if
/// `log_frequency`), titled `title`.
pub fn response_chart(title: String, response: &FrequencyResponse, log_frequency: bool) -> Chart {
    let series = response
        .outputs
        .iter()
        .enumerate()
        .map(|(j, o)| {
            let points = response.frequencies_hz.iter().copied().zip(o.magnitude.iter().copied()).collect();
            Series::line(format!("{} ({}/m)", o.output, o.unit_per_m), points, j)
        })
        .collect();
    let frequency = if log_frequency { Axis::log("frequency (Hz)") } else { Axis::linear("frequency (Hz)") };
    Chart::new(title, frequency, Axis::linear_from_zero("magnitude per metre of input"), series)
}

/// The locally linearized magnitudes (lines) against those of direct integration (markers) of
/// a linearization check, on `vehicle` and `model` (`I` … `IV`).
pub fn linearization_check_chart(vehicle: &str, model: &str, comparison: &LinearizationComparison) -> Chart {
    let mut series = Vec::new();
    for (j, o) in comparison.outputs.iter().enumerate() {
        let points = |v: &[f64]| comparison.frequencies_hz.iter().copied().zip(v.iter().copied()).collect();
        series.push(Series::line(format!("{} linearized", o.output), points(&o.linearized), j));
        series.push(Series::line(format!("{} direct", o.output), points(&o.direct), j).styled(Style::Markers));
    }
    Chart::new(
        format!("{vehicle} Model {model}: linearized vs direct integration, {} m", comparison.amplitude_m),
        Axis::linear("frequency (Hz)"),
        Axis::linear_from_zero("magnitude per metre of input"),
        series,
    )
}

/// The nonlinear steady-state amplitude of each of `outputs` per input amplitude
/// `amplitude_m` (m) against frequency, on `vehicle` and `model` (`I` … `IV`).
pub fn harmonic_chart(
    vehicle: &str,
    model: &str,
    outputs: &[OutputKind],
    response: &HarmonicResponse,
    amplitude_m: f64,
) -> Chart {
    let series = outputs
        .iter()
        .enumerate()
        .map(|(j, k)| {
            let points = response.points.iter().map(|p| (p.frequency_hz, p.amplitude[j] / amplitude_m)).collect();
            Series::line(format!("{k} ({}/m)", k.unit()), points, j)
        })
        .collect();
    Chart::new(
        format!("{vehicle} Model {model}: nonlinear steady state, input {amplitude_m} m"),
        Axis::linear("frequency (Hz)"),
        Axis::linear_from_zero("amplitude per input amplitude"),
        series,
    )
}

/// The acceleration spectra of the driver (vertical, fore-aft) and of the hull (bounce, pitch)
/// over random terrain at `speed_kmh` (km/h), log PSD against frequency.
pub fn psd_chart(labels: &Labels, speed_kmh: f64, spectra: &ResponseSpectra) -> Chart {
    let names = [
        "driver vertical (m/s²)²/Hz",
        "driver fore-aft (m/s²)²/Hz",
        "hull bounce (m/s²)²/Hz",
        "hull pitch (rad/s²)²/Hz",
    ];
    let series = names
        .iter()
        .zip(&spectra.outputs)
        .enumerate()
        .map(|(k, (name, o))| {
            let points = spectra.frequencies_hz.iter().copied().zip(o.acceleration_psd.iter().copied()).collect();
            Series::line(*name, points, k)
        })
        .collect();
    Chart::new(
        format!("{} Model {}, {} at {speed_kmh} km/h", labels.vehicle, labels.model, labels.terrain),
        Axis::linear("frequency (Hz)"),
        Axis::log("acceleration PSD"),
        series,
    )
}

/// The `shock-limit` plot: the shock-limited speed against obstacle height (cm), with the
/// other edges of the windows over the limit marked; an error where no obstacle has a limited
/// speed inside the scan (the table says so).
pub fn shock_chart(curve: &[ShockLimit], vehicle: &str, model: &str, limit_g: f64) -> Result<Chart, Error> {
    let mut points: Vec<(f64, f64)> =
        curve.iter().filter(|p| !p.above_at_lowest).filter_map(|p| Some((100.0 * p.height_m, p.speed_kmh?))).collect();
    if points.is_empty() {
        return Err(Error::Refused(
            "--plot: no obstacle has a shock-limited speed inside the speed scan (see the table); widen --speeds or raise --heights"
                .into(),
        ));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut series = vec![
        Series::line("shock-limited speed", points.clone(), 0),
        Series::line("computed points", points, 0).styled(Style::Markers),
    ];
    let below: Vec<(f64, f64)> = curve
        .iter()
        .flat_map(|p| p.windows.iter().filter(|w| !w.to_highest).map(move |w| (100.0 * p.height_m, w.to_kmh)))
        .collect();
    if !below.is_empty() {
        series.push(Series::line("back below the limit", below, 1).styled(Style::Markers));
    }
    Ok(Chart::new(
        format!("{vehicle}, Model {model}: shock-limited speed ({limit_g} g at the driver's seat)"),
        Axis::linear_from_zero("obstacle height (cm)"),
        Axis::linear_from_zero("shock-limited speed (km/h)"),
        series,
    ))
}

/// The second `shock-limit` plot: the filtered peak driver vertical acceleration against speed
/// over each obstacle (the coarse scan), with the limit dashed.
pub fn shock_peaks_chart(curve: &[ShockLimit], names: &[String], vehicle: &str, model: &str, limit_m_s2: f64) -> Chart {
    let mut series: Vec<Series> = curve
        .iter()
        .zip(names)
        .enumerate()
        .map(|(k, (p, name))| Series::line(name.clone(), p.scan.clone(), k))
        .collect();
    let speeds = || curve.iter().flat_map(|p| p.scan.iter().map(|s| s.0));
    let (lo, hi) = (speeds().fold(f64::INFINITY, f64::min), speeds().fold(0.0_f64, f64::max));
    let limit = format!("limit {} m/s²", sig(limit_m_s2, 4));
    series.push(Series::line(limit, vec![(lo, limit_m_s2), (hi, limit_m_s2)], curve.len()).styled(Style::Dashed));
    Chart::new(
        format!("{vehicle}, Model {model}: filtered peak driver vertical acceleration against speed"),
        Axis::linear_from_zero("speed (km/h)"),
        Axis::linear_from_zero("peak vertical acceleration (m/s²)"),
        series,
    )
}

/// The `mobility` figure: both speed-limit curves against a height in cm, the ride-limited
/// speed against the scaled terrain's rms elevation (0.05–5 cycles/m) and the shock-limited
/// speed against the obstacle's height; an error where neither has a point inside the scans.
pub fn mobility_chart(
    ride: &[RoughnessPoint],
    shock: &[ShockLimit],
    vehicle: &str,
    model: &str,
) -> Result<Chart, Error> {
    let points = |mut p: Vec<(f64, f64)>| {
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        p
    };
    let ride_points = points(
        ride.iter()
            .filter(|p| !p.limit.above_at_lowest)
            .filter_map(|p| Some((100.0 * p.rms_elevation_m, p.limit.speed_kmh?)))
            .collect(),
    );
    let shock_points = points(
        shock.iter().filter(|p| !p.above_at_lowest).filter_map(|p| Some((100.0 * p.height_m, p.speed_kmh?))).collect(),
    );
    if ride_points.is_empty() && shock_points.is_empty() {
        return Err(Error::Refused(
            "mobility: neither curve has a limited speed inside the speed scan (see the tables); widen --speeds".into(),
        ));
    }
    let mut series = Vec::new();
    for (name, p, colour) in [
        ("ride-limited speed (rms elevation)", ride_points, 0),
        ("shock-limited speed (obstacle height)", shock_points, 1),
    ] {
        if !p.is_empty() {
            series.push(Series::line(name, p.clone(), colour));
            series.push(Series::line(String::new(), p, colour).styled(Style::Markers));
        }
    }
    Ok(Chart::new(
        format!("{vehicle}, Model {model}: speed limits"),
        Axis::linear_from_zero("rms elevation or obstacle height (cm)"),
        Axis::linear_from_zero("speed limit (km/h)"),
        series,
    ))
}
