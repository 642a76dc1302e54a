//! Code in another language as a [`UserEngine`]: a program that speaks the referee's
//! line protocol on its standard input and output (`semdyn conformance
//! --engine-cmd`). One JSON object per line each way:
//!
//! 1. semdyn sends the hello: `{"protocol": "semdyn-referee/1", "model": {"name",
//!    "format": "urdf", "urdf": <the model as URDF text>, "path": <its file, or
//!    null>}, "joints": [<the model's joint order>], "links": [<links asked about>]}`.
//! 2. The program answers with its declaration, every field optional: `{"name",
//!    "joints": [<its joint order, by name>], "angles": "rad" | "deg", "zero":
//!    [<its angles at the model's zero>], "jacobian": {"axes": "world" | "local",
//!    "rows": "linear_first" | "angular_first"}, "computes": ["tau", "g", "M", "c",
//!    "fd", "pose", "jacobian"]}` ([`Conventions`]; without `computes`, everything is
//!    asked).
//! 3. Then one request per line, `{"id": 7, "ask": "tau", "q": [..], "qd": [..],
//!    "qdd": [..]}` (`g` and `M` send `q`; `c` sends `q`, `qd`; `fd` sends `q`, `qd`,
//!    `tau`; `pose` and `jacobian` send `q` and `link`), in the program's order and
//!    units; the program answers `{"id": 7, "value": ..}`: a list for a vector,
//!    a list of rows for `M` (n × n), a pose (4 × 4) and a Jacobian (6 × n); `null`
//!    when it does not compute it; `{"id": 7, "error": "…"}` when it fails. An entry
//!    `null`, `NaN` or `±Infinity` (as Python's `json` writes them) is not finite:
//!    a problem of the report.
//! 4. When semdyn is done it closes the program's standard input.
//!
//! A 20-line Python program with Pinocchio is `conformance/referee/pinocchio_engine.py`
//! (docs/testing.md §"From another language").

use std::collections::VecDeque;
use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use serde_json::{Value as Json, json};

use super::engine::{
    AngleUnit, Answer, Conventions, JacobianConvention, JacobianRows, NotAnswered, UserEngine,
};
use super::quantity::Quantity;
use crate::dynamics::kinematics::JacobianAxes;
use crate::model::Model;

/// The protocol's name and version, in the hello.
pub const PROTOCOL: &str = "semdyn-referee/1";

/// How many of the program's last lines of standard error an error carries.
pub const STDERR_LINES: usize = 20;

/// How long semdyn waits for one line of the program by default.
pub const TIMEOUT: Duration = Duration::from_secs(60);

/// What went wrong with the program.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExternalError {
    /// It could not be started.
    #[error("`{command}` could not be started: {source}")]
    Spawn {
        /// The command.
        command: String,
        /// The error.
        source: std::io::Error,
    },
    /// Writing to it or reading from it failed.
    #[error("`{command}`: {source}")]
    Io {
        /// The command.
        command: String,
        /// The error.
        source: std::io::Error,
    },
    /// It closed its output (exited) before answering.
    #[error(
        "`{command}` closed its output before answering {waiting}{}",
        said(stderr)
    )]
    Closed {
        /// The command.
        command: String,
        /// What was awaited (`the hello`, `request 7`).
        waiting: String,
        /// The last lines it wrote to its standard error.
        stderr: String,
    },
    /// It did not answer in time.
    #[error("`{command}` did not answer {waiting} within {seconds} s")]
    Timeout {
        /// The command.
        command: String,
        /// What was awaited.
        waiting: String,
        /// The wait.
        seconds: u64,
    },
    /// A line is not the JSON the protocol asks for.
    #[error("`{command}`, line {line} of its output: {problem}: {text}")]
    Protocol {
        /// The command.
        command: String,
        /// The line number (1 is its declaration).
        line: usize,
        /// What is wrong.
        problem: ProtocolProblem,
        /// The line (at most 200 characters).
        text: String,
    },
    /// An earlier error ended the dialogue.
    #[error("`{command}` is no longer asked: {first}")]
    Ended {
        /// The command.
        command: String,
        /// The error that ended it.
        first: String,
    },
    /// The program reported an error for a request.
    #[error("`{command}` failed request {id} ({ask}): {message}")]
    Failed {
        /// The command.
        command: String,
        /// The request.
        id: u64,
        /// Its quantity.
        ask: &'static str,
        /// The program's message.
        message: String,
    },
}

