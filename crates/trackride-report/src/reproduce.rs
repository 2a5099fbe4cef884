//! The comparison with the thesis written as a report directory (`trackride reproduce --out
//! DIR`, [`write_report`]): the thesis's results next to trackride's, per table, as
//! `DIR/report.md`, one CSV per table, and `DIR/index.html`: the same tables colour-coded by
//! verdict with the thesis's figures recomputed (inline SVG, also in `DIR/figures/`, which
//! `report.md` links with the same numbers and captions). Chapter 5 (random terrain) is in
//! its private module `ride_quality`.

use crate::Error;
use crate::html::{self, Figure};
use crate::output::{TextTable, sig, write_atomic, write_atomic_bytes};
use crate::plot::{Axis, Chart, Series, Style};
use crate::progress::progress;
use rayon::prelude::*;
use std::path::PathBuf;
use std::time::Instant;
use trackride::frequency;
use trackride::frequency::linearize::LinearizationOptions;
use trackride::model::{ModelKind, RideModel};
use trackride::study::sweep::PeakTreatment;
use trackride::thesis::{self, Finding, TransientCase, TransientCaseKey, Verdict};
use trackride::transient::crossing::THESIS_BLOCK_LENGTH_M;
use trackride::vehicle::Vehicle;

mod ride_quality;

/// What [`write_report`] writes and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReportOptions {
    /// Directory to write the report into (created if missing; an earlier report there is
    /// replaced, anything else refused, see [`crate::output_dir`]).
    pub out: PathBuf,
    /// Also write each figure as PNG (800×500) beside its SVG in `out/figures/`.
    pub png_figures: bool,
}

/// What [`write_report`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportSummary {
    /// One line per section: its published numbers and their verdicts.
    pub text: String,
    /// The Markdown report.
    pub markdown: PathBuf,
    /// The HTML report.
    pub html: PathBuf,
    /// The figures' directory.
    pub figures_dir: PathBuf,
    /// Number of figures.
    pub figures: usize,
    /// Wall-clock time of the computation, s.
    pub elapsed_s: f64,
}

/// One reproduced table.
struct Section {
    id: &'static str,
    title: String,
    notes: Vec<String>,
    table: TextTable,
    /// The verdicts on the published numbers (none for a section without them).
    statuses: Vec<Verdict>,
}

/// Computes every table and figure of [`trackride::thesis`] and writes the report directory
/// `options.out` complete (or, on an error, leaves it as it was).
pub fn write_report(options: &ReportOptions) -> Result<ReportSummary, Error> {
    let args = options;
    let start = Instant::now();
    // Written in a temporary directory, swapped in complete (see `crate::output_dir`).
    let out = crate::output_dir::OutputDir::begin(&args.out)?;
    let figures_dir = out.path().join("figures");
    std::fs::create_dir_all(&figures_dir)
        .map_err(|e| Error::Failed(format!("cannot create {}: {e}", figures_dir.display())))?;
    // The tables and the figures that need no table's data run side by side.
    let (tables, extra) = rayon::join(
        || -> Result<(Vec<Section>, Vec<Placed>), Error> {
            let mut sections: Vec<Section> =
                thesis::all_tables().map_err(failure)?.iter().map(comparison_section).collect();
            let (check, check_figure) = linearization_validation()?;
            sections.push(check);
            let mut figures = vec![(FIG_4_18_ID, check_figure)];
            for (section, placed) in ride_quality::sections()? {
                sections.push(section);
                figures.extend(placed);
            }
            let (transients, findings, history, point_cases) = transient_sections()?;
            sections.push(transients);
            sections.push(findings);
            let (contact_section, contact_cases) = contact_models_section(&point_cases)?;
            sections.push(contact_section);
            sections.push(shock_exposure_section(&point_cases, &contact_cases));
            sections.push(mobility_section()?);
            for (file, text) in thesis::STUDIES {
                sections.push(study_section(file, text)?);
            }
            figures.push((TRANSIENTS_ID, history));
            Ok((sections, figures))
        },
        report_figures,
    );
    let (sections, mut figures) = tables?;
    figures.extend(extra?);
    let svgs: Vec<String> = figures.par_iter().map(|(_, f)| f.chart.to_svg()).collect::<Result<_, _>>()?;
    let elapsed = start.elapsed().as_secs_f64();
    for ((_, f), svg) in figures.iter().zip(&svgs) {
        write_atomic(&figures_dir.join(format!("{}.svg", f.id)), svg)?;
    }
    if args.png_figures {
        let pngs: Vec<Vec<u8>> = figures.par_iter().map(|(_, f)| f.chart.to_png()).collect::<Result<_, _>>()?;
        for ((_, f), png) in figures.iter().zip(&pngs) {
            write_atomic_bytes(&figures_dir.join(format!("{}.png", f.id)), png)?;
        }
    }
    write_atomic(&out.path().join("index.html"), &html_report(&sections, &figures, &svgs, elapsed))?;
    for s in &sections {
        write_atomic(&out.path().join(format!("{}.csv", s.id)), &s.table.to_csv())?;
    }
    write_atomic(&out.path().join("report.md"), &markdown_report(&sections, &figures, elapsed))?;
    out.commit()?;
    Ok(ReportSummary {
        text: summary(&sections, elapsed),
        markdown: args.out.join("report.md"),
        html: args.out.join("index.html"),
        figures_dir: args.out.join("figures"),
        figures: figures.len(),
        elapsed_s: elapsed,
    })
}

