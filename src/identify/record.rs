//! A recorded run as identification reads it: the CSV `semdyn track --record` writes
//! (or a real arm's log with the same columns): `t, phase`, then per joint `q_dK,
//! qd_dK, qK, qdK, tauK, tau_modelK, currentK` for K = 1…5, raw convention, SI.
//! Identification needs the angles read (`qK`) and the currents (`currentK`); the
//! other columns are kept for comparison.
//!
//! ```
//! use semdyn::identify::record::Record;
//! let mut text = String::from("t,phase");
//! for name in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
//!     for j in 1..=5 { text.push_str(&format!(",{name}{j}")); }
//! }
//! text.push('\n');
//! for k in 0..3 {
//!     text.push_str(&format!("{:.3},track", k as f64 * 1e-3));
//!     for _ in 0..35 { text.push_str(",0.5"); }
//!     text.push('\n');
//! }
//! let record = Record::from_csv(&text)?;
//! assert_eq!(record.len(), 3);
//! assert!((record.dt() - 1e-3).abs() < 1e-12);
//! // 0.5 A on J4: τ = I·kt·N = 0.5 · 0.051 · 71 N·m.
//! assert!((record.motor_torque(3)[0] - 0.5 * 0.051 * 71.0).abs() < 1e-12);
//! # Ok::<(), semdyn::identify::record::RecordError>(())
//! ```

use crate::youbot::JOINT_COUNT;
use crate::youbot::units::JointDrive;

/// The per-joint quantities of a record, in its column order.
const QUANTITIES: [&str; 7] = ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"];

/// Why a record cannot be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RecordError {
    /// No header, or no rows.
    #[error("the record is empty: it needs a header and at least two rows")]
    Empty,
    /// A column the record must have is not in the header.
    #[error("the record has no column {0}")]
    MissingColumn(String),
    /// A row with another number of fields than the header.
    #[error("line {line}: {found} fields for the header's {expected}")]
    Fields {
        /// The line (1-based, the header is line 1).
        line: usize,
        /// The header's fields.
        expected: usize,
        /// The row's.
        found: usize,
    },
    /// A field that is not a finite number.
    #[error("line {line}, column {column}: {text:?} is not a finite number")]
    Number {
        /// The line (1-based).
        line: usize,
        /// The column's name.
        column: String,
        /// The field.
        text: String,
    },
    /// A time that does not increase by the record's period (within 1 %).
    #[error("line {line}: the time {t} s does not follow the period {dt} s of the record")]
    Time {
        /// The line (1-based).
        line: usize,
        /// The time there.
        t: f64,
        /// The period of the first two rows.
        dt: f64,
    },
}

/// A recorded run (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// The sample times \[s\].
    pub t: Vec<f64>,
    /// Each row's phase (`approach`, `track`, `return`).
    pub phase: Vec<String>,
    /// Per quantity of [`QUANTITIES`] order, per joint, the samples.
    columns: Vec<[Vec<f64>; JOINT_COUNT]>,
}

impl Record {
    /// Reads the CSV of a record.
    ///
    /// # Errors
    /// [`RecordError`] naming the line and column of what is missing or malformed.
    pub fn from_csv(text: &str) -> Result<Record, RecordError> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (_, header) = lines.next().ok_or(RecordError::Empty)?;
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        let index = |name: &str| {
            names
                .iter()
                .position(|n| *n == name)
                .ok_or_else(|| RecordError::MissingColumn(name.to_string()))
        };
        let t_col = index("t")?;
        let phase_col = index("phase")?;
        let mut at = Vec::with_capacity(QUANTITIES.len());
        for q in QUANTITIES {
            let mut cols = [0usize; JOINT_COUNT];
            for (j, c) in cols.iter_mut().enumerate() {
                *c = index(&format!("{q}{}", j + 1))?;
            }
            at.push(cols);
        }
        let mut record = Record {
            t: Vec::new(),
            phase: Vec::new(),
            columns: vec![core::array::from_fn(|_| Vec::new()); QUANTITIES.len()],
        };
        for (i, line) in lines {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let line = i + 1;
            if fields.len() != names.len() {
                return Err(RecordError::Fields {
                    line,
                    expected: names.len(),
                    found: fields.len(),
                });
            }
            let number = |c: usize| {
                fields[c]
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| RecordError::Number {
                        line,
                        column: names[c].to_string(),
                        text: fields[c].to_string(),
                    })
            };
            record.t.push(number(t_col)?);
            record.phase.push(fields[phase_col].to_string());
            for (cols, store) in at.iter().zip(&mut record.columns) {
                for (c, s) in cols.iter().zip(store.iter_mut()) {
                    s.push(number(*c)?);
                }
            }
        }
        if record.t.len() < 2 {
            return Err(RecordError::Empty);
        }
        let dt = record.t[1] - record.t[0];
        for (k, w) in record.t.windows(2).enumerate() {
            if !(dt > 0.0 && ((w[1] - w[0]) - dt).abs() <= 0.01 * dt) {
                return Err(RecordError::Time {
                    // The header is line 1, row k + 1 is line k + 3 (blank lines aside).
                    line: k + 3,
                    t: w[1],
                    dt,
                });
            }
        }
        Ok(record)
    }

    /// The number of samples.
    #[must_use]
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples (never, for a record read).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The sampling period \[s\] (the rows are evenly spaced).
    #[must_use]
    pub fn dt(&self) -> f64 {
        (self.t[self.len() - 1] - self.t[0]) / (self.len() - 1) as f64
    }

    fn column(&self, quantity: &str, joint: usize) -> &[f64] {
        let q = QUANTITIES.iter().position(|n| *n == quantity).unwrap_or(0);
        &self.columns[q][joint]
    }

    /// Joint `joint`'s (0-based) angles as read \[rad, raw\].
    #[must_use]
    pub fn angles(&self, joint: usize) -> &[f64] {
        self.column("q", joint)
    }

    /// Joint `joint`'s motor current as the module reported it \[A, joint direction\].
    #[must_use]
    pub fn currents(&self, joint: usize) -> &[f64] {
        self.column("current", joint)
    }

    /// Joint `joint`'s torque commanded \[N·m, raw direction\].
    #[must_use]
    pub fn commanded(&self, joint: usize) -> &[f64] {
        self.column("tau", joint)
    }

    /// Joint `joint`'s desired angles \[rad, raw\].
    #[must_use]
    pub fn desired(&self, joint: usize) -> &[f64] {
        self.column("q_d", joint)
    }

    /// Joint `joint`'s motor torque from its currents, `τ = I·kt·N` with the arm's
    /// torque constant and gear ratio ([`JointDrive::amps_to_torque`]: no gearbox
    /// efficiency) \[N·m, raw direction\]: what the motor exerted, friction included.
    #[must_use]
    pub fn motor_torque(&self, joint: usize) -> Vec<f64> {
        let drive = JointDrive::ARM[joint.min(JOINT_COUNT - 1)];
        self.currents(joint)
            .iter()
            .map(|i| drive.amps_to_torque(*i))
            .collect()
    }

    /// The rows of phase `name`.
    #[must_use]
    pub fn rows_in(&self, name: &str) -> Vec<usize> {
        (0..self.len()).filter(|&k| self.phase[k] == name).collect()
    }
}
