//! Tables of joint states with the numbers another side computed for them: the
//! input of `semdyn eval` and the reference of `semdyn diagnose`.
//!
//! CSV: a header naming every column, lines starting with `#` are comments, one state
//! per row. Columns: `q.<joint>`, `qd.<joint>`, `qdd.<joint>`, `tau.<joint>` (inverse
//! dynamics), `g.<joint>` (gravity torques), `M.<joint>.<joint>` (the mass matrix) and
//! `w.<link>.<fx|fy|fz|mx|my|mz>` (a wrench the environment exerts on a link, force and
//! moment about the link origin in link axes). SI units: rad, rad/s, rad/s², N·m (m,
//! m/s, m/s², N for prismatic joints).
//!
//! JSON: `{"joints": [..], "states": [{"q": [..], "qd": [..], "qdd": [..], "tau": [..],
//! "g": [..], "M": [[..], ..], "external": [{"link": .., "force": [..], "moment":
//! [..]}]}, ..]}`, vectors in the order of `joints` (when it is absent, in the order of
//! the model the table is read for). `M` may also be one row-major list.
//!
//! Missing velocities and accelerations are zero; a missing `tau`, `g` or `M` is
//! absent (a table of gravity torques alone has no `tau`). In CSV, a state that does
//! not give one of them leaves all of its cells empty.
//!
//! ```
//! use semdyn::formats::table::StateTable;
//! let t = StateTable::parse("q.a,q.b,g.a,g.b\n0.1,0.2,-1.5,-0.5\n")?;
//! assert_eq!(t.joints, ["a", "b"]);
//! assert_eq!(t.rows[0].g.as_deref(), Some(&[-1.5, -0.5][..]));
//! assert!(t.rows[0].tau.is_none());
//! # Ok::<(), semdyn::formats::table::TableError>(())
//! ```

use std::fmt::Write as _;

/// A wrench the environment exerts on a link in one state (raw coordinates: force in
/// N and moment about the link origin in N·m, in link axes).
#[derive(Clone, Debug, PartialEq)]
pub struct TableWrench {
    /// The link (or named frame's link) it acts on.
    pub link: String,
    /// Force.
    pub force: [f64; 3],
    /// Moment about the link origin.
    pub moment: [f64; 3],
}

/// One state and what the other side computed for it.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct StateRow {
    /// Positions.
    pub q: Vec<f64>,
    /// Velocities (zero when the table has none).
    pub qd: Vec<f64>,
    /// Accelerations (zero when the table has none).
    pub qdd: Vec<f64>,
    /// Inverse-dynamics torques, when given.
    pub tau: Option<Vec<f64>>,
    /// Gravity torques, when given.
    pub g: Option<Vec<f64>>,
    /// The mass matrix, row-major, when given.
    pub m: Option<Vec<f64>>,
    /// External wrenches.
    pub external: Vec<TableWrench>,
}

/// A table of states.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct StateTable {
    /// The joints, in the order of every vector of [`rows`](Self::rows); empty when a
    /// JSON table names none (then the order is the model's).
    pub joints: Vec<String>,
    /// The states.
    pub rows: Vec<StateRow>,
}

/// What is wrong with a table column.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ColumnProblem {
    /// Not `<quantity>.<joint>`.
    #[error(
        "is not `q.<joint>`, `qd.<joint>`, `qdd.<joint>`, `tau.<joint>`, `g.<joint>`, `M.<joint>.<joint>` or `w.<link>.<fx|fy|fz|mx|my|mz>`"
    )]
    Unrecognised,
    /// The same column twice.
    #[error("appears twice")]
    Duplicate,
    /// A joint that has no `q` column.
    #[error("names a joint with no `q.` column")]
    NoPosition,
    /// A joint the model does not have.
    #[error("names a joint the model does not have as a coordinate (its joints: {expected:?})")]
    UnknownJoint {
        /// The model's coordinates.
        expected: Vec<String>,
    },
}