/// A figure and the id of the section it belongs to.
type Placed = (&'static str, Figure);

/// Section ids the figures attach to.
const FIG_4_18_ID: &str = "fig_4_18_linearization_check";
const TRANSIENTS_ID: &str = "transients";
const TERRAIN_ID: &str = "terrain_spectra";
const TRANSMISSIBILITY_ID: &str = "table_4_17";
const ABSORBED_POWER_ID: &str = "tables_5_2_to_5_5";

fn counts(statuses: &[Verdict]) -> (usize, usize, usize) {
    let count = |st| statuses.iter().filter(|x| **x == st).count();
    (count(Verdict::Within), count(Verdict::KnownDeviation), count(Verdict::Outside))
}

fn badges((within, known, outside): (usize, usize, usize)) -> String {
    format!(
        "<span class=\"badge ok\">{within} within tolerance</span><span class=\"badge known\">{known} known deviations</span><span class=\"badge bad\">{outside} outside</span>"
    )
}

/// One block of the report in document order: a table's section or the terrain spectra (no
/// table), with its figures as (figure number, index into the figures).
struct Entry<'a> {
    id: &'a str,
    title: &'a str,
    notes: &'a [String],
    section: Option<&'a Section>,
    figures: Vec<(usize, usize)>,
}

/// The notes of the terrain spectra's block.
fn terrain_notes() -> Vec<String> {
    vec!["The built-in spatial roughness spectra Φ(Ω) (one-sided, m³ against cycles/m): the thesis's terrains of Table 3.2 and the ISO 8608 classes.".to_string()]
}

/// The report's blocks in document order, the terrain spectra before the ride-quality tables,
/// with the figures numbered in that order.
fn layout<'a>(sections: &'a [Section], figures: &[Placed], terrain_notes: &'a [String]) -> Vec<Entry<'a>> {
    let mut entries = Vec::new();
    for s in sections {
        if s.id == ABSORBED_POWER_ID {
            let title = "Terrain spectra (Figs 3.10-3.14)";
            entries.push(Entry { id: TERRAIN_ID, title, notes: terrain_notes, section: None, figures: Vec::new() });
        }
        entries.push(Entry { id: s.id, title: &s.title, notes: &s.notes, section: Some(s), figures: Vec::new() });
    }
    let mut number = 0;
    for e in &mut entries {
        for (k, _) in figures.iter().enumerate().filter(|(_, (id, _))| *id == e.id) {
            number += 1;
            e.figures.push((number, k));
        }
    }
    entries
}

/// `index.html`: summary, then each block with its table and figures.
fn html_report(sections: &[Section], figures: &[Placed], svgs: &[String], elapsed: f64) -> String {
    let all: Vec<Verdict> = sections.iter().flat_map(|s| s.statuses.iter().copied()).collect();
    let mut summary = format!(
        "<p>{} published numbers of the thesis recomputed: {}</p>\n<p>Computed in {elapsed:.2} s (tables and figures) by trackride {}.</p>\n<ul>\n",
        all.len(),
        badges(counts(&all)),
        trackride::VERSION
    );
    for s in sections {
        let line = if s.statuses.is_empty() {
            format!("{} rows computed (no published values)", s.table.rows.len())
        } else {
            badges(counts(&s.statuses))
        };
        summary.push_str(&format!("<li><a href=\"#{}\">{}</a>: {line}</li>\n", s.id, html::escape(&s.title)));
    }
    summary.push_str("</ul>\n");
    let notes = terrain_notes();
    let blocks: Vec<html::Block> = layout(sections, figures, &notes)
        .into_iter()
        .map(|e| html::Block {
            id: e.id,
            title: e.title,
            counts: e.section.filter(|s| !s.statuses.is_empty()).map_or(String::new(), |s| badges(counts(&s.statuses))),
            notes: e.notes,
            table: e.section.map(|s| &s.table),
            figures: e.figures.iter().map(|&(n, k)| (n, &figures[k].1, svgs[k].as_str())).collect(),
        })
        .collect();
    html::document("trackride reproduction of the thesis's results", &summary, &blocks)
}