fn said(stderr: &str) -> String {
    if stderr.is_empty() {
        String::new()
    } else {
        format!("; its standard error ended with:\n{stderr}")
    }
}

/// What is wrong with a line of the program.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ProtocolProblem {
    /// Not JSON.
    #[error("not JSON ({0})")]
    NotJson(String),
    /// Not an object.
    #[error("not a JSON object")]
    NotAnObject,
    /// A field has the wrong type or value.
    #[error("field `{field}` must be {expected}")]
    Field {
        /// The field.
        field: &'static str,
        /// What it must be.
        expected: &'static str,
    },
    /// An answer to another request.
    #[error("answers request {found}, not {expected}")]
    OutOfOrder {
        /// The request asked.
        expected: u64,
        /// The id of the answer.
        found: u64,
    },
}

/// A running program under test.
#[derive(Debug)]
pub struct External {
    command: String,
    child: Child,
    stdin: Option<ChildStdin>,
    lines: Receiver<std::io::Result<String>>,
    /// The last lines of its standard error.
    stderr: Arc<Mutex<VecDeque<String>>>,
    timeout: Duration,
    line: usize,
    next: u64,
    name: String,
    conventions: Conventions,
    computes: Option<Vec<Quantity>>,
    /// The first error that ended the dialogue (the program hung, exited or broke
    /// the protocol): every later request fails at once.
    broken: Option<ExternalError>,
}

