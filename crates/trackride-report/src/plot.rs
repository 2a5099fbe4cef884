//! Line and (grouped) bar charts for `--plot FILE.png|FILE.svg` and the HTML report, drawn with `plotters`.
//!
//! One font is embedded (DejaVu Sans, `assets/DejaVuSans.ttf`, Bitstream Vera licence in
//! `assets/DejaVuSans-LICENSE.txt`) and registered as plotters' `sans-serif` family, so a PNG
//! needs no system fonts. SVG output names `sans-serif` and leaves the glyphs to the viewer.
//! A chart is a plain description ([`Chart`]): a title, two axes with quantity and unit, and
//! labelled series (lines, dashed lines, markers or bars); the legend sits to the right of the
//! plotting area, so it never hides a curve.

use crate::Error;
use crate::output::{write_atomic, write_atomic_bytes};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::path::Path;
use std::sync::OnceLock;

/// Width of a PNG or SVG chart, pixels.
pub const WIDTH: u32 = 800;
/// Height of a PNG or SVG chart, pixels.
pub const HEIGHT: u32 = 500;
/// Height of the footer line (what was run) under a chart, px.
const FOOTER_HEIGHT: u32 = 18;

const FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Series colours (Tableau 10), distinguishable in print and for most colour-blind readers.
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Linear or logarithmic (base 10) axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic; non-positive values are left out.
    Log,
}

/// One axis: its label (quantity and unit) and scale.
#[derive(Debug, Clone)]
pub struct Axis {
    /// Label, e.g. `frequency (Hz)`.
    pub label: String,
    /// Linear or log.
    pub scale: Scale,
    /// For a linear axis: extend the range to include zero.
    pub from_zero: bool,
    /// Names of the categories 1, 2, … (a categorical x axis), instead of numbers.
    pub categories: Vec<String>,
}

impl Axis {
    /// A linear axis.
    pub fn linear(label: impl Into<String>) -> Self {
        Axis { label: label.into(), scale: Scale::Linear, from_zero: false, categories: Vec::new() }
    }

    /// A linear axis whose range includes zero.
    pub fn linear_from_zero(label: impl Into<String>) -> Self {
        Axis { from_zero: true, ..Axis::linear(label) }
    }

    /// A base-10 logarithmic axis.
    pub fn log(label: impl Into<String>) -> Self {
        Axis { scale: Scale::Log, ..Axis::linear(label) }
    }

    /// A categorical axis: category k (1-based) sits at x = k.
    pub fn categorical(label: impl Into<String>, names: Vec<String>) -> Self {
        Axis { categories: names, ..Axis::linear(label) }
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Circle markers, no line.
    Markers,
    /// Bars of this width (in x units) from the bottom of the chart; several bar series are
    /// drawn side by side within the width.
    Bars(f64),
    /// Bars as [`Style::Bars`], in a light tint of the colour with a border in the colour
    /// (a reference value beside a computed one in the same colour).
    LightBars(f64),
}

impl Style {
    /// The width of a bar style, in x units; `None` for lines and markers.
    pub fn bar_width(self) -> Option<f64> {
        match self {
            Style::Bars(w) | Style::LightBars(w) => Some(w),
            Style::Line | Style::Dashed | Style::Markers => None,
        }
    }
}

/// One labelled series of (x, y) points.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Drawing style.
    pub style: Style,
    /// Colour index (into the palette); series with the same index share a colour.
    pub colour: usize,
}

impl Series {
    /// A solid line in the palette's colour `colour`.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, colour: usize) -> Self {
        Series { label: label.into(), points, style: Style::Line, colour }
    }

    /// The same series in another style.
    pub fn styled(self, style: Style) -> Self {
        Series { style, ..self }
    }
}

/// One series of a grouped bar chart ([`Chart::grouped_bars`]): a value per group.
#[derive(Debug, Clone)]
pub struct BarSeries {
    /// Legend label.
    pub label: String,
    /// One value per group, in the groups' order; non-finite values (and non-positive ones on
    /// a log axis) draw no bar.
    pub values: Vec<f64>,
    /// Colour index (into the palette).
    pub colour: usize,
    /// Light tint with a border ([`Style::LightBars`]) instead of solid.
    pub light: bool,
}

