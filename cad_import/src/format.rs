//! Which robot format a file is in: told by its root element (and, for TOML, its
//! name), never by the extension alone, so a `.xml` URDF or a `.urdf` that is really
//! MJCF is recognised for what it is.

use std::path::Path;

/// A robot description format, read or recognised.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// URDF, root `<robot>`.
    Urdf,
    /// URDF with xacro macros (a `.xacro` file, or a `<robot>` declaring the xacro namespace).
    Xacro,
    /// Simscape Multibody / SimMechanics XML, either generation.
    Simscape,
    /// The project's own `*.robot.toml`.
    RobotToml,
    /// A robot built into Lagrange (`builtin:NAME`), with its one-line description.
    Builtin(&'static str),
    /// A format Lagrange recognises but does not read.
    Unsupported(&'static str),
}

impl Format {
    /// The format's name in messages (`URDF`, `Simscape Multibody XML`).
    pub fn name(&self) -> &'static str {
        match self {
            Format::Urdf => "URDF",
            Format::Xacro => "URDF (xacro)",
            Format::Simscape => "Simscape Multibody XML",
            Format::RobotToml => "robot.toml",
            Format::Builtin(_) => "a built-in robot",
            Format::Unsupported(what) => what,
        }
    }
}

/// The formats Lagrange reads, as messages list them.
pub const READABLE: &str =
    "URDF (.urdf, .xacro), Simscape Multibody / SimMechanics XML (.xml) or a Lagrange .robot.toml";

/// Tells the format of `text`, read from `path`. `None` when it is none Lagrange knows.
pub fn detect(path: &Path, text: &str) -> Option<Format> {
    let name = path.file_name().map(|n| n.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if name.ends_with(".toml") {
        return Some(Format::RobotToml);
    }
    let (root, start_tag) = root_element(text)?;
    let format = match root {
        "robot" if name.ends_with(".xacro") || start_tag.contains("xmlns:xacro") => Format::Xacro,
        "robot" => Format::Urdf,
        "PhysicalModelingXMLFile" | "SimMechanicsImportXML" | "SimscapeMultibodyImportXML" => Format::Simscape,
        "mujoco" => Format::Unsupported("an MJCF (MuJoCo) model, root <mujoco>"),
        "sdf" => Format::Unsupported("an SDFormat (Gazebo) model, root <sdf>"),
        "COLLADA" => Format::Unsupported("a Collada mesh, root <COLLADA>, not a robot description"),
        "model" | "world" => Format::Unsupported("an SDFormat-like model, root <model>/<world>"),
        _ => return None,
    };
    Some(format)
}

/// The root element's name and its whole start tag: the first element after the
/// prolog (`<?…?>`, `<!--…-->`, `<!DOCTYPE …>` and whitespace); `None` when other text
/// comes first. A prefixed name keeps only its local part.
pub(crate) fn root_element(text: &str) -> Option<(&str, &str)> {
    let mut rest = text.strip_prefix('\u{feff}').unwrap_or(text);
    loop {
        // Only whitespace may stand between the prolog's parts: a text that merely
        // mentions `<robot>` is not a URDF.
        rest = rest.trim_start();
        if !rest.starts_with('<') {
            return None;
        }
        if let Some(after) = rest.strip_prefix("<!--") {
            rest = &after[after.find("-->")? + 3..];
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            // A document type declaration's internal subset `[…]` holds `>`s of its own.
            let end = match (rest.find('['), rest.find('>')) {
                (Some(open), Some(close)) if rest.starts_with("<!DOCTYPE") && open < close => rest.find("]>")? + 2,
                (_, close) => close? + 1,
            };
            rest = &rest[end..];
        } else {
            let tag_end = rest.find('>').unwrap_or(rest.len());
            let start_tag = &rest[..tag_end];
            let name_end = start_tag[1..]
                .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
                .map_or(start_tag.len(), |i| i + 1);
            let name = &start_tag[1..name_end];
            let local = name.rsplit(':').next().unwrap_or(name);
            return Some((local, start_tag));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_are_told_by_the_root_element() {
        let p = Path::new("x.xml");
        assert_eq!(detect(p, "<?xml version=\"1.0\"?>\n<!-- c -->\n<robot name=\"r\"/>"), Some(Format::Urdf));
        assert_eq!(detect(p, "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"r\">"), Some(Format::Xacro));
        assert_eq!(detect(Path::new("a.urdf.xacro"), "<robot name=\"r\">"), Some(Format::Xacro));
        assert_eq!(detect(p, "<PhysicalModelingXMLFile>"), Some(Format::Simscape));
        assert_eq!(detect(p, "<!DOCTYPE x>\n<SimscapeMultibodyImportXML version=\"2.0\">"), Some(Format::Simscape));
        assert_eq!(detect(p, "<SimMechanicsImportXML>"), Some(Format::Simscape));
        assert!(matches!(detect(Path::new("a.urdf"), "<mujoco model=\"m\">"), Some(Format::Unsupported(_))));
        assert!(matches!(detect(p, "<sdf version=\"1.7\">"), Some(Format::Unsupported(_))));
        assert_eq!(detect(Path::new("a.robot.toml"), "name = \"x\""), Some(Format::RobotToml));
        assert_eq!(detect(p, "<html>"), None);
        assert_eq!(detect(p, "no xml"), None);
        assert_eq!(detect(p, "<!-- unterminated"), None);
        assert_eq!(detect(Path::new("notes.md"), "A URDF starts with <robot name=\"r\">."), None);
        assert_eq!(detect(p, "\u{feff}<robot name=\"r\"/>"), Some(Format::Urdf));
        let subset = "<!DOCTYPE robot [\n  <!ENTITY a \"b\">\n]>\n<robot name=\"&a;\"/>";
        assert_eq!(detect(p, subset), Some(Format::Urdf));
    }
}