/// `report.md`: summary, then each block with its notes, table and figures (as SVG links).
fn markdown_report(sections: &[Section], figures: &[Placed], elapsed: f64) -> String {
    let mut report = String::from("# trackride reproduction of the thesis's results\n\n");
    report.push_str(&summary(sections, elapsed));
    let notes = terrain_notes();
    for e in layout(sections, figures, &notes) {
        report.push_str(&format!("\n## {}\n\n", e.title));
        for n in e.notes {
            report.push_str(&format!("- {n}\n"));
        }
        if let Some(s) = e.section {
            report.push('\n');
            report.push_str(&s.table.to_markdown());
        }
        for (number, k) in e.figures {
            let f = &figures[k].1;
            report.push_str(&format!(
                "\n**Figure {number}.** {} ![{}](figures/{}.svg)\n",
                f.caption, f.chart.title, f.id
            ));
        }
    }
    report
}

/// The figures computed from scratch (not from a table's data): terrain spectra and
/// transmissibility curves.
fn report_figures() -> Result<Vec<Placed>, Error> {
    let mut figures = terrain_figures()?;
    figures.extend(transmissibility_figures()?);
    Ok(figures)
}

fn terrain_figures() -> Result<Vec<Placed>, Error> {
    use trackride::terrain::spectrum::{NAMES, TerrainSpectrum};
    let grid = frequency::log_grid(0.01, 10.0, 200).map_err(trackride::Error::from)?;
    let curves = |names: &[&str]| -> Result<Vec<Series>, Error> {
        names
            .iter()
            .enumerate()
            .map(|(k, name)| {
                let s = TerrainSpectrum::named(name).map_err(|e| Error::Failed(e.to_string()))?;
                let line = Series::line(*name, grid.iter().map(|&w| (w, s.psd(w))).collect(), k);
                // The pavé readings overlap the printed one except near Ω02: dash them.
                Ok(if name.starts_with("belgian-pave-") { line.styled(Style::Dashed) } else { line })
            })
            .collect()
    };
    let (iso, thesis): (Vec<&str>, Vec<&str>) = NAMES.iter().partition(|n| n.starts_with("iso-8608"));
    let chart = |title: &str, series| {
        Chart::new(title, Axis::log("spatial frequency Ω (cycles/m)"), Axis::log("roughness PSD Φ(Ω) (m³)"), series)
    };
    Ok(vec![
        (
            TERRAIN_ID,
            Figure {
                id: "terrain_spectra_thesis".into(),
                caption: "Spatial roughness spectra of the thesis's terrains (Belgian pavé in its three readings, pasture, plowed field, MVEE random course; Figs 3.10-3.14), log-log.".into(),
                chart: chart("Terrain roughness spectra of the thesis (Table 3.2)", curves(&thesis)?),
            },
        ),
        (
            TERRAIN_ID,
            Figure {
                id: "terrain_spectra_iso_8608".into(),
                caption: "Spatial roughness spectra of the ISO 8608 road classes A to H, for comparison with the thesis's terrains.".into(),
                chart: chart("ISO 8608 road classes", curves(&iso)?),
            },
        ),
    ])
}

/// Hull bounce and pitch (a_1 φ_h) transmissibility of Models I-IV for each preset, nominal
/// shock absorbers with all nonlinearities locally linearized as for Table 4.17
/// ([`thesis::transmissibility_curves`]).
fn transmissibility_figures() -> Result<Vec<Placed>, Error> {
    let curves = thesis::transmissibility_curves().map_err(failure)?;
    let mut figures = Vec::new();
    for vehicle in VEHICLES {
        let mut series = Vec::new();
        for c in curves.iter().filter(|c| c.vehicle == vehicle) {
            let kind = c.model;
            let colour = ModelKind::ALL.iter().position(|m| *m == kind).unwrap_or(0);
            series.push(Series::line(format!("Model {kind} bounce"), c.bounce.clone(), colour));
            series.push(Series::line(format!("Model {kind} pitch"), c.pitch.clone(), colour).styled(Style::Dashed));
        }
        figures.push((
            TRANSMISSIBILITY_ID,
            Figure {
                id: format!("transmissibility_{vehicle}"),
                caption: format!("Hull bounce (solid) and pitch a1·φh (dashed) transmissibility of the {vehicle} in Models I-IV under in-phase input, nominal shock absorbers and friction locally linearized at {} m (Figs 4.19-4.31).", LinearizationOptions::default().amplitude_m),
                chart: Chart::new(
                    format!("{vehicle}: transmissibility, locally linearized"),
                    Axis::linear("frequency (Hz)"),
                    Axis::linear_from_zero("transmissibility (m/m)"),
                    series,
                ),
            },
        ));
    }
    Ok(figures)
}