/// A chart: title, axes and series.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title above the plotting area.
    pub title: String,
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// Series in legend order.
    pub series: Vec<Series>,
    /// A line under the plot saying what was run (trackride version, vehicle, model, input,
    /// overrides), if any.
    pub footer: Option<String>,
}

/// Output format, chosen by the file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// PNG, 800×500.
    Png,
    /// SVG, 800×500.
    Svg,
}

/// The format for a `--plot` path: `.png` or `.svg`, else bad input. Called before any work.
pub fn file_kind(path: &Path) -> Result<FileKind, Error> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("png") => Ok(FileKind::Png),
        Some("svg") => Ok(FileKind::Svg),
        _ => Err(Error::Refused(format!("--plot {}: the file name must end in .png or .svg", path.display()))),
    }
}

fn register_font() -> Result<(), Error> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_BYTES).is_ok());
    if ok { Ok(()) } else { Err(Error::Failed("the embedded font could not be loaded".into())) }
}

fn failure(e: impl std::fmt::Display) -> Error {
    Error::Failed(format!("cannot draw the chart: {e}"))
}

impl Chart {
    /// A line chart with the given axes and series.
    pub fn new(title: impl Into<String>, x: Axis, y: Axis, series: Vec<Series>) -> Self {
        Chart { title: title.into(), x, y, series, footer: None }
    }

    /// The chart with `footer` drawn under it in small type (what was run).
    pub fn with_footer(mut self, footer: impl Into<String>) -> Self {
        self.footer = Some(footer.into());
        self
    }

    /// A grouped bar chart: one group of bars per name in `groups` (the categories of the x
    /// axis, labelled `x_label`), within each group one bar per series side by side, in the
    /// order of `bars`. A linear `y` axis is extended to zero.
    pub fn grouped_bars(
        title: impl Into<String>,
        x_label: impl Into<String>,
        groups: Vec<String>,
        y: Axis,
        bars: Vec<BarSeries>,
    ) -> Self {
        const GROUP_WIDTH: f64 = 0.8;
        let series = bars
            .into_iter()
            .map(|b| Series {
                label: b.label,
                points: b.values.iter().enumerate().map(|(k, v)| ((k + 1) as f64, *v)).collect(),
                style: if b.light { Style::LightBars(GROUP_WIDTH) } else { Style::Bars(GROUP_WIDTH) },
                colour: b.colour,
            })
            .collect();
        let y = if y.scale == Scale::Linear { Axis { from_zero: true, ..y } } else { y };
        Chart::new(title, Axis::categorical(x_label, groups), y, series)
    }