impl External {
    /// Starts `command` (through `sh -c`), sends the hello for `model` (its URDF text,
    /// its file `path` when it has one, the `links` poses and Jacobians will be asked
    /// for) and reads the declaration.
    ///
    /// # Errors
    /// [`ExternalError`] when the program does not start, or its declaration is not
    /// the protocol's.
    pub fn spawn(
        command: &str,
        model: &Model,
        urdf: &str,
        path: Option<&Path>,
        links: &[String],
        timeout: Duration,
    ) -> Result<External, ExternalError> {
        let mut child = Command::new("sh")
            .arg("-c")
            .arg(command)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|source| ExternalError::Spawn {
                command: command.to_string(),
                source,
            })?;
        let stdin = child.stdin.take();
        let stdout = child.stdout.take();
        let (tx, rx) = channel();
        if let Some(out) = stdout {
            // A reader thread, so that a program that hangs times out.
            let _ = std::thread::spawn(move || {
                for line in BufReader::new(out).lines() {
                    if tx.send(line).is_err() {
                        break;
                    }
                }
            });
        }
        // Its standard error is kept (the last lines), not passed on: a library does
        // not print, and a child it leaves behind must not hold the caller's stderr.
        let kept = Arc::new(Mutex::new(VecDeque::new()));
        if let Some(err) = child.stderr.take() {
            let kept = Arc::clone(&kept);
            let _ = std::thread::spawn(move || {
                for line in BufReader::new(err).lines().map_while(Result::ok) {
                    if let Ok(mut k) = kept.lock() {
                        if k.len() == STDERR_LINES {
                            let _ = k.pop_front();
                        }
                        k.push_back(line);
                    }
                }
            });
        }
        let mut e = External {
            command: command.to_string(),
            child,
            stdin,
            lines: rx,
            stderr: kept,
            timeout,
            line: 0,
            next: 0,
            name: command.to_string(),
            conventions: Conventions::default(),
            computes: None,
            broken: None,
        };
        let hello = json!({
            "protocol": PROTOCOL,
            "model": {
                "name": model.name,
                "format": "urdf",
                "urdf": urdf,
                "path": path.map(|p| p.display().to_string()),
            },
            "joints": model.movable_joints().map(|j| j.name.as_str()).collect::<Vec<_>>(),
            "links": links,
        });
        // A program that exits at once closes its input before the hello is written:
        // what it printed says more than the broken pipe.
        let sent = e.send(&hello);
        let d = e.receive("the hello")?;
        e.declare(&d)?;
        sent?;
        Ok(e)
    }

    fn problem(&self, problem: ProtocolProblem, text: &str) -> ExternalError {
        ExternalError::Protocol {
            command: self.command.clone(),
            line: self.line,
            problem,
            text: text.chars().take(200).collect(),
        }
    }

    fn send(&mut self, v: &Json) -> Result<(), ExternalError> {
        let io = |source| ExternalError::Io {
            command: self.command.clone(),
            source,
        };
        let stdin = self.stdin.as_mut().ok_or_else(|| {
            io(std::io::Error::new(
                std::io::ErrorKind::BrokenPipe,
                "its input is closed",
            ))
        })?;
        writeln!(stdin, "{v}")
            .and_then(|()| stdin.flush())
            .map_err(io)
    }

    fn receive(&mut self, waiting: &str) -> Result<serde_json::Map<String, Json>, ExternalError> {
        let text = match self.lines.recv_timeout(self.timeout) {
            Ok(Ok(t)) => t,
            Ok(Err(source)) => {
                return Err(ExternalError::Io {
                    command: self.command.clone(),
                    source,
                });
            }
            Err(RecvTimeoutError::Timeout) => {
                return Err(ExternalError::Timeout {
                    command: self.command.clone(),
                    waiting: waiting.to_string(),
                    seconds: self.timeout.as_secs(),
                });
            }
            Err(RecvTimeoutError::Disconnected) => {
                // Its standard error may still be on the way (a program that closed
                // its output but runs on is not waited for long).
                for _ in 0..50 {
                    if matches!(self.child.try_wait(), Ok(Some(_))) {
                        break;
                    }
                    std::thread::sleep(Duration::from_millis(10));
                }
                std::thread::sleep(Duration::from_millis(20));
                return Err(ExternalError::Closed {
                    command: self.command.clone(),
                    waiting: waiting.to_string(),
                    stderr: self.stderr_tail(),
                });
            }
        };
        self.line += 1;
        match serde_json::from_str::<Json>(&non_finite_as_null(&text)) {
            Ok(Json::Object(m)) => Ok(m),
            Ok(_) => Err(self.problem(ProtocolProblem::NotAnObject, &text)),
            Err(e) => Err(self.problem(ProtocolProblem::NotJson(e.to_string()), &text)),
        }
    }

    fn declare(&mut self, d: &serde_json::Map<String, Json>) -> Result<(), ExternalError> {
        let text = Json::Object(d.clone()).to_string();
        let (command, line) = (self.command.clone(), self.line);
        let field = |field: &'static str, expected: &'static str| ExternalError::Protocol {
            command: command.clone(),
            line,
            problem: ProtocolProblem::Field { field, expected },
            text: text.chars().take(200).collect(),
        };
        let strings = |v: &Json| -> Option<Vec<String>> {
            v.as_array()?
                .iter()
                .map(|x| x.as_str().map(str::to_string))
                .collect()
        };
        let mut c = Conventions::default();
        let mut name = None;
        if let Some(n) = d.get("name") {
            name = Some(
                n.as_str()
                    .ok_or_else(|| field("name", "a string"))?
                    .to_string(),
            );
        }
        if let Some(j) = d.get("joints").filter(|j| !j.is_null()) {
            c.joints = Some(strings(j).ok_or_else(|| field("joints", "a list of joint names"))?);
        }
        if let Some(a) = d.get("angles") {
            c.angles = match a.as_str() {
                Some("rad") => AngleUnit::Radians,
                Some("deg") => AngleUnit::Degrees,
                _ => return Err(field("angles", "\"rad\" or \"deg\"")),
            };
        }
        if let Some(z) = d.get("zero").filter(|z| !z.is_null()) {
            c.zero = Some(
                z.as_array()
                    .and_then(|a| a.iter().map(Json::as_f64).collect::<Option<Vec<_>>>())
                    .ok_or_else(|| field("zero", "a list of numbers"))?,
            );
        }
        if let Some(j) = d.get("jacobian") {
            let mut jc = JacobianConvention::default();
            match j.get("axes").map(Json::as_str) {
                None => {}
                Some(Some("world")) => jc.axes = JacobianAxes::WorldAligned,
                Some(Some("local")) => jc.axes = JacobianAxes::Local,
                Some(_) => return Err(field("jacobian.axes", "\"world\" or \"local\"")),
            }
            match j.get("rows").map(Json::as_str) {
                None => {}
                Some(Some("linear_first")) => jc.rows = JacobianRows::LinearFirst,
                Some(Some("angular_first")) => jc.rows = JacobianRows::AngularFirst,
                Some(_) => {
                    return Err(field(
                        "jacobian.rows",
                        "\"linear_first\" or \"angular_first\"",
                    ));
                }
            }
            c.jacobian = jc;
        }
        let mut computes = None;
        if let Some(q) = d.get("computes") {
            let names = strings(q).ok_or_else(|| field("computes", "a list of quantity names"))?;
            computes = Some(
                names
                    .iter()
                    .map(|n| Quantity::from_name(n))
                    .collect::<Option<Vec<_>>>()
                    .ok_or_else(|| {
                        field("computes", "names among tau, g, M, c, fd, pose, jacobian")
                    })?,
            );
        }
        self.conventions = c;
        self.computes = computes;
        if let Some(n) = name {
            self.name = n;
        }
        Ok(())
    }

    /// The last lines the program wrote to its standard error.
    pub fn stderr_tail(&self) -> String {
        self.stderr
            .lock()
            .map(|k| k.iter().cloned().collect::<Vec<_>>().join("\n"))
            .unwrap_or_default()
    }

    /// The error that ended the dialogue, if one did: the referee's report of a
    /// program that stopped answering says little, this says why.
    pub fn take_error(&mut self) -> Option<ExternalError> {
        self.broken.take()
    }

    /// Sends one request and reads its answer; an error other than the program's own
    /// for the request ends the dialogue.
    fn ask(&mut self, quantity: Quantity, fields: Json) -> Result<Option<Json>, ExternalError> {
        if let Some(e) = &self.broken {
            return Err(ExternalError::Ended {
                command: self.command.clone(),
                first: e.to_string(),
            });
        }
        match self.exchange(quantity, fields) {
            Err(e) if !matches!(e, ExternalError::Failed { .. }) => {
                let ended = ExternalError::Ended {
                    command: self.command.clone(),
                    first: e.to_string(),
                };
                self.broken = Some(e);
                Err(ended)
            }
            other => other,
        }
    }

    fn exchange(
        &mut self,
        quantity: Quantity,
        fields: Json,
    ) -> Result<Option<Json>, ExternalError> {
        if self
            .computes
            .as_ref()
            .is_some_and(|c| !c.contains(&quantity))
        {
            return Ok(None);
        }
        let id = self.next;
        self.next += 1;
        let mut request = json!({"id": id, "ask": quantity.name()});
        if let (Json::Object(r), Json::Object(f)) = (&mut request, fields) {
            r.extend(f);
        }
        self.send(&request)?;
        let reply = self.receive(&format!("request {id}"))?;
        let text = Json::Object(reply.clone()).to_string();
        // An id written as a float (`7.0`) is the same request.
        let answered = reply.get("id").and_then(|v| {
            v.as_u64().or_else(|| {
                v.as_f64()
                    .filter(|x| x.fract() == 0.0 && *x >= 0.0)
                    .map(|x| x as u64)
            })
        });
        match answered {
            Some(found) if found == id => {}
            Some(found) => {
                return Err(self.problem(
                    ProtocolProblem::OutOfOrder {
                        expected: id,
                        found,
                    },
                    &text,
                ));
            }
            None => {
                return Err(self.problem(
                    ProtocolProblem::Field {
                        field: "id",
                        expected: "the request's id",
                    },
                    &text,
                ));
            }
        }
        if let Some(message) = reply.get("error") {
            return Err(ExternalError::Failed {
                command: self.command.clone(),
                id,
                ask: quantity.name(),
                message: message
                    .as_str()
                    .map_or_else(|| message.to_string(), str::to_string),
            });
        }
        Ok(reply.get("value").filter(|v| !v.is_null()).cloned())
    }

    fn vector(&mut self, quantity: Quantity, fields: Json) -> Answer<Vec<f64>> {
        let v = self
            .ask(quantity, fields)?
            .ok_or(NotAnswered::NotComputed)?;
        numbers(&v).ok_or_else(|| self.shape(quantity, &v))
    }

    fn rows(&mut self, quantity: Quantity, fields: Json) -> Answer<Vec<Vec<f64>>> {
        let v = self
            .ask(quantity, fields)?
            .ok_or(NotAnswered::NotComputed)?;
        v.as_array()
            .and_then(|r| r.iter().map(numbers).collect::<Option<Vec<_>>>())
            .ok_or_else(|| self.shape(quantity, &v))
    }

    fn shape(&self, quantity: Quantity, v: &Json) -> NotAnswered {
        let expected = match quantity {
            Quantity::MassMatrix | Quantity::Pose | Quantity::Jacobian => {
                "a list of rows of numbers"
            }
            _ => "a list of numbers",
        };
        NotAnswered::Failed(Box::new(self.problem(
            ProtocolProblem::Field {
                field: "value",
                expected,
            },
            &v.to_string(),
        )))
    }
}