fn summary(sections: &[Section], elapsed: f64) -> String {
    let mut out = String::new();
    for s in sections {
        let count = |st| s.statuses.iter().filter(|x| **x == st).count();
        if s.statuses.is_empty() {
            out.push_str(&format!("- {}: {} rows computed (no published values)\n", s.title, s.table.rows.len()));
            continue;
        }
        out.push_str(&format!(
            "- {}: {} published numbers, {} within tolerance, {} known deviations, {} outside\n",
            s.title,
            s.statuses.len(),
            count(Verdict::Within),
            count(Verdict::KnownDeviation),
            count(Verdict::Outside)
        ));
    }
    out.push_str(&format!("- computed in {elapsed:.3} s\n"));
    out
}

fn models_for(vehicle: &str, kind: ModelKind) -> Result<RideModel, Error> {
    let v = Vehicle::load(vehicle).map_err(trackride::Error::from)?;
    Ok(RideModel::new(&v, kind).map_err(trackride::Error::from)?)
}

fn pct(err: f64) -> String {
    format!("{:+.3}", 100.0 * err)
}

/// The transient case whose time history the report shows.
const HISTORY_CASE: TransientCaseKey<'static> =
    TransientCaseKey { vehicle: "m113a1", model: ModelKind::IV, obstacle: "semicircle 0.2032 m", speed_kmh: 15.0 };

/// The thesis's presets, in the order of its tables.
const VEHICLES: [&str; 3] = thesis::VEHICLES;

/// A library comparison that failed, as the CLI reports it.
fn failure(e: thesis::ThesisError) -> Error {
    Error::Failed(e.to_string())
}

/// The transients over the thesis's obstacles, the thesis's conclusions on them and the time
/// history of [`HISTORY_CASE`].
fn transient_sections() -> Result<(Section, Section, Figure, Vec<TransientCase>), Error> {
    let bar = progress(thesis::transient_case_count() as u64, "transients");
    let run = thesis::transient_cases(Some(&HISTORY_CASE), &|| bar.inc(1));
    bar.finish_and_clear();
    let run = run.map_err(failure)?;
    let TransientCaseKey { vehicle: v, model: m, obstacle: o, speed_kmh: s } = HISTORY_CASE;
    let history = run.history.as_ref().ok_or_else(|| Error::Failed("the plotted transient case is missing".into()))?;
    let figure = Figure {
        id: "transient_semicircle".into(),
        caption: format!(
            "Driver's vertical and hull c.g. bounce accelerations of the {v} Model {m} crossing the {o} at {s} km/h, all nonlinearities, bilateral contact (cf. Figs 4.5-4.14)."
        ),
        chart: crate::charts::acceleration_chart(&format!("{v} Model {m}: {o} at {s} km/h"), history),
    };
    let findings = findings_section(&thesis::transient_findings(&run.cases));
    Ok((transients_section(&run.cases), findings, figure, run.cases))
}

/// The M113 A1's transient cases under the envelope and track contact models beside point
/// contact (`point_cases`, the thesis's reading): peak hull and driver accelerations and the
/// driver's VDV.
fn contact_models_section(point_cases: &[TransientCase]) -> Result<(Section, Vec<thesis::ContactCase>), Error> {
    let bar = progress(thesis::contact_model_case_count() as u64, "contact models");
    let cases = thesis::contact_model_cases(&|| bar.inc(1)).map_err(failure)?;
    bar.finish_and_clear();
    let mut table = TextTable::new(&[
        "model",
        "obstacle",
        "speed_kmh",
        "contact_model",
        "hull_bounce_peak_m_s2",
        "point_hull_bounce_peak_m_s2",
        "driver_vertical_peak_m_s2",
        "point_driver_vertical_peak_m_s2",
        "driver_vertical_vdv_m_s1_75",
        "point_driver_vertical_vdv_m_s1_75",
    ]);
    for c in &cases {
        let t = &c.case;
        let point = point_cases.iter().find(|p| {
            p.vehicle == t.vehicle && p.model == t.model && p.obstacle == t.obstacle && p.speed_kmh == t.speed_kmh
        });
        let point = point.ok_or_else(|| Error::Failed(format!("no point-contact case for {}", t.obstacle)))?;
        table.push(vec![
            t.model.to_string(),
            t.obstacle.clone(),
            t.speed_kmh.to_string(),
            c.contact_model.to_string(),
            sig(t.response.hull_bounce.peak, 4),
            sig(point.response.hull_bounce.peak, 4),
            sig(t.response.driver_vertical.peak, 4),
            sig(point.response.driver_vertical.peak, 4),
            sig(t.seat.vdv_m_s1_75, 4),
            sig(point.seat.vdv_m_s1_75, 4),
        ]);
    }
    let notes = vec![
        "Beyond the thesis (issue 13): the M113 A1's transients of the table above rerun with each road wheel a rigid disc of its diameter rolling on the obstacle (envelope, every model) and, for the tracked Models II and IV, with the track as a tensioned band the obstacle can lift (track); the thesis's point contact beside them. Same force laws and bilateral contact; docs/contact-models.md derives the models.".into(),
        "The envelope removes point contact's spike where a wheel meets the obstacle through its vertical tangent; the band also lifts the wheels and the hull while the obstacle is under a span or a free segment.".into(),
    ];
    let section = Section {
        id: "transients_contact_models",
        title: "Transients under the envelope and track contact models (M113 A1)".into(),
        notes,
        table,
        statuses: Vec::new(),
    };
    Ok((section, cases))
}