/// What is wrong with a table.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TableError {
    /// No header line.
    #[error("the table has no header")]
    NoHeader,
    /// A bad column.
    #[error("column `{column}` {problem}")]
    Column {
        /// The column as written.
        column: String,
        /// What is wrong.
        problem: ColumnProblem,
    },
    /// A model coordinate without a `q` column.
    #[error("no column `q.{joint}`")]
    MissingJoint {
        /// The joint.
        joint: String,
    },
    /// A row with the wrong number of values.
    #[error("line {line}: {found} values, the header has {expected}")]
    Width {
        /// The line (1-based).
        line: usize,
        /// Values found.
        found: usize,
        /// Columns in the header.
        expected: usize,
    },
    /// A value that is not a finite number.
    #[error("line {line}, column `{column}`: `{value}` is not a finite number")]
    NotANumber {
        /// The line (1-based).
        line: usize,
        /// The column.
        column: String,
        /// The text.
        value: String,
    },
    /// A mass-matrix block that is incomplete.
    #[error("`M` columns must cover every joint pair; {found} of {expected} given")]
    PartialMassMatrix {
        /// Entries given.
        found: usize,
        /// Entries needed.
        expected: usize,
    },
    /// A JSON document that does not parse or has the wrong shape.
    #[error("not a JSON table: {0}")]
    Json(String),
    /// A JSON state with a bad vector.
    #[error("state {state}: `{key}` has {found} values, expected {expected}")]
    JsonLength {
        /// The state (0-based).
        state: usize,
        /// The key.
        key: &'static str,
        /// Values found.
        found: usize,
        /// Values expected.
        expected: usize,
    },
    /// A JSON state whose `q` is missing or whose values are not finite numbers.
    #[error("state {state}: `{key}` is missing or not a list of finite numbers")]
    JsonValue {
        /// The state (0-based).
        state: usize,
        /// The key.
        key: &'static str,
    },
    /// The table gives a different joint list than the model's.
    #[error("the table's joints {found:?} are not the model's coordinates {expected:?}")]
    Joints {
        /// The table's joints.
        found: Vec<String>,
        /// The model's coordinates.
        expected: Vec<String>,
    },
    /// The table has no state.
    #[error("the table has no state")]
    Empty,
    /// A JSON table that names a joint twice.
    #[error("the table names joint `{joint}` twice")]
    DuplicateJoint {
        /// The joint.
        joint: String,
    },
    /// A table without joint names (a JSON table may leave them to the model) has no
    /// CSV: its columns would have no names.
    #[error("the table names no joints, so its CSV columns would have no names")]
    Unnamed,
    /// A joint or link name that cannot be a CSV column's: empty, with a comma or a
    /// line break, or with a space at either end (the reader trims cells).
    #[error("the name {name:?} cannot be written in a CSV column")]
    CsvName {
        /// The name.
        name: String,
    },
    /// A CSV row that leaves some of a quantity's cells empty and fills others (a
    /// quantity not given in a state leaves all of its cells empty).
    #[error("line {line}: `{quantity}` is given for some joints and left empty for others")]
    PartlyGiven {
        /// The line (1-based).
        line: usize,
        /// The quantity: `tau`, `g` or `M`.
        quantity: &'static str,
    },
}

const WRENCH_COMPONENTS: [&str; 6] = ["fx", "fy", "fz", "mx", "my", "mz"];

/// A CSV column's meaning.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Column {
    /// Vector (0 q, 1 qd, 2 qdd, 3 tau, 4 g) and joint.
    Joint(usize, usize),
    /// Mass-matrix entry (row joint, column joint).
    Mass(usize, usize),
    /// Wrench and component.
    Wrench(usize, usize),
}

const VECTORS: [&str; 5] = ["q", "qd", "qdd", "tau", "g"];

fn finite(line: usize, column: &str, v: &str) -> Result<f64, TableError> {
    match v.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(TableError::NotANumber {
            line,
            column: column.to_string(),
            value: v.to_string(),
        }),
    }
}

fn column_error(column: &str, problem: ColumnProblem) -> TableError {
    TableError::Column {
        column: column.to_string(),
        problem,
    }
}

impl StateTable {
    /// Reads a table, CSV or JSON (told apart by a leading `{`).
    ///
    /// # Errors
    /// [`TableError`] naming the line, column or state.
    pub fn parse(text: &str) -> Result<StateTable, TableError> {
        let t = text.trim_start_matches('\u{feff}');
        let table = if t.trim_start().starts_with('{') {
            Self::parse_json(t)?
        } else {
            Self::parse_csv(t)?
        };
        if table.rows.is_empty() {
            return Err(TableError::Empty);
        }
        Ok(table)
    }

