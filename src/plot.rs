//! Plots as SVG through `plotters`: line plots of time series (the beam's tip) and the
//! accuracy-cost study's log-log scatter plots. SVG needs no font on the machine (the
//! viewer draws the text), so a plot looks the same wherever it is made.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    Dashed,
    Points,
    /// Hollow points: runs shown but set apart (software-GPU timings).
    HollowPoints,
    LineAndPoints,
}

/// One series. Non-finite points (and, on a log axis, non-positive ones) are dropped
/// rather than poisoning the axis range.
#[derive(Clone, Debug)]
pub struct Series {
    pub label: String,
    pub rgb: [u8; 3],
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

/// A single-panel plot; the axis ranges come from the data.
#[derive(Clone, Debug)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Text placed at data coordinates (labels of chosen points).
    pub notes: Vec<(f64, f64, String)>,
    pub log_x: bool,
    pub log_y: bool,
    pub width: u32,
    pub height: u32,
}

/// A palette that stays apart on white (the tab10 colours).
pub const COLOURS: [[u8; 3]; 10] = [
    [31, 119, 180],
    [214, 39, 40],
    [44, 160, 44],
    [255, 127, 14],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [127, 127, 127],
    [188, 189, 34],
    [23, 190, 207],
];

impl Plot {
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Plot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            notes: Vec::new(),
            log_x: false,
            log_y: false,
            width: 1000,
            height: 640,
        }
    }

    pub fn log_log(mut self) -> Self {
        self.log_x = true;
        self.log_y = true;
        self
    }

    /// The SVG text of the plot.
    pub fn render_svg(&self) -> Result<String, String> {
        let mut svg = String::new();
        {
            let root =
                SVGBackend::with_string(&mut svg, (self.width, self.height)).into_drawing_area();
            self.draw(&root)
                .map_err(|e| format!("cannot draw `{}`: {e}", self.title))?;
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(svg)
    }

    /// Writes the SVG under a temporary name and renames it, so an interrupted run never
    /// leaves a truncated plot.
    pub fn write_svg(&self, path: &Path) -> crate::Result<()> {
        let svg = self.render_svg().map_err(crate::Error::Input)?;
        crate::vtk::write_atomic(path, svg.as_bytes())
    }

    fn keep(&self, p: &(f64, f64)) -> bool {
        p.0.is_finite()
            && p.1.is_finite()
            && (!self.log_x || p.0 > 0.0)
            && (!self.log_y || p.1 > 0.0)
    }

    /// The data range along one axis, widened a little (by a factor on a log axis).
    fn range(&self, axis: usize, log: bool) -> (f64, f64) {
        let values = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| self.keep(p))
            .map(|p| if axis == 0 { p.0 } else { p.1 });
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        if !lo.is_finite() {
            return if log { (0.1, 10.0) } else { (0.0, 1.0) };
        }
        if log {
            let (lo, hi) = if hi / lo < 1.5 {
                (lo / 1.5, hi * 1.5)
            } else {
                (lo, hi)
            };
            (lo / 1.25, hi * 1.25)
        } else {
            let pad = if hi > lo {
                0.05 * (hi - lo)
            } else {
                0.5 * lo.abs().max(1.0)
            };
            (lo - pad, hi + pad)
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(err)?;
        let (x0, x1) = self.range(0, self.log_x);
        let (y0, y1) = self.range(1, self.log_y);
        let mut chart = ChartBuilder::on(root);
        chart
            .caption(&self.title, ("sans-serif", 22))
            .margin(18)
            .x_label_area_size(48)
            .y_label_area_size(72);
        // Four coordinate types (linear or log on each axis) share one body.
        macro_rules! body {
            ($xr:expr, $yr:expr) => {{
                let mut c = chart.build_cartesian_2d($xr, $yr).map_err(err)?;
                c.configure_mesh()
                    .x_desc(&self.x_label)
                    .y_desc(&self.y_label)
                    .x_labels(10)
                    .y_labels(10)
                    .label_style(("sans-serif", 13))
                    .axis_desc_style(("sans-serif", 15))
                    .light_line_style(RGBColor(235, 235, 235))
                    .draw()
                    .map_err(err)?;
                for s in &self.series {
                    let colour = RGBColor(s.rgb[0], s.rgb[1], s.rgb[2]);
                    let pts: Vec<(f64, f64)> =
                        s.points.iter().copied().filter(|p| self.keep(p)).collect();
                    let line =
                        matches!(s.style, Style::Line | Style::Dashed | Style::LineAndPoints);
                    let dots = matches!(s.style, Style::Points | Style::LineAndPoints);
                    let hollow = s.style == Style::HollowPoints;
                    let mut drew_legend = false;
                    if line {
                        let style = colour.stroke_width(2);
                        let anno = if s.style == Style::Dashed {
                            c.draw_series(DashedLineSeries::new(pts.clone(), 8, 5, style))
                                .map_err(err)?
                        } else {
                            c.draw_series(LineSeries::new(pts.clone(), style))
                                .map_err(err)?
                        };
                        if !s.label.is_empty() {
                            anno.label(&s.label).legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                            });
                        }
                        drew_legend = true;
                    }
                    if dots || hollow {
                        let anno = c
                            .draw_series(pts.iter().map(|p| {
                                if hollow {
                                    Circle::new(*p, 4, colour.stroke_width(1))
                                } else {
                                    Circle::new(*p, 3, colour.filled())
                                }
                            }))
                            .map_err(err)?;
                        if !drew_legend && !s.label.is_empty() {
                            anno.label(&s.label).legend(move |(x, y)| {
                                if hollow {
                                    Circle::new((x + 10, y), 4, colour.stroke_width(1))
                                } else {
                                    Circle::new((x + 10, y), 3, colour.filled())
                                }
                            });
                        }
                    }
                }
                for (x, y, text) in &self.notes {
                    if self.keep(&(*x, *y)) {
                        c.draw_series(std::iter::once(Text::new(
                            text.clone(),
                            (*x, *y),
                            ("sans-serif", 11).into_font().color(&RGBColor(60, 60, 60)),
                        )))
                        .map_err(err)?;
                    }
                }
                if self.series.iter().any(|s| !s.label.is_empty()) {
                    c.configure_series_labels()
                        .background_style(WHITE.mix(0.85))
                        .border_style(RGBColor(180, 180, 180))
                        .label_font(("sans-serif", 13))
                        .position(SeriesLabelPosition::UpperRight)
                        .draw()
                        .map_err(err)?;
                }
            }};
        }
        match (self.log_x, self.log_y) {
            (false, false) => body!(x0..x1, y0..y1),
            (true, false) => body!((x0..x1).log_scale(), y0..y1),
            (false, true) => body!(x0..x1, (y0..y1).log_scale()),
            (true, true) => body!((x0..x1).log_scale(), (y0..y1).log_scale()),
        }
        Ok(())
    }
}