/// The ISO 2631-5 rating of the driver over the thesis's transient cases (point contact, every
/// vehicle) and the M113 A1's under the envelope and track contact models (beyond the thesis,
/// issue 14): the spinal response, the dose of one crossing, and the crossings a day that reach
/// Annex C's 10 % and 50 % risk levels.
fn shock_exposure_section(point_cases: &[TransientCase], contact_cases: &[thesis::ContactCase]) -> Section {
    let mut table = TextTable::new(&[
        "vehicle",
        "model",
        "obstacle",
        "speed_kmh",
        "contact_model",
        "peak_spinal_response_m_s2",
        "acceleration_dose_m_s2",
        "daily_stress_one_crossing_mpa",
        "crossings_a_day_10pct_risk",
        "crossings_a_day_50pct_risk",
    ]);
    let point = point_cases.iter().map(|c| ("point".to_string(), c));
    let others = contact_cases.iter().map(|c| (c.contact_model.to_string(), &c.case));
    for (contact, c) in point.chain(others) {
        let crossings = |k: usize| match c.spine.daily_exposure_for_risk[k] {
            Some(trackride::ride::iso2631_5::DailyExposure::Events(n)) => sig(n, 4),
            _ => "-".into(),
        };
        table.push(vec![
            c.vehicle.to_string(),
            c.model.to_string(),
            c.obstacle.clone(),
            c.speed_kmh.to_string(),
            contact,
            sig(c.spine.peak_response_m_s2, 4),
            sig(c.spine.acceleration_dose_m_s2, 4),
            sig(c.spine.daily_stress_mpa, 4),
            crossings(0),
            crossings(1),
        ]);
    }
    let notes = vec![
        "Beyond the thesis (issue 14; docs/mobility.md): repeated shocks rated for health by ISO 2631-5:2018 over the records of the transient tables above (bilateral contact, all nonlinearities). The driver's vertical acceleration, upward positive, through the standard's seat-to-spine transfer function (Clause 5.2); its acceleration dose D_z = 1.07 (sum of the positive response peaks^6)^(1/6) (Clause 5.3) and the daily compressive stress of one crossing a day S_d = 0.029 MPa/(m/s2) x D_z (Annex C, 82 kg male).".into(),
        "The crossings a day at which Annex C's risk factor R, over 20 years of 120 exposure days from age 20 (its worked example's scenario), reaches the 10 % and 50 % probability of an injury (R 0.72 and 1.42): R grows as the sixth root of the crossings.".into(),
    ];
    Section {
        id: "iso2631_5",
        title: "Repeated shocks: ISO 2631-5 spinal compression (beyond the thesis)".into(),
        notes,
        table,
        statuses: Vec::new(),
    }
}

/// The speed limits of the three vehicles under Models II and IV (beyond the thesis, issue
/// 14): the ride-limited speed over pasture scaled in roughness and the shock-limited speed over
/// half-rounds of 6, 8, 12 and 16 inches, rolling wheels (the envelope) for both.
fn mobility_section() -> Result<Section, Error> {
    let bar = progress(thesis::mobility_pair_count() as u64, "mobility");
    let curves = thesis::mobility_survey(&|| bar.inc(1)).map_err(failure)?;
    bar.finish_and_clear();
    let mut table = TextTable::new(&[
        "vehicle",
        "model",
        "curve",
        "abscissa",
        "abscissa_m",
        "limited_speed_kmh",
        "windows_above_limit_kmh",
    ]);
    let speed = |v: Option<f64>, above_at_lowest: bool| match (v, above_at_lowest) {
        (Some(v), false) => format!("{v:.2}"),
        (Some(_), true) => "<=6".into(),
        (None, _) => "-".into(),
    };
    for c in &curves {
        let (v, m) = (c.vehicle, c.model);
        for p in &c.ride {
            table.push(vec![
                v.to_string(),
                m.to_string(),
                "ride-limited".into(),
                "rms elevation".into(),
                sig(p.rms_elevation_m, 4),
                speed(p.limit.speed_kmh, p.limit.above_at_lowest),
                p.limit.windows_text(),
            ]);
        }
        for p in &c.shocks {
            table.push(vec![
                v.to_string(),
                m.to_string(),
                "shock-limited".into(),
                "half-round height".into(),
                sig(p.height_m, 4),
                speed(p.speed_kmh, p.above_at_lowest),
                trackride::ride::limit::windows_text(&p.windows),
            ]);
        }
    }
    let notes = vec![
        "Beyond the thesis (issue 14; docs/mobility.md): the two speed-limit curves of an off-road mobility model. Ride-limited: the speed at which the total absorbed power at the driver's seat over 0.1-10 Hz reaches 6 W over pasture with its roughness coefficient times 0.5, 1 and 2 (statistical linearization). Shock-limited: the speed at which the driver's peak vertical acceleration over a half-round of 6, 8, 12 or 16 inches, after a zero-phase 30 Hz low-pass, reaches 2.5 g (all nonlinearities, unilateral contact).".into(),
        "Rolling wheels for both (the envelope contact model: its power gain in the frequency domain, its exact envelope in the time domain); speeds scanned from 6 to 60 km/h by 6 km/h, each crossing located by bisection (0.01 km/h ride, 0.05 km/h shock; a window narrower than the scan's spacing can be missed); `-` where the limit is not reached up to 60 km/h, `<=6` where it is already at 6 km/h. `trackride mobility` computes the curves with finer scans and more heights.".into(),
    ];
    Ok(Section {
        id: "mobility",
        title: "Mobility: ride-limited and shock-limited speeds (beyond the thesis)".into(),
        notes,
        table,
        statuses: Vec::new(),
    })
}