    fn parse_csv(text: &str) -> Result<StateTable, TableError> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
        let Some((_, header)) = lines.next() else {
            return Err(TableError::NoHeader);
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        // Joints in the order of their `q` columns.
        let mut joints: Vec<String> = Vec::new();
        for name in &names {
            if let Some(j) = name.strip_prefix("q.") {
                if joints.iter().any(|x| x == j) {
                    return Err(column_error(name, ColumnProblem::Duplicate));
                }
                joints.push(j.to_string());
            }
        }
        let joint = |name: &str, j: &str| {
            joints
                .iter()
                .position(|x| x == j)
                .ok_or_else(|| column_error(name, ColumnProblem::NoPosition))
        };
        let mut columns = Vec::with_capacity(names.len());
        let mut links: Vec<String> = Vec::new();
        for name in &names {
            let (kind, rest) = name
                .split_once('.')
                .ok_or_else(|| column_error(name, ColumnProblem::Unrecognised))?;
            let column = if let Some(k) = VECTORS.iter().position(|v| *v == kind) {
                Column::Joint(k, joint(name, rest)?)
            } else if kind == "M" {
                // Joint names may hold dots: try every split.
                let split = (0..rest.len())
                    .filter(|&i| rest.as_bytes()[i] == b'.')
                    .find_map(|i| {
                        let (a, b) = (&rest[..i], &rest[i + 1..]);
                        Some((joint(name, a).ok()?, joint(name, b).ok()?))
                    });
                let (a, b) = split.ok_or_else(|| column_error(name, ColumnProblem::NoPosition))?;
                Column::Mass(a, b)
            } else if kind == "w" {
                let (link, c) = rest
                    .rsplit_once('.')
                    .ok_or_else(|| column_error(name, ColumnProblem::Unrecognised))?;
                let k = WRENCH_COMPONENTS
                    .iter()
                    .position(|x| *x == c)
                    .ok_or_else(|| column_error(name, ColumnProblem::Unrecognised))?;
                let w = match links.iter().position(|l| l == link) {
                    Some(w) => w,
                    None => {
                        links.push(link.to_string());
                        links.len() - 1
                    }
                };
                Column::Wrench(w, k)
            } else {
                return Err(column_error(name, ColumnProblem::Unrecognised));
            };
            if columns.contains(&column) {
                return Err(column_error(name, ColumnProblem::Duplicate));
            }
            columns.push(column);
        }
        let n = joints.len();
        let has = |k: usize| {
            columns
                .iter()
                .any(|c| matches!(c, Column::Joint(v, _) if *v == k))
        };
        let (has_tau, has_g) = (has(3), has(4));
        let masses = columns
            .iter()
            .filter(|c| matches!(c, Column::Mass(..)))
            .count();
        if masses != 0 && masses != n * n {
            return Err(TableError::PartialMassMatrix {
                found: masses,
                expected: n * n,
            });
        }
        let mut rows = Vec::new();
        for (line, text) in lines {
            let line = line + 1;
            let values: Vec<&str> = text.split(',').map(str::trim).collect();
            if values.len() != columns.len() {
                return Err(TableError::Width {
                    line,
                    found: values.len(),
                    expected: columns.len(),
                });
            }
            let mut vectors = vec![vec![0.0; n]; 5];
            let mut m = vec![0.0; n * n];
            let mut external: Vec<TableWrench> = links
                .iter()
                .map(|l| TableWrench {
                    link: l.clone(),
                    force: [0.0; 3],
                    moment: [0.0; 3],
                })
                .collect();
            // τ (3), g (4) and M (5) may be left empty in a row, all of a quantity's
            // cells at once: not given in that state (as a JSON state can omit them).
            let (mut cells, mut empty) = ([0usize; 6], [0usize; 6]);
            for ((c, v), name) in columns.iter().zip(&values).zip(&names) {
                let quantity = match *c {
                    Column::Joint(k, _) if k >= 3 => Some(k),
                    Column::Mass(..) => Some(5),
                    _ => None,
                };
                if let Some(k) = quantity {
                    cells[k] += 1;
                    if v.is_empty() {
                        empty[k] += 1;
                        continue;
                    }
                }
                let x = finite(line, name, v)?;
                match *c {
                    Column::Joint(k, j) => vectors[k][j] = x,
                    Column::Mass(a, b) => m[a * n + b] = x,
                    Column::Wrench(w, k) if k < 3 => external[w].force[k] = x,
                    Column::Wrench(w, k) => external[w].moment[k - 3] = x,
                }
            }
            for (k, quantity) in [(3, "tau"), (4, "g"), (5, "M")] {
                if empty[k] != 0 && empty[k] != cells[k] {
                    return Err(TableError::PartlyGiven { line, quantity });
                }
            }
            let given = |k: usize| cells[k] != 0 && empty[k] == 0;
            let g = vectors.pop().filter(|_| has_g && given(4));
            let tau = vectors.pop().filter(|_| has_tau && given(3));
            let qdd = vectors.pop().unwrap_or_default();
            let qd = vectors.pop().unwrap_or_default();
            let q = vectors.pop().unwrap_or_default();
            rows.push(StateRow {
                q,
                qd,
                qdd,
                tau,
                g,
                m: (masses != 0 && given(5)).then_some(m),
                external,
            });
        }
        Ok(StateTable { joints, rows })
    }

