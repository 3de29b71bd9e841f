//! Reading XML elements with located errors and warnings: the helpers under the
//! raw URDF layer.

use std::path::Path;

use nalgebra::Vector3;
use roxmltree::{Document, Node};

use crate::xacro::Origins;
use crate::{ImportError, Location, Warning, WarningKind};

/// Where an element is, and how messages name it.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Site {
    /// Start of the element (or of one of its attributes).
    pub(crate) location: Location,
    /// The element, as messages name it (see [`label`]).
    pub(crate) element: String,
}

impl Site {
    /// A warning about this element.
    pub(crate) fn warning(&self, kind: WarningKind, message: impl Into<String>) -> Warning {
        Warning { location: Some(self.location.clone()), element: self.element.clone(), message: message.into(), kind }
    }
}

/// Reads values from the elements of one document, turning every problem into an
/// [`ImportError`] or a [`Warning`] that says where it is.
pub(crate) struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    file: &'a Path,
    /// For a xacro expansion: where each element and attribute came from.
    origins: Option<&'a Origins>,
    /// Warnings found so far, in document order.
    pub(crate) warnings: Vec<Warning>,
}

impl<'a, 'input> Reader<'a, 'input> {
    /// A reader of `doc`, which was read from `file`.
    pub(crate) fn new(doc: &'a Document<'input>, file: &'a Path) -> Self {
        Self::with_origins(doc, file, None)
    }

    /// A reader of `doc`, the expansion of xacro file `file` if `origins` says
    /// where its elements and attributes came from.
    pub(crate) fn with_origins(doc: &'a Document<'input>, file: &'a Path, origins: Option<&'a Origins>) -> Self {
        Self { doc, file, origins, warnings: Vec::new() }
    }

    /// The line and column of byte `pos` of the text (in the xacro file it came
    /// from, for an expansion).
    fn location_at(&self, pos: usize) -> Location {
        if let Some(location) = self.origins.and_then(|o| o.at(pos)) {
            return location.clone();
        }
        let p = self.doc.text_pos_at(pos);
        Location { file: self.file.to_path_buf(), line: p.row, column: p.col }
    }

    /// Where `node` starts, and its label.
    pub(crate) fn site(&self, node: Node) -> Site {
        Site { location: self.location_at(node.range().start), element: label(node) }
    }

    /// Where attribute `name` of `node` starts (the element's start if it is absent).
    fn attribute_location(&self, node: Node, name: &str) -> Location {
        let pos = node.attribute_node(name).map_or(node.range().start, |a| a.range().start);
        self.location_at(pos)
    }

    /// Records a warning about `node`.
    pub(crate) fn warn(&mut self, node: Node, kind: WarningKind, message: impl Into<String>) {
        let warning = self.site(node).warning(kind, message);
        self.warnings.push(warning);
    }

    /// Warns about every attribute of `node` not in `attributes`, every child element
    /// not in `children` (read once) or `repeatable` (read as a list), and every
    /// child of `children` given twice.
    pub(crate) fn expect_only(&mut self, node: Node, attributes: &[&str], children: &[&str], repeatable: &[&str]) {
        for attribute in node.attributes() {
            if attribute.namespace().is_some() || !attributes.contains(&attribute.name()) {
                let warning = Warning {
                    location: Some(self.location_at(attribute.range().start)),
                    element: label(node),
                    message: format!("unknown attribute `{}` ignored", attribute.name()),
                    kind: WarningKind::UnknownAttribute,
                };
                self.warnings.push(warning);
            }
        }
        let mut seen: Vec<&str> = Vec::new();
        for child in node.children().filter(Node::is_element) {
            let name = child.tag_name().name();
            let known = child.tag_name().namespace().is_none();
            if known && children.contains(&name) {
                if seen.contains(&name) {
                    self.warn(
                        child,
                        WarningKind::RepeatedElement,
                        format!("<{name}> given again; only the first is read"),
                    );
                }
                seen.push(name);
            } else if !(known && repeatable.contains(&name)) {
                let xacro = child.tag_name().namespace().is_some_and(|uri| uri.contains("xacro"));
                let hint = if xacro { " (xacro is not expanded; run xacro first)" } else { "" };
                let message = format!("unknown element <{}> ignored{hint}", tag(child));
                self.warn(child, WarningKind::UnknownElement, message);
            }
        }
    }