/// The table of the transient cases: peak and rms accelerations, the seat's VDV and crest
/// factor.
fn transients_section(cases: &[TransientCase]) -> Section {
    let mut table = TextTable::new(&[
        "vehicle",
        "model",
        "obstacle",
        "speed_kmh",
        "hull_bounce_peak_m_s2",
        "hull_bounce_rms_m_s2",
        "hull_pitch_peak_rad_s2",
        "hull_pitch_rms_rad_s2",
        "driver_vertical_peak_m_s2",
        "driver_vertical_rms_m_s2",
        "driver_longitudinal_peak_m_s2",
        "driver_longitudinal_rms_m_s2",
        "driver_vertical_vdv_m_s1_75",
        "driver_vertical_wk_crest_factor",
    ]);
    for c in cases {
        let r = &c.response;
        let mut row = vec![c.vehicle.to_string(), c.model.to_string(), c.obstacle.clone(), c.speed_kmh.to_string()];
        for pr in [r.hull_bounce, r.hull_pitch, r.driver_vertical, r.driver_longitudinal] {
            row.push(sig(pr.peak, 4));
            row.push(sig(pr.rms, 4));
        }
        row.push(sig(c.seat.vdv_m_s1_75, 4));
        row.push(c.seat.crest_factor.map_or("-".into(), |k| sig(k, 3)));
        table.push(row);
    }
    let notes = vec![
        "Peak (largest magnitude) and rms accelerations, from 1 m before the obstacle until 3 s after the last contact point has left it; adaptive Dormand-Prince (rtol 1e-6) with kink location.".into(),
        "All nonlinearities (piecewise dampers, regularized Coulomb friction with a 0.01 m/s band, bump stops, track segments), bilateral contact as in the thesis.".into(),
        "Beyond the thesis: the ISO 2631-1 vibration dose value and crest factor of the driver's W_k-weighted vertical acceleration over the same record (a crest factor above 9 means the standard rates the shock by the VDV, not the rms).".into(),
        format!("The thesis gives the block heights but not their length; {THESIS_BLOCK_LENGTH_M} m is assumed. The thesis shows these cases as figures (4.5-4.14), not tables."),
    ];
    Section {
        id: TRANSIENTS_ID,
        title: "Transients over the thesis's obstacles (Figs 4.5-4.14)".into(),
        notes,
        table,
        statuses: Vec::new(),
    }
}

/// The thesis's conclusions on transients (§6.2.2 (a)-(f)) as the library checked them.
fn findings_section(findings: &[Finding]) -> Section {
    let mut table = TextTable::new(&["finding", "claim", "holds_in", "of", "verdict", "first_counter_example"]);
    for f in findings {
        let counter = f
            .first_counter_example()
            .map(|p| format!("{}: {} vs {}", p.label, sig(p.first, 4), sig(p.second, 4)))
            .unwrap_or_default();
        table.push(vec![
            f.id.clone(),
            f.claim.clone(),
            f.holds_in.to_string(),
            f.pairs.len().to_string(),
            f.verdict.as_str().into(),
            counter,
        ]);
    }
    Section {
        id: "transient_findings",
        title: "The thesis's transient conclusions (section 6.2.2 (a)-(f)) checked".into(),
        notes: vec![
            "Each claim is tested on every pair of cases it speaks of; the verdict counts the pairs where it holds."
                .into(),
            format!(
                "Two peaks within {} % of each other are a tie, neither larger nor smaller: the integrator resolves peaks to about 0.02 % (over the 12.7 cm block the peak is the step's own, the same at both speeds).",
                100.0 * thesis::TIE_TOLERANCE
            ),
        ],
        table,
        statuses: Vec::new(),
    }
}