    /// The chart as an SVG document of 800×500.
    pub fn to_svg(&self) -> Result<String, Error> {
        register_font()?;
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, (WIDTH, HEIGHT)).into_drawing_area();
            self.render(&root)?;
            root.present().map_err(failure)?;
        }
        Ok(text)
    }

    /// The chart as PNG bytes, 800×500.
    pub fn to_png(&self) -> Result<Vec<u8>, Error> {
        register_font()?;
        let mut pixels = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (WIDTH, HEIGHT)).into_drawing_area();
            self.render(&root)?;
            root.present().map_err(failure)?;
        }
        let image = image::RgbImage::from_raw(WIDTH, HEIGHT, pixels).ok_or_else(|| failure("pixel buffer size"))?;
        let mut png = std::io::Cursor::new(Vec::new());
        image.write_to(&mut png, image::ImageFormat::Png).map_err(failure)?;
        Ok(png.into_inner())
    }

    /// Writes the chart to `path`, PNG or SVG by its extension (atomically).
    pub fn write(&self, path: &Path) -> Result<(), Error> {
        match file_kind(path)? {
            FileKind::Png => write_atomic_bytes(path, &self.to_png()?),
            FileKind::Svg => write_atomic(path, &self.to_svg()?),
        }
    }

    /// The footer line, shrunk to fit the width.
    fn draw_footer<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, text: &str) -> Result<(), Error> {
        let mut size = 12.0;
        loop {
            let style = TextStyle::from(("sans-serif", size).into_font()).color(&RGBColor(90, 90, 90));
            let (w, _) = area.estimate_text_size(text, &style).map_err(failure)?;
            if w + 16 <= WIDTH || size <= 7.0 {
                area.draw_text(text, &style, (8, 2)).map_err(failure)?;
                return Ok(());
            }
            size -= 0.5;
        }
    }

    fn visible(&self, axis: &Axis, pick: fn(&(f64, f64)) -> f64) -> Vec<f64> {
        self.series
            .iter()
            .flat_map(|s| s.points.iter().map(pick))
            .filter(|v| v.is_finite() && (axis.scale == Scale::Linear || *v > 0.0))
            .collect()
    }

    fn render<DB: DrawingBackend>(&self, whole: &DrawingArea<DB, Shift>) -> Result<(), Error> {
        whole.fill(&WHITE).map_err(failure)?;
        let (root, footer_area) = match &self.footer {
            Some(_) => whole.split_vertically(HEIGHT - FOOTER_HEIGHT),
            None => whole.split_vertically(HEIGHT),
        };
        if let Some(footer) = &self.footer {
            self.draw_footer(&footer_area, footer)?;
        }
        let root = &root;
        let legend_style = TextStyle::from(("sans-serif", 14).into_font());
        let widest = self
            .series
            .iter()
            .map(|s| root.estimate_text_size(&s.label, &legend_style).map(|(w, _)| w))
            .collect::<Result<Vec<_>, _>>()
            .map_err(failure)?
            .into_iter()
            .max()
            .unwrap_or(0);
        let legend_width = if self.series.len() > 1 || !self.series.iter().all(|s| s.label.is_empty()) {
            (widest + 52).min(WIDTH / 3)
        } else {
            0
        };
        let (plot_area, legend_area) = root.split_horizontally(WIDTH - legend_width);
        let x_values = self.visible(&self.x, |p| p.0);
        let y_values = self.visible(&self.y, |p| p.1);
        if x_values.is_empty() || y_values.is_empty() {
            return Err(failure(format!("`{}` has no finite points to draw", self.title)));
        }
        let bar_pad = self.series.iter().filter_map(|s| s.style.bar_width()).fold(0.0, f64::max) / 2.0;
        let category_pad = if self.x.categories.is_empty() { 0.0 } else { 0.5 };
        let xr = range(&self.x, &x_values, bar_pad.max(category_pad), false);
        let yr = range(&self.y, &y_values, 0.0, true);
        match (self.x.scale, self.y.scale) {
            (Scale::Linear, Scale::Linear) => self.draw(&plot_area, xr.clone(), yr.clone(), yr.start),
            (Scale::Log, Scale::Linear) => self.draw(&plot_area, xr.clone().log_scale(), yr.clone(), yr.start),
            (Scale::Linear, Scale::Log) => self.draw(&plot_area, xr.clone(), yr.clone().log_scale(), yr.start),
            (Scale::Log, Scale::Log) => self.draw(&plot_area, xr.clone().log_scale(), yr.clone().log_scale(), yr.start),
        }?;
        if legend_width > 0 {
            self.legend(&legend_area, &legend_style)?;
        }
        Ok(())
    }

    fn draw<DB, X, Y>(&self, area: &DrawingArea<DB, Shift>, x: X, y: Y, y_bottom: f64) -> Result<(), Error>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        // The title shrinks to fit the plotting area's width.
        let (width, _) = area.dim_in_pixel();
        let mut title_size = 18.0;
        while title_size > 10.0 {
            let style = TextStyle::from(("sans-serif", title_size).into_font());
            let (w, _) = area.estimate_text_size(&self.title, &style).map_err(failure)?;
            if w + 16 <= width {
                break;
            }
            title_size -= 1.0;
        }
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", title_size))
            .margin(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(x, y)
            .map_err(failure)?;
        let categories = &self.x.categories;
        // Round-off next to zero only matters on a linear axis.
        let linear_span =
            |axis: &Axis, r: std::ops::Range<f64>| if axis.scale == Scale::Linear { span(&r) } else { 0.0 };
        let (x_span, y_span) = (linear_span(&self.x, chart.x_range()), linear_span(&self.y, chart.y_range()));
        let (x_decades, y_decades) = (decades(&chart.x_range()), decades(&chart.y_range()));
        let x_format = |v: &f64| {
            if self.x.scale == Scale::Log {
                log_tick(*v, x_decades)
            } else if categories.is_empty() {
                tick(*v, x_span)
            } else {
                let k = v.round();
                if (v - k).abs() < 1e-6 && k >= 1.0 && (k as usize) <= categories.len() {
                    categories[k as usize - 1].clone()
                } else {
                    String::new()
                }
            }
        };
        let y_format = |v: &f64| if self.y.scale == Scale::Log { log_tick(*v, y_decades) } else { tick(*v, y_span) };
        let mut mesh = chart.configure_mesh();
        mesh.x_desc(self.x.label.as_str())
            .y_desc(self.y.label.as_str())
            .x_label_formatter(&x_format)
            .y_label_formatter(&y_format)
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .max_light_lines(4)
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(205, 205, 205));
        if !categories.is_empty() {
            mesh.x_labels(categories.len()).disable_x_mesh();
        }
        // Ask for the 2…9 multiples on a log axis of up to three decades (labelled at 1, 2, 5).
        // Their grid lines at every multiple make log paper; plotters' light lines between them
        // would crowd into grey bands.
        if self.x.scale == Scale::Log {
            mesh.x_labels(30).x_max_light_lines(0);
        }
        if self.y.scale == Scale::Log {
            mesh.y_labels(30).y_max_light_lines(0);
        }
        mesh.draw().map_err(failure)?;
        let bar_series: Vec<usize> =
            (0..self.series.len()).filter(|&i| self.series[i].style.bar_width().is_some()).collect();
        for (i, s) in self.series.iter().enumerate() {
            let colour = COLOURS[s.colour % COLOURS.len()];
            let points = || {
                s.points.iter().copied().filter(|(a, b)| {
                    a.is_finite()
                        && b.is_finite()
                        && (self.x.scale == Scale::Linear || *a > 0.0)
                        && (self.y.scale == Scale::Linear || *b > 0.0)
                })
            };
            match s.style {
                Style::Line => {
                    chart.draw_series(LineSeries::new(points(), colour.stroke_width(2))).map_err(failure)?;
                }
                Style::Dashed => {
                    chart
                        .draw_series(DashedLineSeries::new(points(), 8, 5, colour.stroke_width(2)))
                        .map_err(failure)?;
                }
                Style::Markers => {
                    chart.draw_series(points().map(|p| Circle::new(p, 3, colour.filled()))).map_err(failure)?;
                }
                Style::Bars(width) | Style::LightBars(width) => {
                    let n = bar_series.len().max(1) as f64;
                    let slot = bar_series.iter().position(|&b| b == i).unwrap_or(0) as f64;
                    let w = width / n;
                    let corners = |(a, b): (f64, f64)| {
                        let left = a - width / 2.0 + slot * w;
                        [(left, y_bottom), (left + w * 0.9, b)]
                    };
                    let light = matches!(s.style, Style::LightBars(_));
                    let fill = if light { tint(colour) } else { colour };
                    chart.draw_series(points().map(|p| Rectangle::new(corners(p), fill.filled()))).map_err(failure)?;
                    if light {
                        chart
                            .draw_series(points().map(|p| Rectangle::new(corners(p), colour.stroke_width(1))))
                            .map_err(failure)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn legend<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &TextStyle) -> Result<(), Error> {
        let top = 50;
        let step = 22;
        for (k, s) in self.series.iter().filter(|s| !s.label.is_empty()).enumerate() {
            let y = top + step * k as i32;
            if y > HEIGHT as i32 - step {
                break;
            }
            let colour = COLOURS[s.colour % COLOURS.len()];
            match s.style {
                Style::Line => {
                    area.draw(&PathElement::new(vec![(6, y), (34, y)], colour.stroke_width(2))).map_err(failure)?;
                }
                Style::Dashed => {
                    for x0 in [6, 19, 32] {
                        area.draw(&PathElement::new(vec![(x0, y), ((x0 + 8).min(34), y)], colour.stroke_width(2)))
                            .map_err(failure)?;
                    }
                }
                Style::Markers => area.draw(&Circle::new((20, y), 4, colour.filled())).map_err(failure)?,
                Style::Bars(_) => {
                    area.draw(&Rectangle::new([(10, y - 6), (30, y + 6)], colour.filled())).map_err(failure)?;
                }
                Style::LightBars(_) => {
                    area.draw(&Rectangle::new([(10, y - 6), (30, y + 6)], tint(colour).filled())).map_err(failure)?;
                    area.draw(&Rectangle::new([(10, y - 6), (30, y + 6)], colour.stroke_width(1))).map_err(failure)?;
                }
            }
            let text = style.pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            ));
            area.draw_text(&s.label, &text, (42, y)).map_err(failure)?;
        }
        Ok(())
    }
}

