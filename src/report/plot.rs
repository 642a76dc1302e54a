//! Line charts as SVG: one or more series over a common x axis, the y range from the
//! data (or symmetric about zero), a legend. What the reports draw their plots with.
//!
//! ```
//! use semdyn::report::plot::{Chart, Line};
//! let chart = Chart {
//!     title: "J4: position (rad)".into(),
//!     x: vec![0.0, 1.0, 2.0],
//!     x_label: "t (s)".into(),
//!     lines: vec![Line::new("desired", "black", vec![0.0, 1.0, 0.0]), Line::new("measured", "blue", vec![0.0, 0.9, 0.1])],
//!     symmetric: false,
//! };
//! let svg = chart.svg();
//! assert!(svg.starts_with("<svg") && svg.matches("<polyline").count() == 2);
//! ```

use std::fmt::Write as _;

/// One series.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// Its name in the legend.
    pub label: String,
    /// An SVG colour.
    pub color: String,
    /// One value per x.
    pub values: Vec<f64>,
}

impl Line {
    /// A series named `label` drawn in `color`.
    #[must_use]
    pub fn new(label: impl Into<String>, color: impl Into<String>, values: Vec<f64>) -> Line {
        Line {
            label: label.into(),
            color: color.into(),
            values,
        }
    }
}

/// A chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// The title, top left.
    pub title: String,
    /// The x values (ascending); empty: the index.
    pub x: Vec<f64>,
    /// The x axis' label.
    pub x_label: String,
    /// The series.
    pub lines: Vec<Line>,
    /// The y range symmetric about zero (differences), or from the data's minimum to
    /// its maximum.
    pub symmetric: bool,
}

impl Chart {
    /// The chart as an SVG document (640 × 240). Values that are not finite are left
    /// out of the range and drawn at the axis.
    #[must_use]
    pub fn svg(&self) -> String {
        let (w, h, pad) = (640.0, 240.0, 40.0);
        let n = self
            .lines
            .iter()
            .map(|l| l.values.len())
            .max()
            .unwrap_or(0)
            .max(2);
        let finite = || {
            self.lines
                .iter()
                .flat_map(|l| l.values.iter().copied())
                .filter(|v| v.is_finite())
        };
        let (mut lo, mut hi) = if self.symmetric {
            let top = finite().fold(0.0f64, |m, v| m.max(v.abs()));
            (-top, top)
        } else {
            finite().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            })
        };
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (-1.0, 1.0);
        }
        if hi - lo < f64::MIN_POSITIVE * 1e10 {
            (lo, hi) = (lo - 1.0, hi + 1.0);
        }
        let (x0, x1) = match (self.x.first(), self.x.last()) {
            (Some(&a), Some(&b)) if b > a => (a, b),
            _ => (0.0, (n - 1) as f64),
        };
        let xk = |k: usize| self.x.get(k).copied().unwrap_or(k as f64);
        let px = |x: f64| pad + (w - 2.0 * pad) * (x - x0) / (x1 - x0);
        let zero = if lo <= 0.0 && hi >= 0.0 { 0.0 } else { lo };
        let py = |v: f64| {
            let v = if v.is_finite() { v } else { zero };
            h - pad - (h - 2.0 * pad) * (v - lo) / (hi - lo)
        };
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(s, r#"<rect width="{w}" height="{h}" fill="white"/>"#);
        let _ = writeln!(
            s,
            r#"<line x1="{pad}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="gray"/>"#,
            py(zero),
            w - pad,
            py(zero)
        );
        let _ = writeln!(
            s,
            r#"<text x="{pad}" y="20">{}</text><text x="4" y="{:.1}">{}</text><text x="4" y="{:.1}">{}</text><text x="{:.1}" y="{:.1}">{}</text>"#,
            escape(&self.title),
            pad,
            short(hi),
            h - pad,
            short(lo),
            w - pad - 40.0,
            h - 8.0,
            escape(&self.x_label)
        );
        for line in &self.lines {
            let points: Vec<String> = line
                .values
                .iter()
                .enumerate()
                .map(|(k, v)| format!("{:.1},{:.1}", px(xk(k)), py(*v)))
                .collect();
            let _ = writeln!(
                s,
                r#"<polyline fill="none" stroke="{}" stroke-width="1.5" points="{}"/>"#,
                escape(&line.color),
                points.join(" ")
            );
        }
        for (i, line) in self.lines.iter().enumerate() {
            let _ = write!(
                s,
                r#"<text x="{:.1}" y="20" fill="{}">{}</text>"#,
                w - pad - 90.0 * (self.lines.len() - i) as f64 + 50.0,
                escape(&line.color),
                escape(&line.label)
            );
        }
        let _ = writeln!(s, "\n</svg>");
        s
    }
}

/// Four significant digits.
fn short(x: f64) -> String {
    format!("{x:.4}")
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