/// The report section of one of the library's table comparisons: one row per published
/// entry (its label split into columns), the verdict, the reasons of the known deviations and
/// the error statistics under every reading computed.
fn comparison_section(t: &thesis::TableComparison) -> Section {
    let header: &[&str] = match t.table {
        "4.5a" => {
            &["model", "vehicle", "mode", "dominant", "thesis_hz", "trackride_hz", "error_pct", "tolerance", "status"]
        }
        "4.5b" => &[
            "model",
            "damping_ns_per_m",
            "row",
            "dominant",
            "thesis_hz",
            "trackride_hz",
            "error_pct",
            "tolerance",
            "status",
        ],
        _ => &[
            "model",
            "vehicle",
            "damping",
            "response",
            "peak",
            "thesis",
            "trackride",
            "error_pct",
            "thesis_hz",
            "trackride_hz",
            "tolerance",
            "status",
        ],
    };
    let mut table = TextTable::new(header);
    let mut statuses = Vec::new();
    let mut reasons: Vec<String> = Vec::new();
    let cell = |x: Option<f64>, digits| x.map_or_else(|| "-".to_string(), |x| sig(x, digits));
    let overdamped = |x: Option<f64>| x.map_or_else(|| "overdamped".to_string(), |x| sig(x, 5));
    for e in &t.entries {
        let tokens: Vec<&str> = e.entry.split_whitespace().collect();
        let error = e.error.map_or_else(|| "-".to_string(), pct);
        let mut row: Vec<String> = match t.table {
            // `III m113a1 mode-1 pitch`
            "4.5a" => vec![
                tokens[0].into(),
                tokens[1].into(),
                tokens[2].trim_start_matches("mode-").into(),
                tokens[3].into(),
                cell(e.published, 5),
                cell(e.computed, 5),
                error,
            ],
            // `IV m113a2 c=47387.5 row-2 pitch`
            "4.5b" => vec![
                tokens[0].into(),
                tokens[2].trim_start_matches("c=").into(),
                tokens[3].trim_start_matches("row-").into(),
                tokens[4].into(),
                overdamped(e.published),
                overdamped(e.computed),
                error,
            ],
            // `IV m113a1 c1=16890 c2=3490 hull_pitch low`
            _ => {
                let n = tokens.len();
                vec![
                    tokens[0].into(),
                    tokens[1].into(),
                    tokens[2..n - 2].join(" "),
                    tokens[n - 2].into(),
                    tokens[n - 1].into(),
                    cell(e.published, 4),
                    cell(e.computed, 4),
                    error,
                    cell(e.published_hz, 3),
                    cell(e.computed_hz, 3),
                ]
            }
        };
        row.extend([e.tolerance.clone(), e.verdict.as_str().to_string()]);
        table.push(row);
        statuses.push(e.verdict);
        if let Some(r) = &e.reason
            && !reasons.contains(r)
        {
            reasons.push(r.clone());
        }
    }
    let mut notes = t.notes.clone();
    for st in &t.statistics {
        let groups: Vec<String> = st
            .groups
            .iter()
            .map(|(g, n, med, max)| format!("{g} ({n}): median {:.2} %, max {:.2} %", 100.0 * med, 100.0 * max))
            .collect();
        notes.push(format!(
            "{} reading{}: {} of {} within tolerance; |error| median {:.2} %, max {:.2} %; {}.",
            st.reading,
            if st.reading == t.reading { " (verdicts)" } else { "" },
            st.within,
            t.entries.len(),
            100.0 * st.median_abs_error,
            100.0 * st.max_abs_error,
            groups.join("; ")
        ));
    }
    for r in reasons {
        let n = t.entries.iter().filter(|e| e.reason.as_deref() == Some(r.as_str())).count();
        notes.push(format!("Known deviation ({n} {}): {r}.", if n == 1 { "entry" } else { "entries" }));
    }
    let id: &'static str = Box::leak(format!("table_{}", t.table.replace('.', "_")).into_boxed_str());
    Section { id, title: t.title.clone(), notes, table, statuses }
}