/// A number of an answer; `null` (and `NaN`, `Infinity` as Python's `json` writes
/// them, read as `null`) is not finite: the report's problem, not a protocol error.
fn numbers(v: &Json) -> Option<Vec<f64>> {
    v.as_array()?
        .iter()
        .map(|x| {
            if x.is_null() {
                Some(f64::NAN)
            } else {
                x.as_f64()
            }
        })
        .collect()
}

/// `text` with the bare tokens `NaN`, `Infinity` and `-Infinity` outside strings
/// replaced by `null` (Python's `json.dumps` writes them by default; JSON has no such
/// numbers).
fn non_finite_as_null(text: &str) -> std::borrow::Cow<'_, str> {
    if !(text.contains("NaN") || text.contains("Infinity")) {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    let (mut in_string, mut escaped) = (false, false);
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        if in_string {
            out.push(c);
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == '"' {
                in_string = false;
            }
            rest = &rest[c.len_utf8()..];
            continue;
        }
        if let Some(token) = ["-Infinity", "Infinity", "NaN"]
            .into_iter()
            .find(|t| rest.starts_with(t))
        {
            out.push_str("null");
            rest = &rest[token.len()..];
            continue;
        }
        if c == '"' {
            in_string = true;
        }
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    std::borrow::Cow::Owned(out)
}

