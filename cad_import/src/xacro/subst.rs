//! Substitution in attribute values and text: `${expression}`, `$(find pkg)`,
//! `$(arg name)`, `$(dirname)`, and the escapes `$${` and `$$(`.
//!
//! A value that is exactly one `${…}` keeps the expression's type (a property
//! defined as `${2*pi}` is a number); otherwise the pieces are joined as text.

use std::path::{Path, PathBuf};

use super::expr::{self, Names};
use super::site::{Place, Span};
use super::value::Value;
use crate::model_folder::folder_of;
use crate::package::{find_package, guess_package};
use crate::{ImportError, Warning, WarningKind};

/// What substitution needs besides property names.
pub(crate) trait Substitutions: Names {
    /// The value of xacro arg `name`, if it has one.
    fn arg(&self, name: &str) -> Option<String>;
    /// The args that have a value, for the message when one has not.
    fn args(&self) -> Vec<String>;
    /// Folders searched first for `$(find NAME)`.
    fn package_paths(&self) -> &[PathBuf];
    /// Records a warning.
    fn warn(&mut self, warning: Warning);
    /// Checks the length of a value being built (against the output limit).
    fn check_length(&self, place: &Place, length: usize) -> Result<(), ImportError>;
}

/// The value of the place's whole text.
pub(crate) fn evaluate(place: &Place, env: &mut dyn Substitutions) -> Result<Value, ImportError> {
    evaluate_range(place, 0, place.value.len(), env)
}

/// The value of the place's text as a string.
pub(crate) fn text(place: &Place, env: &mut dyn Substitutions) -> Result<String, ImportError> {
    if !place.value.contains('$') {
        return Ok(place.value.to_string());
    }
    Ok(evaluate(place, env)?.to_string())
}

/// A piece of a substituted text.
enum Piece {
    Value(Value),
    /// `$(find NAME)` whose package was not found: guessed from the text after it.
    Find {
        package: String,
        offset: usize,
    },
}

/// The value of bytes `start..end` of the place's text.
fn evaluate_range(place: &Place, start: usize, end: usize, env: &mut dyn Substitutions) -> Result<Value, ImportError> {
    let text = place.value.get(start..end).unwrap_or_default();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut literal = String::new();
    let mut i = 0;
    while let Some(dollar) = text.get(i..).and_then(|r| r.find('$')) {
        let at = i + dollar;
        literal.push_str(text.get(i..at).unwrap_or_default());
        let rest = text.get(at..).unwrap_or_default();
        if rest.starts_with("$${") || rest.starts_with("$$(") {
            literal.push_str(rest.get(1..3).unwrap_or_default());
            i = at + 3;
            continue;
        }
        let close = match rest.as_bytes().get(1) {
            Some(b'{') => '}',
            Some(b'(') => ')',
            _ => {
                literal.push('$');
                i = at + 1;
                continue;
            }
        };
        let Some(length) = rest.find(close) else {
            let open = if close == '}' { "${" } else { "$(" };
            return Err(place.problem(start + at, format!("`{open}` is not closed"), format!("`{close}`")));
        };
        if !literal.is_empty() {
            pieces.push(Piece::Value(Value::Str(std::mem::take(&mut literal))));
        }
        let inner = (start + at + 2, start + at + length);
        pieces.push(if close == '}' {
            Piece::Value(expression(place, inner, env)?)
        } else {
            extension(place, inner, env)?
        });
        i = at + length + 1;
    }
    literal.push_str(text.get(i..).unwrap_or_default());
    if !literal.is_empty() || pieces.is_empty() {
        pieces.push(Piece::Value(Value::Str(literal)));
    }
    join(place, pieces, env)
}

/// `${…}` at bytes `inner` of the place's text; `$(…)` inside it is substituted first.
fn expression(place: &Place, (from, to): (usize, usize), env: &mut dyn Substitutions) -> Result<Value, ImportError> {
    let source = place.value.get(from..to).unwrap_or_default();
    if !source.contains("$(") {
        return expr::evaluate(source, from, place, env);
    }
    let substituted = evaluate_range(place, from, to, env)?.to_string();
    let span = Span { start: place.location(from), exact: false };
    let inner = Place { value: &substituted, span: &span, element: place.element };
    expr::evaluate(&substituted, 0, &inner, env)
}