/// The thesis's Fig 4.18 check for Model IV ([`thesis::linearization_check`]): linearized
/// transmissibility against the steady-state amplitude of the nonlinear model under the same
/// harmonic input, with the m113a1's curves of hull bounce, pitch and the first wheel.
fn linearization_validation() -> Result<(Section, Figure), Error> {
    let check = thesis::linearization_check().map_err(failure)?;
    let amplitude_m = check.options.amplitude_m;
    let mut table = TextTable::new(&[
        "vehicle",
        "output",
        "median_error_pct",
        "max_error_pct",
        "frequency_of_max_hz",
        "points",
        "settled",
    ]);
    for r in &check.rows {
        table.push(vec![
            r.vehicle.clone(),
            r.output.to_string(),
            format!("{:.2}", 100.0 * r.median_error),
            format!("{:.2}", 100.0 * r.max_error),
            sig(r.frequency_of_max_hz, 3),
            r.points.to_string(),
            r.settled.to_string(),
        ]);
    }
    let mut series = Vec::new();
    for (j, c) in check.curves.iter().filter(|c| c.vehicle == "m113a1").take(3).enumerate() {
        series.push(Series::line(format!("{} linearized", c.output), c.linearized.clone(), j));
        series.push(Series::line(format!("{} direct", c.output), c.direct.clone(), j).styled(Style::Markers));
    }
    let notes = vec![
        format!("Model IV, in-phase harmonic input of {amplitude_m} m at every wheel, 0.5-20 Hz by 0.5 Hz: the locally linearized transmissibility against the steady-state fundamental amplitude of the nonlinear model (piecewise dampers, regularized friction, bilateral contact, bump stops off in both) by direct integration."),
        "The thesis (Fig 4.18) reports small errors near the bounce and pitch resonances; the largest errors here lie between the hull and wheel resonances, where the dampers pass their break velocity for part of each cycle.".into(),
    ];
    let figure = Figure {
        id: "linearization_check_m113a1".into(),
        caption: format!(
            "Locally linearized transmissibility (lines) against the steady-state amplitude of the nonlinear model by direct integration (markers), m113a1 Model IV, in-phase input of {amplitude_m} m (Fig 4.18)."
        ),
        chart: Chart::new(
            "m113a1 Model IV: linearized vs direct integration",
            Axis::linear("frequency (Hz)"),
            Axis::linear_from_zero("transmissibility (m/m)"),
            series,
        ),
    };
    let section = Section {
        id: FIG_4_18_ID,
        title: "Fig 4.18: local equivalent linearization against direct integration (Model IV)".into(),
        notes,
        table,
        statuses: Vec::new(),
    };
    Ok((section, figure))
}

/// One of the thesis's sensitivity studies (`studies/*.toml`) run as a sweep.
fn study_section(file: &str, text: &str) -> Result<Section, Error> {
    use trackride::study::definition::StudyFile;
    let study = StudyFile::from_toml_str(text, file).map_err(|e| Error::Failed(e.to_string()))?;
    let sweep = study.sweep().map_err(|e| Error::Failed(format!("{file}: {e}")))?;
    let mut header = vec!["configuration".to_string()];
    header.extend(sweep.variations.iter().map(|v| v.field.clone()));
    header.extend(["terrain".to_string(), "speed_kmh".to_string()]);
    header.extend(sweep.metrics.iter().map(|m| m.name().to_string()));
    let mut table = TextTable { header, rows: Vec::new() };
    let mut results = sweep.run(0, 1, &|| {});
    results.sort_by_key(|r| r.case.index);
    for r in &results {
        let mut row = vec![r.case.configuration.clone()];
        row.extend(r.case.values.iter().map(|v| sig(*v, 5)));
        row.extend([r.case.terrain.clone(), sig(r.case.speed_kmh, 3)]);
        match &r.outcome {
            Ok(values) => row.extend(values.iter().map(|v| v.map_or("-".into(), |v| sig(v, 4)))),
            Err(e) => row.extend(sweep.metrics.iter().map(|_| format!("failed: {e}"))),
        }
        table.push(row);
    }
    let mut notes = vec![
        format!("{} Source: {}.", study.description, study.source),
        format!(
            "Study file studies/{file}; rerun with `trackride sweep-study studies/{file} --out results.csv`. The thesis's tables of this study are not part of this repository's reference data (docs/thesis-reading.md#tables-not-transcribed), so only trackride's values are shown."
        ),
        format!(
            "Peaks: low (<= 6 Hz) and high (>= 9 Hz) maxima of the in-phase transmissibility, {}; total_w: total absorbed power at the driver's seat, 0.1-{} Hz, with the study file's `linearization = \"{}\"`: {}.",
            match sweep.peaks {
                PeakTreatment::Linearized => format!("locally linearized (amplitude {} m, `peaks = \"linearized\"`)", LinearizationOptions::default().amplitude_m),
                PeakTreatment::Nominal => "linear at the shock absorbers' nominal damping, Coulomb friction and bump stops neglected (`peaks = \"nominal\"`, the setting of section 4.6.3)".to_string(),
            },
            sweep.random.max_hz,
            study.linearization,
            ride_quality::reading(&sweep.random)
        ),
    ];
    notes.extend(study.notes.iter().cloned());
    let id: &'static str = Box::leak(format!("study_{}", study.name.replace('-', "_")).into_boxed_str());
    Ok(Section { id, title: format!("Sensitivity study: {}", study.description), notes, table, statuses: Vec::new() })
}
