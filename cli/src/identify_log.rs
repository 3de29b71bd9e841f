//! The measurement log `identify` reads: CSV with a header
//! `time,q:JOINT,…,tau:JOINT,…` and optional `qd:JOINT`, `qdd:JOINT` columns (other
//! columns, such as those of `simulate --csv`, are ignored). Without `qd:` and `qdd:`,
//! q is low-passed with zero phase and differentiated.

use std::path::{Path, PathBuf};

use lagrange::Model;
use lagrange::identification::{derivative, zero_phase_lowpass};
use nalgebra::DVector;

/// What is wrong with a log.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// The file cannot be read.
    #[error("{}: cannot read: {source}", file.display())]
    Read {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A malformed line.
    #[error("{}:{line}: {problem}", file.display())]
    Line {
        /// The file.
        file: PathBuf,
        /// 1-based line.
        line: usize,
        /// What is wrong and what was expected.
        problem: String,
    },
}

/// One logged sample, model joint order.
#[derive(Clone, Debug)]
pub struct Sample {
    /// \[s\]
    pub time: f64,
    /// [rad or m]
    pub q: DVector<f64>,
    /// [rad/s or m/s]
    pub qd: DVector<f64>,
    /// [rad/s² or m/s²]
    pub qdd: DVector<f64>,
    /// [N m or N] joint-side torque.
    pub tau: DVector<f64>,
}

/// A log read for `model`.
#[derive(Clone, Debug)]
pub struct Log {
    /// The samples used (all, or those away from the ends when q was differentiated).
    pub samples: Vec<Sample>,
    /// Whether q̇ and q̈ were computed from q (no `qd:`/`qdd:` columns).
    pub differentiated: bool,
}

const PREFIXES: [&str; 4] = ["q", "qd", "qdd", "tau"];

/// Reads the log at `path` for `model` (joints with one degree of freedom). Without
/// `qd:` and `qdd:` columns, q is low-passed at `cutoff` \[Hz\] forwards and backwards
/// and differentiated by central differences, and the samples within 2 / cutoff s of
/// either end are dropped.
pub fn read(model: &Model, path: &Path, cutoff: f64) -> Result<Log, LogError> {
    let text = std::fs::read_to_string(path).map_err(|source| LogError::Read { file: path.to_path_buf(), source })?;
    let error = |line: usize, problem: String| LogError::Line { file: path.to_path_buf(), line, problem };
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let expected = format!(
        "expected a header `time,q:JOINT,…,tau:JOINT,…` (optional `qd:`, `qdd:`) with JOINT each of {}",
        names.join(", ")
    );
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| error(1, format!("empty file; {expected}")))?;
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    if header.first() != Some(&"time") {
        return Err(error(1, format!("first column is `{}`; {expected}", header.first().unwrap_or(&""))));
    }
    // columns[prefix][joint] = column index.
    let mut columns = vec![vec![None; names.len()]; PREFIXES.len()];
    for (c, name) in header.iter().enumerate().skip(1) {
        let Some((prefix, joint)) = name.split_once(':') else { continue };
        let Some(p) = PREFIXES.iter().position(|x| *x == prefix) else { continue };
        let k = names.iter().position(|n| *n == joint).ok_or_else(|| {
            error(1, format!("column `{name}`: the model has no joint `{joint}`; its joints are {}", names.join(", ")))
        })?;
        if columns[p][k].replace(c).is_some() {
            return Err(error(1, format!("column `{name}` appears twice")));
        }
    }
    for p in [0, 3] {
        if let Some(k) = columns[p].iter().position(Option::is_none) {
            return Err(error(1, format!("no column `{}:{}`; {expected}", PREFIXES[p], names[k])));
        }
    }
    for p in [1, 2] {
        let present = columns[p].iter().filter(|c| c.is_some()).count();
        if present != 0 && present != names.len() {
            let k = columns[p].iter().position(Option::is_none).unwrap_or(0);
            return Err(error(
                1,
                format!(
                    "no column `{}:{}`: give `{}:` for every joint or for none",
                    PREFIXES[p], names[k], PREFIXES[p]
                ),
            ));
        }
    }
    let mut rows: Vec<(f64, Vec<f64>)> = Vec::new();
    for (index, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != header.len() {
            return Err(error(
                index + 1,
                format!("{} cells, expected {} (one per header column)", cells.len(), header.len()),
            ));
        }
        let numbers: Vec<f64> = cells
            .iter()
            .zip(&header)
            .map(|(cell, name)| {
                cell.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| error(index + 1, format!("column `{name}`: `{cell}` is not a finite number")))
            })
            .collect::<Result<_, _>>()?;
        if let Some((last, _)) = rows.last()
            && numbers[0] <= *last
        {
            return Err(error(index + 1, format!("time {} does not increase (previous {last})", numbers[0])));
        }
        rows.push((numbers[0], numbers));
    }
    let column = |p: usize, row: &[f64]| {
        DVector::from_iterator(names.len(), columns[p].iter().map(|c| c.map_or(0.0, |c| row[c])))
    };
    let mut samples: Vec<Sample> = rows
        .iter()
        .map(|(time, row)| Sample {
            time: *time,
            q: column(0, row),
            qd: column(1, row),
            qdd: column(2, row),
            tau: column(3, row),
        })
        .collect();
    let differentiated = columns[1][0].is_none() || columns[2][0].is_none();
    if differentiated {
        samples = differentiate(samples, cutoff).map_err(|problem| error(2, problem))?;
    }
    Ok(Log { samples, differentiated })
}

/// q̇ and q̈ from q (zero-phase low-pass at `cutoff`, central differences), the ends dropped.
fn differentiate(mut samples: Vec<Sample>, cutoff: f64) -> Result<Vec<Sample>, String> {
    let n = samples.len();
    if n < 3 {
        return Err(format!("{n} samples; differentiating q needs at least 3 (or give qd: and qdd: columns)"));
    }
    let dt = (samples[n - 1].time - samples[0].time) / (n - 1) as f64;
    if let Some(w) = samples.windows(2).find(|w| ((w[1].time - w[0].time) - dt).abs() > 1e-6 * dt) {
        return Err(format!(
            "the time step is not uniform (around t = {} s, mean {dt} s): differentiating q needs a uniform step, or give qd: and qdd: columns",
            w[0].time
        ));
    }
    for j in 0..samples[0].q.len() {
        let q: Vec<f64> = samples.iter().map(|s| s.q[j]).collect();
        let qd = derivative(&zero_phase_lowpass(&q, dt, cutoff), dt);
        let qdd = derivative(&qd, dt);
        for (s, sample) in samples.iter_mut().enumerate() {
            sample.qd[j] = qd[s];
            sample.qdd[j] = qdd[s];
        }
    }
    let edge = ((2.0 / cutoff / dt).ceil() as usize).min(n / 4);
    Ok(samples.drain(edge..n - edge).collect())
}
