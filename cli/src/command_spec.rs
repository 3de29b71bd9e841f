//! `--command` specifications: constant per-joint commands or a CSV time series.
//!
//! A CSV's `KIND:JOINT` columns are held between rows. Its `q:JOINT` and `qd:JOINT`
//! columns (the header `lagrange trajectory` writes) are a joint path instead,
//! interpolated between rows: with both, the target is the cubic Hermite curve
//! through the (q, q̇) samples and its derivative ([`Command::Position`] with velocity
//! feed-forward); `q:` alone, the piecewise-linear curve and its slope; `qd:` alone,
//! a piecewise-linear [`Command::Velocity`]. Before the first row and after the last
//! the end sample holds.

use std::path::{Path, PathBuf};

use lagrange::Model;
use lagrange::simulate::Command;

/// What is wrong with a `--command`.
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
    /// The text does not parse.
    #[error(
        "--command `{spec}`: {problem}; expected KIND:V1,V2,… (one value per joint, or one for all), JOINT=KIND:V, or a .csv file, with KIND one of torque, current, voltage, position, velocity"
    )]
    Syntax {
        /// The argument.
        spec: String,
        /// What is wrong.
        problem: String,
    },
    /// The CSV file is unreadable or malformed.
    #[error("{file}:{line}: {problem}")]
    Csv {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        problem: String,
    },
}

/// The commands of every joint over time: constants, then CSV columns on top.
#[derive(Clone, Debug)]
pub struct CommandSchedule {
    constant: Vec<Command>,
    /// Columns of time series, held between samples.
    series: Vec<Series>,
    /// Joint paths from `q:` / `qd:` columns, interpolated between samples.
    paths: Vec<TargetPath>,
}

/// The `q:JOINT` and `qd:JOINT` columns of one joint: a path to track.
#[derive(Clone, Debug)]
struct TargetPath {
    /// Velocity index of the joint.
    joint: usize,
    /// \[s\] sample times, increasing.
    time: Vec<f64>,
    /// [rad or m] positions, when a `q:` column is given.
    q: Option<Vec<f64>>,
    /// [rad/s or m/s] velocities, when a `qd:` column is given.
    qd: Option<Vec<f64>>,
}

impl TargetPath {
    /// The target at time `t` \[s\].
    fn at(&self, t: f64) -> Command {
        // Segment [i, i + 1] around t (the first or last one outside the samples) and
        // the fraction u of it; one sample is a segment of zero length.
        let last = self.time.len() - 1;
        let i = self.time.partition_point(|&time| time <= t).clamp(1, last.max(1)) - 1;
        let j = (i + 1).min(last);
        let h = self.time[j] - self.time[i];
        let u = if h > 0.0 { ((t - self.time[i]) / h).clamp(0.0, 1.0) } else { 1.0 };
        let lerp = |v: &[f64]| v[i] + (v[j] - v[i]) * u;
        match (&self.q, &self.qd) {
            (Some(q), Some(qd)) if h > 0.0 => {
                // Cubic Hermite through (q, q̇) at both ends, and its time derivative.
                let (p0, m0, p1, m1) = (q[i], qd[i] * h, q[j], qd[j] * h);
                let (u2, u3) = (u * u, u * u * u);
                let position = (2.0 * u3 - 3.0 * u2 + 1.0) * p0
                    + (u3 - 2.0 * u2 + u) * m0
                    + (3.0 * u2 - 2.0 * u3) * p1
                    + (u3 - u2) * m1;
                let velocity =
                    ((6.0 * u2 - 6.0 * u) * (p0 - p1) + (3.0 * u2 - 4.0 * u + 1.0) * m0 + (3.0 * u2 - 2.0 * u) * m1)
                        / h;
                Command::Position { q: position, qd: velocity }
            }
            (Some(q), Some(qd)) => Command::Position { q: q[j], qd: qd[j] },
            (Some(q), None) => {
                let inside = h > 0.0 && t > self.time[i] && t < self.time[j];
                Command::Position { q: lerp(q), qd: if inside { (q[j] - q[i]) / h } else { 0.0 } }
            }
            (None, Some(qd)) => Command::Velocity(lerp(qd)),
            (None, None) => Command::Torque(0.0),
        }
    }
}