/// A light tint of `colour`: a third of the way from white to it.
fn tint(colour: RGBColor) -> RGBColor {
    let mix = |c: u8| 255 - ((255 - u16::from(c)) / 3) as u8;
    RGBColor(mix(colour.0), mix(colour.1), mix(colour.2))
}

/// The drawn range of an axis over `values` (finite, positive for a log axis), padded.
fn range(axis: &Axis, values: &[f64], pad: f64, pad_top: bool) -> std::ops::Range<f64> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    match axis.scale {
        Scale::Log => {
            let (lo, hi) = if hi > lo * 1.0001 { (lo, hi) } else { (lo / 2.0, hi * 2.0) };
            if pad_top {
                // A value axis starts at a power of ten: plotters places log ticks from the
                // first one in range, and the values below it would have none. Just below it,
                // as plotters finds that power by rounding ln(start)/ln(10) up, which lands
                // above the integer for some powers (0.1: -0.9999999999999998).
                10f64.powf(lo.log10().floor()) * (1.0 - 1e-9)..hi * 1.2
            } else {
                // Likewise, so that a grid starting at a power of ten gets its first tick.
                lo * (1.0 - 1e-9)..hi
            }
        }
        Scale::Linear => {
            let (mut lo, mut hi) = (lo - pad, hi + pad);
            if axis.from_zero {
                lo = lo.min(0.0);
                hi = hi.max(0.0);
            }
            if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
                lo -= 0.5;
                hi += 0.5;
            }
            if pad_top {
                let margin = 0.05 * (hi - lo);
                if !(axis.from_zero && hi == 0.0) {
                    hi += margin;
                }
                if !(axis.from_zero && lo == 0.0) {
                    lo -= margin;
                }
            }
            lo..hi
        }
    }
}