impl Drop for External {
    fn drop(&mut self) {
        // Closing its input ends the protocol; a program that does not exit is
        // killed.
        drop(self.stdin.take());
        for _ in 0..50 {
            if matches!(self.child.try_wait(), Ok(Some(_))) {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl UserEngine for External {
    fn name(&self) -> String {
        self.name.clone()
    }
    fn conventions(&self) -> Conventions {
        self.conventions.clone()
    }
    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        self.vector(
            Quantity::InverseDynamics,
            json!({"q": q, "qd": qd, "qdd": qdd}),
        )
    }
    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        self.vector(Quantity::Gravity, json!({ "q": q }))
    }
    fn mass_matrix(&mut self, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        self.rows(Quantity::MassMatrix, json!({ "q": q }))
    }
    fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Answer<Vec<f64>> {
        self.vector(Quantity::Coriolis, json!({"q": q, "qd": qd}))
    }
    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        self.vector(
            Quantity::ForwardDynamics,
            json!({"q": q, "qd": qd, "tau": tau}),
        )
    }
    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        let rows = self.rows(Quantity::Pose, json!({"q": q, "link": link}))?;
        let mut x = [[0.0; 4]; 4];
        if rows.len() != 4 || rows.iter().any(|r| r.len() != 4) {
            return Err(self.shape(Quantity::Pose, &json!(rows)));
        }
        for (a, r) in x.iter_mut().zip(&rows) {
            a.copy_from_slice(r);
        }
        Ok(x)
    }
    fn jacobian(&mut self, link: &str, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        self.rows(Quantity::Jacobian, json!({"q": q, "link": link}))
    }
}