/// A CSV header cell: a held command column, or part of a joint path.
enum Column {
    /// `KIND:JOINT`, held between rows.
    Held(Series),
    /// `q:JOINT` (`false`) or `qd:JOINT` (`true`) of joint (velocity index) `.0`.
    Path(usize, bool),
}

/// One column of a command CSV.
#[derive(Clone, Debug)]
struct Series {
    /// Velocity index of the joint.
    joint: usize,
    kind: Kind,
    /// (\[s\], value) samples, times increasing.
    samples: Vec<(f64, f64)>,
}

/// The velocity index of the joint called `name`, which must have one degree of freedom.
fn joint_dof(model: &Model, name: &str) -> Result<usize, String> {
    let k = model.joint_index(name.trim()).ok_or_else(|| format!("no joint `{}`", name.trim()))?;
    let joint = &model.joints()[k];
    if !joint.kind.is_scalar() {
        return Err(format!(
            "joint `{}` is a {} joint; commands drive joints with one degree of freedom",
            joint.name,
            joint.kind.name()
        ));
    }
    Ok(model.idx_v(k))
}

/// The kind of a command, before it has a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    /// [N m or N]
    Torque,
    /// \[A\]
    Current,
    /// \[V\]
    Voltage,
    /// [rad or m] target, tracked by the controller.
    Position,
    /// [rad/s or m/s] target.
    Velocity,
}

impl Kind {
    fn parse(text: &str) -> Option<Kind> {
        Some(match text.trim() {
            "torque" => Kind::Torque,
            "current" => Kind::Current,
            "voltage" => Kind::Voltage,
            "position" | "target" => Kind::Position,
            "velocity" => Kind::Velocity,
            _ => return None,
        })
    }

    fn with(self, value: f64) -> Command {
        match self {
            Kind::Torque => Command::Torque(value),
            Kind::Current => Command::Current(value),
            Kind::Voltage => Command::Voltage(value),
            Kind::Position => Command::Position { q: value, qd: 0.0 },
            Kind::Velocity => Command::Velocity(value),
        }
    }
}

impl CommandSchedule {
    /// Parses every `--command` in order (later ones override earlier ones).
    pub fn parse(model: &Model, specs: &[String]) -> Result<Self, CommandError> {
        let mut schedule =
            CommandSchedule { constant: vec![Command::Torque(0.0); model.nv()], series: Vec::new(), paths: Vec::new() };
        for spec in specs {
            if spec.ends_with(".csv") {
                schedule.read_csv(model, Path::new(spec))?;
            } else {
                schedule.parse_constant(model, spec)?;
            }
        }
        Ok(schedule)
    }

    fn parse_constant(&mut self, model: &Model, spec: &str) -> Result<(), CommandError> {
        let error = |problem: String| CommandError::Syntax { spec: spec.to_string(), problem };
        let (joint, rest) = match spec.split_once('=') {
            Some((joint, rest)) => (Some(joint_dof(model, joint).map_err(error)?), rest),
            None => (None, spec),
        };
        let (kind, values) = rest.split_once(':').ok_or_else(|| error("no `:` after the kind".into()))?;
        let kind = Kind::parse(kind).ok_or_else(|| error(format!("unknown kind `{kind}`")))?;
        let values: Vec<f64> = values
            .split(',')
            .map(|v| v.trim().parse::<f64>().map_err(|_| error(format!("`{v}` is not a number"))))
            .collect::<Result<_, _>>()?;
        // "Every joint": those with one degree of freedom (a floating base is not driven).
        let dofs: Vec<usize> = (0..model.nv()).filter(|&k| model.scalar_q_index(k).is_some()).collect();
        match (joint, values.len()) {
            (Some(k), 1) => self.constant[k] = kind.with(values[0]),
            (Some(_), n) => return Err(error(format!("{n} values for one joint"))),
            (None, 1) => dofs.iter().for_each(|&k| self.constant[k] = kind.with(values[0])),
            (None, n) if n == dofs.len() => {
                for (&k, v) in dofs.iter().zip(values) {
                    self.constant[k] = kind.with(v);
                }
            }
            (None, n) => return Err(error(format!("{n} values for {} joints", dofs.len()))),
        }
        Ok(())
    }