    fn parse_json(text: &str) -> Result<StateTable, TableError> {
        let v: serde_json::Value =
            serde_json::from_str(text).map_err(|e| TableError::Json(e.to_string()))?;
        let joints: Vec<String> = match v.get("joints") {
            None => Vec::new(),
            Some(j) => serde_json::from_value(j.clone())
                .map_err(|e| TableError::Json(format!("`joints`: {e}")))?,
        };
        if let Some((k, j)) = joints
            .iter()
            .enumerate()
            .find(|(k, j)| joints[..*k].contains(j))
        {
            let _ = k;
            return Err(TableError::DuplicateJoint { joint: j.clone() });
        }
        let states = v
            .get("states")
            .and_then(|s| s.as_array())
            .ok_or_else(|| TableError::Json("no `states` array".to_string()))?;
        let mut n = (!joints.is_empty()).then_some(joints.len());
        let mut rows = Vec::with_capacity(states.len());
        for (i, s) in states.iter().enumerate() {
            let numbers = |key: &'static str| -> Result<Option<Vec<f64>>, TableError> {
                let Some(x) = s.get(key) else {
                    return Ok(None);
                };
                let flat: Option<Vec<f64>> = match x {
                    serde_json::Value::Array(a) if a.iter().all(|r| r.is_array()) => a
                        .iter()
                        .flat_map(|r| r.as_array().into_iter().flatten())
                        .map(|e| e.as_f64().filter(|f| f.is_finite()))
                        .collect(),
                    serde_json::Value::Array(a) => a
                        .iter()
                        .map(|e| e.as_f64().filter(|f| f.is_finite()))
                        .collect(),
                    _ => None,
                };
                flat.map(Some)
                    .ok_or(TableError::JsonValue { state: i, key })
            };
            let q = numbers("q")?.ok_or(TableError::JsonValue { state: i, key: "q" })?;
            let n = *n.get_or_insert(q.len());
            let sized = |key: &'static str, v: Option<Vec<f64>>, len: usize| match v {
                Some(v) if v.len() != len => Err(TableError::JsonLength {
                    state: i,
                    key,
                    found: v.len(),
                    expected: len,
                }),
                v => Ok(v),
            };
            let q = sized("q", Some(q), n)?.unwrap_or_default();
            let qd = sized("qd", numbers("qd")?, n)?.unwrap_or_else(|| vec![0.0; n]);
            let qdd = sized("qdd", numbers("qdd")?, n)?.unwrap_or_else(|| vec![0.0; n]);
            let tau = sized("tau", numbers("tau")?, n)?;
            let g = sized("g", numbers("g")?, n)?;
            let m = sized("M", numbers("M")?, n * n)?;
            let external = match s.get("external") {
                None => Vec::new(),
                Some(x) => {
                    let given: Vec<WrenchJson> = serde_json::from_value(x.clone())
                        .map_err(|e| TableError::Json(format!("state {i}: `external`: {e}")))?;
                    given
                        .into_iter()
                        .map(|w| TableWrench {
                            link: w.link,
                            force: w.force,
                            moment: w.moment,
                        })
                        .collect()
                }
            };
            rows.push(StateRow {
                q,
                qd,
                qdd,
                tau,
                g,
                m,
                external,
            });
        }
        Ok(StateTable { joints, rows })
    }

    /// The same table with its vectors in the order of `joints` (the model's
    /// coordinates). A table that names no joints is taken to be in that order
    /// already.
    ///
    /// # Errors
    /// [`TableError::Column`] for a joint the model does not have,
    /// [`TableError::MissingJoint`] for a coordinate the table lacks,
    /// [`TableError::JsonLength`] for an unnamed table of another width.
    pub fn in_order(&self, joints: &[String]) -> Result<StateTable, TableError> {
        let n = joints.len();
        if self.joints.is_empty() {
            if let Some(r) = self.rows.iter().position(|r| r.q.len() != n) {
                return Err(TableError::JsonLength {
                    state: r,
                    key: "q",
                    found: self.rows[r].q.len(),
                    expected: n,
                });
            }
            let mut t = self.clone();
            t.joints = joints.to_vec();
            return Ok(t);
        }
        if let Some(unknown) = self.joints.iter().find(|j| !joints.contains(j)) {
            return Err(column_error(
                &format!("q.{unknown}"),
                ColumnProblem::UnknownJoint {
                    expected: joints.to_vec(),
                },
            ));
        }
        // perm[k]: the table's index of the model's joint k.
        let perm = joints
            .iter()
            .map(|j| {
                self.joints
                    .iter()
                    .position(|x| x == j)
                    .ok_or_else(|| TableError::MissingJoint { joint: j.clone() })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let pick = |v: &[f64]| perm.iter().map(|&k| v[k]).collect::<Vec<f64>>();
        let rows = self
            .rows
            .iter()
            .map(|r| StateRow {
                q: pick(&r.q),
                qd: pick(&r.qd),
                qdd: pick(&r.qdd),
                tau: r.tau.as_deref().map(pick),
                g: r.g.as_deref().map(pick),
                m: r.m.as_ref().map(|m| {
                    let t = self.joints.len();
                    let mut out = Vec::with_capacity(n * n);
                    for &a in &perm {
                        for &b in &perm {
                            out.push(m[a * t + b]);
                        }
                    }
                    out
                }),
                external: r.external.clone(),
            })
            .collect();
        Ok(StateTable {
            joints: joints.to_vec(),
            rows,
        })
    }

    /// Whether any state moves (a non-zero velocity or acceleration).
    pub fn moves(&self) -> bool {
        self.rows
            .iter()
            .any(|r| r.qd.iter().chain(&r.qdd).any(|x| *x != 0.0))
    }

    /// The table as CSV in this module's columns, every number with the digits that
    /// read back to the same `f64`. A `tau`, `g` or `M` that a state does not give
    /// is left empty in its row; every link any state pushes on gets its wrench
    /// columns (zero in a state without a wrench there, and two wrenches a state
    /// puts on one link summed).
    ///
    /// ```
    /// use semdyn::formats::table::StateTable;
    /// let t = StateTable::parse("q.a,tau.a\n0.5,0.1\n")?;
    /// assert_eq!(StateTable::parse(&t.to_csv()?)?, t);
    /// # Ok::<(), semdyn::formats::table::TableError>(())
    /// ```
    ///
    /// # Errors
    /// [`TableError::Unnamed`] for a table that names no joints,
    /// [`TableError::CsvName`] for a joint or link name a CSV column cannot hold.
    pub fn to_csv(&self) -> Result<String, TableError> {
        if self.joints.is_empty() && self.rows.iter().any(|r| !r.q.is_empty()) {
            return Err(TableError::Unnamed);
        }
        let links = self
            .rows
            .iter()
            .flat_map(|r| r.external.iter().map(|w| &w.link));
        if let Some(bad) = self
            .joints
            .iter()
            .chain(links)
            .find(|n| n.is_empty() || n.contains([',', '\n', '\r']) || n.trim() != n.as_str())
        {
            return Err(TableError::CsvName { name: bad.clone() });
        }
        let mut s = String::new();
        let any = |f: fn(&StateRow) -> bool| self.rows.iter().any(f);
        let (with_tau, with_g, with_m) = (
            any(|r| r.tau.is_some()),
            any(|r| r.g.is_some()),
            any(|r| r.m.is_some()),
        );
        let mut header: Vec<String> = Vec::new();
        let mut keys = vec!["q", "qd", "qdd"];
        keys.extend(with_tau.then_some("tau"));
        keys.extend(with_g.then_some("g"));
        for k in &keys {
            header.extend(self.joints.iter().map(|j| format!("{k}.{j}")));
        }
        if with_m {
            for a in &self.joints {
                header.extend(self.joints.iter().map(|b| format!("M.{a}.{b}")));
            }
        }
        // Every link any state pushes on; a state without a wrench there has zero.
        let mut links: Vec<&str> = Vec::new();
        for w in self.rows.iter().flat_map(|r| &r.external) {
            if !links.contains(&w.link.as_str()) {
                links.push(&w.link);
            }
        }
        for l in &links {
            header.extend(WRENCH_COMPONENTS.iter().map(|c| format!("w.{l}.{c}")));
        }
        let _ = writeln!(s, "{}", header.join(","));
        let n = self.joints.len();
        for r in &self.rows {
            let mut cells: Vec<String> = Vec::new();
            let mut put = |v: Option<&Vec<f64>>, len: usize| match v {
                Some(v) => cells.extend(v.iter().map(|x| format!("{x:?}"))),
                None => cells.extend(std::iter::repeat_n(String::new(), len)),
            };
            put(Some(&r.q), n);
            put(Some(&r.qd), n);
            put(Some(&r.qdd), n);
            if with_tau {
                put(r.tau.as_ref(), n);
            }
            if with_g {
                put(r.g.as_ref(), n);
            }
            if with_m {
                put(r.m.as_ref(), n * n);
            }
            for l in &links {
                let mut w = [0.0; 6];
                for e in r.external.iter().filter(|e| e.link == *l) {
                    for k in 0..3 {
                        w[k] += e.force[k];
                        w[k + 3] += e.moment[k];
                    }
                }
                cells.extend(w.iter().map(|x| format!("{x:?}")));
            }
            let _ = writeln!(s, "{}", cells.join(","));
        }
        Ok(s)
    }
}

/// One external wrench in a JSON table.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct WrenchJson {
    link: String,
    #[serde(default)]
    force: [f64; 3],
    #[serde(default)]
    moment: [f64; 3],
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_columns_in_any_order_with_mass_matrix() {
        let t = StateTable::parse(
            "# c\nM.a.a,M.a.b,M.b.a,M.b.b,tau.b,q.b,q.a,tau.a\n1,2,2,5,0.5,0.2,0.1,-1\n",
        )
        .unwrap();
        assert_eq!(t.joints, ["b", "a"]);
        let r = &t.rows[0];
        assert_eq!(r.q, [0.2, 0.1]);
        assert_eq!(r.tau.as_deref(), Some(&[0.5, -1.0][..]));
        // M indices follow the table's joint order (b, a).
        assert_eq!(r.m.as_deref(), Some(&[5.0, 2.0, 2.0, 1.0][..]));
        let o = t.in_order(&["a".to_string(), "b".to_string()]).unwrap();
        assert_eq!(o.rows[0].q, [0.1, 0.2]);
        assert_eq!(o.rows[0].m.as_deref(), Some(&[1.0, 2.0, 2.0, 5.0][..]));
        assert_eq!(o.rows[0].tau.as_deref(), Some(&[-1.0, 0.5][..]));
    }

    #[test]
    fn errors_name_the_place() {
        assert_eq!(StateTable::parse("# only\n"), Err(TableError::NoHeader));
        assert!(matches!(
            StateTable::parse("q.a,x.a\n1,2\n"),
            Err(TableError::Column {
                problem: ColumnProblem::Unrecognised,
                ..
            })
        ));
        assert!(matches!(
            StateTable::parse("q.a,tau.b\n1,2\n"),
            Err(TableError::Column {
                problem: ColumnProblem::NoPosition,
                ..
            })
        ));
        assert_eq!(
            StateTable::parse("q.a,tau.a\n1,nan\n"),
            Err(TableError::NotANumber {
                line: 2,
                column: "tau.a".into(),
                value: "nan".into()
            })
        );
        assert!(matches!(
            StateTable::parse("q.a,tau.a\n1\n"),
            Err(TableError::Width {
                line: 2,
                found: 1,
                expected: 2
            })
        ));
        assert!(matches!(
            StateTable::parse("q.a,q.b,M.a.a\n1,2,3\n"),
            Err(TableError::PartialMassMatrix {
                found: 1,
                expected: 4
            })
        ));
        assert_eq!(StateTable::parse("q.a\n"), Err(TableError::Empty));
        let t = StateTable::parse("q.a,tau.a\n1,2\n").unwrap();
        assert_eq!(
            t.in_order(&["a".to_string(), "c".to_string()]),
            Err(TableError::MissingJoint { joint: "c".into() })
        );
        assert!(matches!(
            t.in_order(&["z".to_string()]),
            Err(TableError::Column {
                problem: ColumnProblem::UnknownJoint { .. },
                ..
            })
        ));
    }

    #[test]
    fn states_that_give_different_quantities_and_wrenches_round_trip_through_csv() {
        // Found by the `table` fuzz target: the CSV of such a table had ragged rows
        // and no wrench columns.
        let t = StateTable::parse(
            r#"{"joints":["a","b"],"states":[{"q":[1,2],"tau":[3,4],"M":[1,0,0,2],
            "external":[{"link":"l2","force":[0,0,1],"moment":[0,1,0]}]},{"q":[0,0.5],"g":[1,2]}]}"#,
        )
        .unwrap();
        let csv = t.to_csv().unwrap();
        let back = StateTable::parse(&csv).unwrap();
        assert_eq!(back.rows[0].tau, Some(vec![3.0, 4.0]), "{csv}");
        assert_eq!(back.rows[1].tau, None);
        assert_eq!(back.rows[0].g, None);
        assert_eq!(back.rows[1].g, Some(vec![1.0, 2.0]));
        assert_eq!(back.rows[0].m, Some(vec![1.0, 0.0, 0.0, 2.0]));
        assert_eq!(back.rows[1].m, None);
        assert_eq!(back.rows[0].external[0].force, [0.0, 0.0, 1.0]);
        assert_eq!(back.rows[0].external[0].moment, [0.0, 1.0, 0.0]);
        assert_eq!(back.rows[1].external[0].force, [0.0; 3]);
        assert_eq!(
            StateTable::parse(r#"{"joints":["b","b"],"states":[{"q":[1,2]}]}"#),
            Err(TableError::DuplicateJoint { joint: "b".into() })
        );
        let unnamed = StateTable::parse(r#"{"states":[{"q":[1,2]}]}"#).unwrap();
        assert_eq!(unnamed.to_csv(), Err(TableError::Unnamed));
        let comma = StateTable::parse(r#"{"joints":["a,b"],"states":[{"q":[1]}]}"#).unwrap();
        assert_eq!(
            comma.to_csv(),
            Err(TableError::CsvName { name: "a,b".into() })
        );
        assert_eq!(
            StateTable::parse("q.a,q.b,tau.a,tau.b\n1,2,3,\n"),
            Err(TableError::PartlyGiven {
                line: 2,
                quantity: "tau"
            })
        );
    }

    #[test]
    fn json_states_with_nested_mass_matrix() {
        let t = StateTable::parse(
            r#"{"joints":["a","b"],"states":[{"q":[1,2],"g":[3,4],"M":[[1,0],[0,2]]}]}"#,
        )
        .unwrap();
        assert_eq!(t.rows[0].m.as_deref(), Some(&[1.0, 0.0, 0.0, 2.0][..]));
        assert_eq!(t.rows[0].qd, [0.0, 0.0]);
        assert!(!t.moves());
        assert!(matches!(
            StateTable::parse(r#"{"states":[{"q":[1,2],"tau":[1]}]}"#),
            Err(TableError::JsonLength {
                state: 0,
                key: "tau",
                found: 1,
                expected: 2
            })
        ));
        assert!(matches!(
            StateTable::parse(r#"{"states":[{"q":[1,"x"]}]}"#),
            Err(TableError::JsonValue { state: 0, key: "q" })
        ));
    }

    #[test]
    fn csv_round_trip_is_exact() {
        let t = StateTable {
            joints: vec!["a".into()],
            rows: vec![StateRow {
                q: vec![0.1 + 0.2],
                qd: vec![1.0 / 3.0],
                qdd: vec![-2e-300],
                tau: Some(vec![std::f64::consts::PI]),
                g: Some(vec![1e300]),
                m: Some(vec![0.7]),
                external: Vec::new(),
            }],
        };
        assert_eq!(StateTable::parse(&t.to_csv().unwrap()).unwrap(), t);
    }
}