/// Decades a log axis spans.
fn decades(r: &std::ops::Range<f64>) -> f64 {
    (r.end / r.start).abs().log10()
}

/// A log-axis tick label: at 1, 2 and 5 × 10^k on an axis of up to three decades, else only at
/// the powers of ten; empty elsewhere.
fn log_tick(v: f64, decades: f64) -> String {
    if v.is_nan() || v <= 0.0 {
        return String::new();
    }
    let exponent = v.log10().floor();
    let mut mantissa = (v / 10f64.powf(exponent) * 1000.0).round() / 1000.0;
    if mantissa >= 10.0 {
        // Just below a power of ten (0.09999999999999999 for 0.1).
        mantissa /= 10.0;
    }
    let shown: &[f64] = if decades <= 3.2 { &[1.0, 2.0, 5.0] } else { &[1.0] };
    if shown.iter().any(|m| (mantissa - m).abs() < 1e-6) { tick(v, 0.0) } else { String::new() }
}

/// The width of a drawn range (0 when not finite).
fn span(r: &std::ops::Range<f64>) -> f64 {
    let w = (r.end - r.start).abs();
    if w.is_finite() { w } else { 0.0 }
}

/// A tick label: short, without trailing zeros, in scientific notation for very small or large
/// values; round-off next to zero (relative to the axis width `span`) prints as 0.
fn tick(v: f64, span: f64) -> String {
    if v == 0.0 || v.abs() < 1e-9 * span {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.1e}");
        return s.replace(".0e", "e");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Chart {
        Chart::new(
            "test",
            Axis::log("frequency (Hz)"),
            Axis::linear_from_zero("transmissibility (m/m)"),
            vec![
                Series::line("a", (1..50).map(|k| (k as f64 * 0.2, (k as f64).sin().abs())).collect(), 0),
                Series::line("b", (1..50).map(|k| (k as f64 * 0.2, 0.5)).collect(), 1).styled(Style::Dashed),
            ],
        )
    }

    #[test]
    fn svg_has_lines_and_text() {
        let svg = sample().to_svg().unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("<polyline") || svg.contains("<path"));
        assert!(svg.contains("frequency (Hz)"));
    }

    #[test]
    fn png_has_size_in_header() {
        let png = sample().to_png().unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(u32::from_be_bytes([png[16], png[17], png[18], png[19]]), WIDTH);
        assert_eq!(u32::from_be_bytes([png[20], png[21], png[22], png[23]]), HEIGHT);
    }

    #[test]
    fn grouped_bars_draw_one_rectangle_per_value() {
        let bars = (0..3)
            .map(|k| BarSeries {
                label: format!("series {k}"),
                values: vec![1.0 + k as f64, 10.0, f64::NAN, 0.5],
                colour: k,
                light: k == 1,
            })
            .collect();
        let groups = ["a", "b", "c", "d"].map(String::from).to_vec();
        let chart = Chart::grouped_bars("bars", "terrain", groups, Axis::log("absorbed power (W)"), bars);
        assert!(chart.y.scale == Scale::Log && chart.x.categories.len() == 4);
        assert_eq!(chart.series[1].style, Style::LightBars(0.8));
        let svg = chart.to_svg().unwrap();
        // 3 series x 3 finite values, the light series twice (fill and border), and the legend's
        // 3 + 1 boxes, beside the background and the plotting area.
        assert!(svg.matches("<rect").count() >= 9 + 3 + 4, "{}", svg.matches("<rect").count());
        for text in ["terrain", "absorbed power (W)", "series 2", ">\nd\n<"] {
            assert!(svg.contains(text), "no `{text}`");
        }
        let linear = Chart::grouped_bars("b", "x", vec!["a".into()], Axis::linear("y (W)"), Vec::new());
        assert!(linear.y.from_zero);
    }

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(0.5, 1.0), "0.5");
        assert_eq!(tick(20.0, 1.0), "20");
        assert_eq!(tick(1e-6, 1e-5), "1e-6");
        assert_eq!(tick(0.0, 1.0), "0");
        assert_eq!(tick(-2.2e-16, 2.0), "0");
        assert_eq!(log_tick(20.0, 2.0), "20");
        assert_eq!(log_tick(30.0, 2.0), "");
        assert_eq!(log_tick(20.0, 6.0), "");
        assert_eq!(log_tick(1e-4, 6.0), "1e-4");
        assert_eq!(log_tick(0.09999999999999999, 2.0), "0.1");
    }

    #[test]
    fn extension_decides_format() {
        assert_eq!(file_kind(Path::new("a.PNG")).unwrap(), FileKind::Png);
        assert_eq!(file_kind(Path::new("a.svg")).unwrap(), FileKind::Svg);
        assert!(file_kind(Path::new("a.pdf")).is_err());
    }
}