    /// A CSV with a header `time,KIND:JOINT,…` (and `q:JOINT`, `qd:JOINT`) and one row
    /// per sample [s, SI]; each `KIND` value holds until the next row's time, the
    /// `q:` / `qd:` columns are interpolated (see the module's documentation).
    fn read_csv(&mut self, model: &Model, path: &Path) -> Result<(), CommandError> {
        let error = |line: usize, problem: String| CommandError::Csv { file: path.to_path_buf(), line, problem };
        let text = std::fs::read_to_string(path).map_err(|e| error(0, format!("cannot read: {e}")))?;
        let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
        let (_, header) =
            lines.next().ok_or_else(|| error(1, "empty file; expected a header `time,KIND:JOINT,…`".into()))?;
        let mut columns = Vec::new();
        for (c, name) in header.split(',').enumerate() {
            if c == 0 {
                if name.trim() != "time" {
                    return Err(error(1, format!("first column is `{name}`, expected `time`")));
                }
                continue;
            }
            let (kind, joint) = name.split_once(':').ok_or_else(|| {
                error(1, format!("column `{name}`: expected KIND:JOINT (e.g. voltage:joint1), q:JOINT or qd:JOINT"))
            })?;
            let k = joint_dof(model, joint).map_err(|problem| error(1, format!("column `{name}`: {problem}")))?;
            columns.push(match kind.trim() {
                "q" => Column::Path(k, false),
                "qd" => Column::Path(k, true),
                _ => {
                    let kind =
                        Kind::parse(kind).ok_or_else(|| error(1, format!("column `{name}`: unknown kind `{kind}`")))?;
                    Column::Held(Series { joint: k, kind, samples: Vec::new() })
                }
            });
        }
        let mut rows: Vec<Vec<f64>> = Vec::new();
        for (index, line) in lines {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != columns.len() + 1 {
                return Err(error(index + 1, format!("{} cells, expected {}", cells.len(), columns.len() + 1)));
            }
            let numbers: Vec<f64> = cells
                .iter()
                .map(|c| c.trim().parse::<f64>().map_err(|_| error(index + 1, format!("`{c}` is not a number"))))
                .collect::<Result<_, _>>()?;
            if rows.last().is_some_and(|last| numbers[0] <= last[0]) {
                return Err(error(index + 1, format!("time {} does not increase", numbers[0])));
            }
            rows.push(numbers);
        }
        let time: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        for (c, column) in columns.into_iter().enumerate() {
            let values: Vec<f64> = rows.iter().map(|r| r[c + 1]).collect();
            match column {
                Column::Held(mut series) => {
                    series.samples = time.iter().copied().zip(values).collect();
                    self.series.push(series);
                }
                Column::Path(joint, derivative) if !time.is_empty() => {
                    let path = match self.paths.iter().position(|p| p.joint == joint) {
                        Some(i) => &mut self.paths[i],
                        None => {
                            self.paths.push(TargetPath { joint, time: time.clone(), q: None, qd: None });
                            self.paths.last_mut().expect("just pushed")
                        }
                    };
                    *(if derivative { &mut path.qd } else { &mut path.q }) = Some(values);
                }
                Column::Path(..) => {}
            }
        }
        Ok(())
    }

    /// The commands in force at time `t` \[s\].
    pub fn at(&self, t: f64, out: &mut [Command]) {
        out.copy_from_slice(&self.constant);
        for s in &self.series {
            // Zero-order hold: the last sample at or before t (none yet: the constant).
            let held = s.samples.partition_point(|(time, _)| *time <= t + 1e-12);
            if held > 0 {
                out[s.joint] = s.kind.with(s.samples[held - 1].1);
            }
        }
        for path in &self.paths {
            out[path.joint] = path.at(t);
        }
    }
}