/// `$(command …)` at bytes `inner` of the place's text (its arguments substituted first).
fn extension(place: &Place, (from, to): (usize, usize), env: &mut dyn Substitutions) -> Result<Piece, ImportError> {
    let words = evaluate_range(place, from, to, env)?.to_string();
    let mut words = words.split_whitespace();
    let command = words.next().unwrap_or_default();
    let argument = words.next();
    let at = from.saturating_sub(2);
    match (command, argument, words.next()) {
        ("arg", Some(name), None) => match env.arg(name) {
            Some(value) => Ok(Piece::Value(Value::Str(value))),
            None => Err(place.unresolved(
                at,
                "xacro arg",
                name,
                env.args(),
                "an <xacro:arg name=… default=…> or an arg given by the caller (UrdfOptions::xacro_args)",
            )),
        },
        ("find", Some(package), None) => {
            let dir = folder_of(&place.span.start.file);
            match find_package(package, &dir, env.package_paths()) {
                Some(folder) => Ok(Piece::Value(Value::Str(folder.display().to_string()))),
                None => Ok(Piece::Find { package: package.to_string(), offset: at }),
            }
        }
        ("dirname", None, None) => {
            Ok(Piece::Value(Value::Str(folder_of(&place.span.start.file).display().to_string())))
        }
        _ => Err(place.unsupported(at, format!("`$({command} …)`"))),
    }
}

/// The pieces as one value: a single piece as it is, else joined as text, each
/// unfound `$(find …)` guessed from the path after it.
fn join(place: &Place, mut pieces: Vec<Piece>, env: &mut dyn Substitutions) -> Result<Value, ImportError> {
    if let [Piece::Value(_)] = pieces.as_slice()
        && let Some(Piece::Value(value)) = pieces.pop()
    {
        return Ok(value);
    }
    let texts: Vec<Option<String>> = pieces
        .iter()
        .map(|p| match p {
            Piece::Value(v) => Some(v.to_string()),
            Piece::Find { .. } => None,
        })
        .collect();
    let mut out = String::new();
    for (k, piece) in pieces.iter().enumerate() {
        match (piece, texts.get(k)) {
            (_, Some(Some(text))) => out.push_str(text),
            (Piece::Find { package, offset }, _) => {
                let after: String = texts.iter().skip(k + 1).map(|t| t.as_deref().unwrap_or(" ")).collect();
                out.push_str(&guess(place, package, *offset, &after, env)?);
            }
            _ => {}
        }
        env.check_length(place, out.len())?;
    }
    Ok(Value::Str(out))
}

/// The folder of `package`, which was not found: the first of the xacro file's
/// folder and its ancestors under which the path `after` it (up to white space)
/// exists, with a warning; an error if there is none.
fn guess(
    place: &Place,
    package: &str,
    offset: usize,
    after: &str,
    env: &mut dyn Substitutions,
) -> Result<String, ImportError> {
    let rest = after.split_whitespace().next().filter(|_| !after.starts_with(char::is_whitespace)).unwrap_or_default();
    let rest = rest.trim_start_matches('/');
    let dir = folder_of(&place.span.start.file);
    let found = (!rest.is_empty()).then(|| guess_package(&dir, rest)).flatten();
    let Some(folder) = found else {
        return Err(ImportError::Unresolved {
            location: place.location(offset),
            element: place.element.to_string(),
            kind: "package",
            name: package.to_string(),
            expected: format!(
                "a folder of the package paths (UrdfOptions::package_paths) that is `{package}` (by name or package.xml) or holds it; the xacro file's folder and its ancestors are searched too"
            ),
        });
    };
    let message =
        format!("`$(find {package})`: package `{package}` not found; using {}, where {rest} is", display(&folder));
    env.warn(Warning {
        location: Some(place.location(offset)),
        element: place.element.to_string(),
        message,
        kind: WarningKind::GuessedPackage,
    });
    Ok(display(&folder))
}

fn display(path: &Path) -> String {
    path.display().to_string()
}