    /// The value of attribute `name`, which must be present.
    pub(crate) fn required_attribute(&self, node: Node<'a, 'input>, name: &str) -> Result<&'a str, ImportError> {
        node.attribute(name).ok_or_else(|| ImportError::MissingAttribute {
            location: self.location_at(node.range().start),
            element: label(node),
            attribute: name.to_string(),
        })
    }

    /// The child element `tag`, which must be present.
    pub(crate) fn required_child(&self, node: Node<'a, 'input>, tag: &str) -> Result<Node<'a, 'input>, ImportError> {
        child(node, tag).ok_or_else(|| ImportError::MissingElement {
            location: self.location_at(node.range().start),
            element: label(node),
            child: tag.to_string(),
        })
    }

    /// Attribute `name` as a finite number, if present.
    pub(crate) fn number(&self, node: Node, name: &str) -> Result<Option<f64>, ImportError> {
        match node.attribute(name) {
            None => Ok(None),
            Some(text) => parse_number(text).map(Some).ok_or_else(|| self.bad_number(node, Some(name), text)),
        }
    }

    /// Attribute `name` as a finite number, which must be present.
    pub(crate) fn required_number(&self, node: Node<'a, 'input>, name: &str) -> Result<f64, ImportError> {
        let text = self.required_attribute(node, name)?;
        parse_number(text).ok_or_else(|| self.bad_number(node, Some(name), text))
    }

    /// The element's text as a finite number.
    pub(crate) fn text_number(&self, node: Node) -> Result<f64, ImportError> {
        let text = node.text().unwrap_or("");
        parse_number(text).ok_or_else(|| self.bad_number(node, None, text))
    }

    /// Attribute `name` as `N` finite numbers separated by white space, if present.
    pub(crate) fn numbers<const N: usize>(&self, node: Node, name: &str) -> Result<Option<[f64; N]>, ImportError> {
        node.attribute(name).map(|text| self.parse_numbers(node, name, text)).transpose()
    }

    /// Attribute `name` as `N` finite numbers separated by white space, which must be present.
    pub(crate) fn required_numbers<const N: usize>(
        &self,
        node: Node<'a, 'input>,
        name: &str,
    ) -> Result<[f64; N], ImportError> {
        let text = self.required_attribute(node, name)?;
        self.parse_numbers(node, name, text)
    }

    fn parse_numbers<const N: usize>(&self, node: Node, name: &str, text: &str) -> Result<[f64; N], ImportError> {
        let words: Vec<&str> = text.split_whitespace().collect();
        if words.len() != N {
            return Err(ImportError::WrongCount {
                location: self.attribute_location(node, name),
                element: label(node),
                attribute: name.to_string(),
                text: text.to_string(),
                found: words.len(),
                expected: N,
            });
        }
        let mut values = [0.0; N];
        for (value, word) in values.iter_mut().zip(&words) {
            *value = parse_number(word).ok_or_else(|| self.bad_number(node, Some(name), text))?;
        }
        Ok(values)
    }

    /// Attribute `name` as a finite number ≥ 0 \[`unit`\], if present; a negative one
    /// is an [`ImportError::OutOfRange`].
    pub(crate) fn non_negative_number(
        &self,
        node: Node,
        name: &'static str,
        unit: &str,
    ) -> Result<Option<f64>, ImportError> {
        match self.number(node, name)? {
            Some(value) if value < 0.0 => {
                Err(self.out_of_range(node, name, value.to_string(), &format!("a value ≥ 0 {unit}")))
            }
            value => Ok(value),
        }
    }

    /// The error for attribute `name` of `node`, whose `value` is not what `expected` says.
    pub(crate) fn out_of_range(&self, node: Node, name: &'static str, value: String, expected: &str) -> ImportError {
        ImportError::OutOfRange {
            location: self.attribute_location(node, name),
            element: label(node),
            attribute: name,
            value,
            expected: expected.to_string(),
        }
    }

    /// Attribute `name` as three numbers, `default` if absent.
    pub(crate) fn vector3(&self, node: Node, name: &str, default: Vector3<f64>) -> Result<Vector3<f64>, ImportError> {
        Ok(self.numbers::<3>(node, name)?.map_or(default, Vector3::from))
    }

    fn bad_number(&self, node: Node, attribute: Option<&str>, text: &str) -> ImportError {
        let location = match attribute {
            Some(name) => self.attribute_location(node, name),
            None => self.location_at(node.range().start),
        };
        ImportError::BadNumber {
            location,
            element: label(node),
            attribute: attribute.map(str::to_string),
            text: text.to_string(),
        }
    }
}

/// The first child element of `node` called `tag` (without a namespace).
pub(crate) fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    children(node, tag).next()
}

/// The child elements of `node` called `tag` (without a namespace), in document order.
pub(crate) fn children<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> impl Iterator<Item = Node<'a, 'input>> {
    node.children().filter(move |c| c.is_element() && c.tag_name().namespace().is_none() && c.tag_name().name() == tag)
}

/// How messages name an element: `<joint name="elbow">` for a named element,
/// `<limit> in <joint name="elbow">` for an unnamed one inside a named one.
pub(crate) fn label(node: Node) -> String {
    let own = match node.attribute("name") {
        Some(name) => return format!("<{} name=\"{name}\">", tag(node)),
        None => format!("<{}>", tag(node)),
    };
    // The nearest named ancestor below the root element.
    let owner = node
        .ancestors()
        .skip(1)
        .filter(|a| a.is_element() && a.parent_element().is_some())
        .find(|a| a.has_attribute("name"));
    match owner {
        Some(owner) => format!("{own} in {}", label(owner)),
        None => own,
    }
}

/// The element's tag with its namespace prefix, as written (`xacro:include`).
pub(crate) fn tag(node: Node) -> String {
    let name = node.tag_name();
    match name.namespace().and_then(|uri| node.lookup_prefix(uri)) {
        Some(prefix) if !prefix.is_empty() => format!("{prefix}:{}", name.name()),
        _ => name.name().to_string(),
    }
}

/// A finite number, surrounding white space allowed.
fn parse_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}
