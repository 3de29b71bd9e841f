//! The expander: walks a xacro tree in document order (xacro's "in-order"
//! processing), carrying out each directive where it stands and substituting in
//! every other element's attributes and text.

use std::collections::HashMap;
use std::path::PathBuf;
use std::rc::Rc;

use super::expr::Names;
use super::include;
use super::macros::{self, Param};
use super::scope::{Property, Scopes};
use super::site::{Place, unresolved, unsupported};
use super::subst::{self, Substitutions};
use super::tree::{Attribute, Element, Node};
use super::value::Value;
use super::{
    MAX_EVALUATION_DEPTH, MAX_EXPANDED_NODES, MAX_INCLUDE_DEPTH, MAX_MACRO_DEPTH, MAX_NESTING, MAX_OUTPUT_BYTES,
    XacroOptions,
};
use crate::{ImportError, Location, Warning};

/// The state of one expansion.
pub(crate) struct Expander<'o> {
    options: &'o XacroOptions,
    scopes: Scopes,
    /// While a property of an outer scope is evaluated: how many scopes it sees.
    visible: Option<usize>,
    /// The xacro args: the caller's, then the defaults of `<xacro:arg>`.
    args: HashMap<String, String>,
    /// The files being expanded (canonical paths), the main file first.
    files: Vec<PathBuf>,
    /// The properties being evaluated, outermost first.
    evaluating: Vec<String>,
    macro_depth: usize,
    nesting: usize,
    /// \[bytes\] of output so far.
    output: usize,
    /// Nodes expanded so far.
    expanded: usize,
    /// Warnings found so far.
    pub(crate) warnings: Vec<Warning>,
    /// Namespaces declared on the roots of included files, for the output's root.
    namespaces: Vec<(String, String)>,
}

impl<'o> Expander<'o> {
    /// An expander of the file `main` (a canonical path if it exists).
    pub(crate) fn new(options: &'o XacroOptions, main: PathBuf) -> Self {
        Self {
            options,
            scopes: Scopes::new(),
            visible: None,
            args: options.args.iter().cloned().collect(),
            files: vec![main],
            evaluating: Vec::new(),
            macro_depth: 0,
            nesting: 0,
            output: 0,
            expanded: 0,
            warnings: Vec::new(),
            namespaces: Vec::new(),
        }
    }

    /// The expanded root element, declaring the namespaces the included files' roots declared.
    pub(crate) fn root(&mut self, root: &Element) -> Result<Element, ImportError> {
        let mut out = self.element(root)?;
        for (prefix, uri) in std::mem::take(&mut self.namespaces) {
            if !out.namespaces.iter().any(|(p, _)| *p == prefix) {
                out.namespaces.push((prefix, uri));
            }
        }
        Ok(out)
    }

    /// Expands `nodes`, children of the element labelled `parent`, into `out`.
    fn nodes(&mut self, nodes: &[Node], parent: &str, out: &mut Vec<Node>) -> Result<(), ImportError> {
        for node in nodes {
            self.expanded += 1;
            if self.expanded > MAX_EXPANDED_NODES {
                let location = match node {
                    Node::Element(e) => e.location.clone(),
                    Node::Text(_, span) => span.start.clone(),
                    _ => self.main_location(),
                };
                return Err(limit(
                    location,
                    parent,
                    format!("more than {MAX_EXPANDED_NODES} nodes are expanded"),
                    "MAX_EXPANDED_NODES",
                    MAX_EXPANDED_NODES,
                ));
            }
            match node {
                Node::Element(e) if e.xacro.is_some() => self.directive(e, parent, out)?,
                Node::Element(e) => {
                    let expanded = self.element(e)?;
                    out.push(Node::Element(expanded));
                }
                Node::Text(text, span) => {
                    let place = Place { value: text, span, element: parent };
                    let text = subst::text(&place, self)?;
                    self.charge(text.len(), &span.start, parent)?;
                    out.push(Node::Text(text, span.clone()));
                }
                Node::Comment(text) => {
                    self.charge(text.len() + 7, &self.main_location(), parent)?;
                    out.push(node.clone());
                }
                Node::Instruction { .. } => out.push(node.clone()),
            }
        }
        Ok(())
    }

    /// A non-xacro element with its attributes and content expanded.
    fn element(&mut self, e: &Element) -> Result<Element, ImportError> {
        let label = e.label();
        self.enter(&e.location, &label)?;
        let mut attributes = Vec::with_capacity(e.attributes.len());
        let mut size = 2 * e.name.len() + 5;
        for a in &e.attributes {
            if a.xacro {
                return Err(unsupported(a.location.clone(), &label, format!("the xacro attribute `{}`", a.name)));
            }
            let value = subst::text(&Place { value: &a.value, span: &a.span, element: &label }, self)?;
            size += a.name.len() + value.len() + 4;
            attributes.push(Attribute { value, ..a.clone() });
        }
        self.charge(size, &e.location, &label)?;
        let mut children = Vec::new();
        self.nodes(&e.children, &label, &mut children)?;
        self.nesting -= 1;
        Ok(Element {
            name: e.name.clone(),
            xacro: None,
            namespaces: e.namespaces.clone(),
            attributes,
            children,
            location: e.location.clone(),
        })
    }

    /// Carries out the xacro element `e`.
    fn directive(&mut self, e: &Element, parent: &str, out: &mut Vec<Node>) -> Result<(), ImportError> {
        match e.xacro.as_deref().unwrap_or_default() {
            "property" => self.property(e),
            "arg" => self.arg(e),
            "macro" => {
                let definition = macros::define(e)?;
                self.scopes.define_macro(definition);
                Ok(())
            }
            "include" => self.include(e, out),
            "if" => self.conditional(e, true, out),
            "unless" => self.conditional(e, false, out),
            "insert_block" => self.insert_block(e, out),
            kind @ ("element" | "attribute" | "call" | "eval" | "load_yaml") => {
                Err(unsupported(e.location.clone(), parent, format!("<xacro:{kind}>")))
            }
            name => self.call(e, name, out),
        }
    }

    /// `<xacro:property name value|default [scope] [lazy_eval]>` or a block property.
    fn property(&mut self, e: &Element) -> Result<(), ImportError> {
        e.only_attributes(&["name", "value", "default", "scope", "lazy_eval"])?;
        let label = e.label();
        let name_attribute = e.required("name")?;
        let name = name_attribute.value.as_str();
        if !macros::is_identifier(name) {
            let place = Place { value: name, span: &name_attribute.span, element: &label };
            return Err(place.problem(
                0,
                format!("`{name}` is not a property name"),
                "a name of letters, digits and `_`",
            ));
        }
        let innermost = self.scopes.len() - 1;
        let frame = match e.attribute_node("scope") {
            None => innermost,
            Some(a) if a.value == "parent" => innermost.saturating_sub(1),
            Some(a) if a.value == "global" => 0,
            Some(a) => {
                let place = Place { value: &a.value, span: &a.span, element: &label };
                return Err(place.problem(0, format!("scope `{}`", a.value), "scope=\"parent\" or scope=\"global\""));
            }
        };
        let text = match (e.attribute_node("value"), e.attribute_node("default")) {
            (Some(value), _) => value,
            (None, Some(_)) if self.scopes.find(name, self.scopes.len()).is_some() => return Ok(()),
            (None, Some(default)) => default,
            (None, None) => {
                let block = Property::Block { nodes: Rc::new(e.children.clone()), expanded: false };
                self.scopes.set(frame, name, block);
                return Ok(());
            }
        };
        let eager = frame != innermost || matches!(e.attribute("lazy_eval"), Some("false" | "False" | "0"));
        let property = if eager {
            let place = Place { value: &text.value, span: &text.span, element: &label };
            Property::Value(subst::evaluate(&place, self)?.literal())
        } else {
            Property::Lazy { text: text.value.clone(), span: text.span.clone(), element: label }
        };
        self.scopes.set(frame, name, property);
        Ok(())
    }

    /// `<xacro:arg name [default]>`: the default, unless the caller gave the arg.
    fn arg(&mut self, e: &Element) -> Result<(), ImportError> {
        e.only_attributes(&["name", "default", "doc"])?;
        let name = e.required("name")?.value.clone();
        if self.args.contains_key(&name) {
            return Ok(());
        }
        if let Some(default) = e.attribute_node("default") {
            let label = e.label();
            let value = subst::text(&Place { value: &default.value, span: &default.span, element: &label }, self)?;
            self.args.insert(name, value);
        }
        Ok(())
    }

    /// `<xacro:include filename>`: the included file's root content, expanded here.
    fn include(&mut self, e: &Element, out: &mut Vec<Node>) -> Result<(), ImportError> {
        e.only_attributes(&["filename"])?;
        let attribute = e.required("filename")?;
        let label = format!("<{} filename=\"{}\">", e.name, attribute.value);
        let place = Place { value: &attribute.value, span: &attribute.span, element: &label };
        let filename = subst::text(&place, self)?;
        if filename.contains(['*', '?', '[']) {
            return Err(place.unsupported(0, format!("a glob pattern in the include filename `{filename}`")));
        }
        let path = include::locate(&filename, &e.location.file, &place)?;
        let main = self.files.first().cloned().unwrap_or_default();
        if !self.options.allow_outside_paths
            && !crate::model_folder::inside_model(&path, &main, &self.options.package_paths)
        {
            return Err(place.problem(
                0,
                format!("the include file {} lies outside the model's folder and the package paths", path.display()),
                "an include inside the model's folder (the main file's folder and its parent) or a package path, \
                 or paths outside allowed",
            ));
        }
        if let Some(first) = self.files.iter().position(|f| *f == path) {
            let chain: Vec<String> =
                self.files.iter().skip(first).chain([&path]).map(|f| f.display().to_string()).collect();
            return Err(place.problem(
                0,
                format!("include cycle {}", chain.join(" → ")),
                "includes that do not include themselves",
            ));
        }
        if self.files.len() > MAX_INCLUDE_DEPTH {
            return Err(limit(
                attribute.location.clone(),
                &label,
                format!("includes nest more than {MAX_INCLUDE_DEPTH} deep"),
                "MAX_INCLUDE_DEPTH",
                MAX_INCLUDE_DEPTH,
            ));
        }
        let root = include::load(&path, &place)?;
        for declared in &root.namespaces {
            if !self.namespaces.contains(declared) {
                self.namespaces.push(declared.clone());
            }
        }
        self.enter(&e.location, &label)?;
        self.files.push(path);
        self.nodes(&root.children, &root.label(), out)?;
        self.files.pop();
        self.nesting -= 1;
        Ok(())
    }

    /// `<xacro:if value>` (`when` true) or `<xacro:unless value>`.
    fn conditional(&mut self, e: &Element, when: bool, out: &mut Vec<Node>) -> Result<(), ImportError> {
        e.only_attributes(&["value"])?;
        let label = format!("<{}>", e.name);
        let attribute = e.required("value")?;
        let place = Place { value: &attribute.value, span: &attribute.span, element: &label };
        let value = subst::evaluate(&place, self)?;
        let condition = match &value {
            Value::Str(s) => match s.as_str() {
                "true" | "True" => true,
                "false" | "False" => false,
                s => match s.trim().parse::<i64>() {
                    Ok(i) => i != 0,
                    Err(_) => {
                        return Err(place.problem(
                            0,
                            format!("the condition \"{}\" is \"{s}\", not a boolean", attribute.value),
                            "true, false, an integer or an expression giving one",
                        ));
                    }
                },
            },
            other => other.truthy(),
        };
        if condition != when {
            return Ok(());
        }
        self.enter(&e.location, &label)?;
        self.nodes(&e.children, &label, out)?;
        self.nesting -= 1;
        Ok(())
    }

    /// `<xacro:insert_block name>`.
    fn insert_block(&mut self, e: &Element, out: &mut Vec<Node>) -> Result<(), ImportError> {
        e.only_attributes(&["name"])?;
        let label = e.label();
        let name = e.required("name")?.value.as_str();
        let block = match self.scopes.find(name, self.scopes.len()).and_then(|k| self.scopes.get(k, name)) {
            Some(Property::Block { nodes, expanded }) => (Rc::clone(nodes), *expanded),
            Some(_) => {
                return Err(ImportError::Xacro {
                    location: e.location.clone(),
                    element: label,
                    problem: format!("`{name}` is a value property, not a block"),
                    expected: "a block property (<xacro:property name=…> with content) or a `*block` macro parameter"
                        .to_string(),
                });
            }
            None => {
                let how = "a block property (<xacro:property name=…> with content) or a `*block` macro parameter";
                return Err(unresolved(
                    e.location.clone(),
                    &label,
                    "xacro block",
                    name,
                    self.scopes.block_names(),
                    how,
                ));
            }
        };
        match block {
            (nodes, true) => {
                self.charge(nodes.iter().map(size).sum(), &e.location, &label)?;
                out.extend(nodes.iter().cloned());
            }
            (nodes, false) => {
                self.enter(&e.location, &label)?;
                self.nodes(&nodes, &label, out)?;
                self.nesting -= 1;
            }
        }
        Ok(())
    }

    /// A call of macro `name`: its body expanded in a new scope holding its
    /// parameters (evaluated in the caller's scope, like the blocks inside the call).
    fn call(&mut self, e: &Element, name: &str, out: &mut Vec<Node>) -> Result<(), ImportError> {
        let label = e.label();
        let Some(definition) = self.scopes.find_macro(name) else {
            let how = "a <xacro:macro name=… params=…> before the call (or a xacro directive: property, arg, macro, include, if, unless, insert_block)";
            return Err(unresolved(e.location.clone(), &label, "xacro macro", name, self.scopes.macro_names(), how));
        };
        if self.macro_depth >= MAX_MACRO_DEPTH {
            return Err(limit(
                e.location.clone(),
                &label,
                format!("macro calls nest more than {MAX_MACRO_DEPTH} deep (does `{name}` call itself?)"),
                "MAX_MACRO_DEPTH",
                MAX_MACRO_DEPTH,
            ));
        }
        let mut properties = HashMap::new();
        for a in &e.attributes {
            let plain = definition.params.iter().any(|p| matches!(p, Param::Plain { .. }) && p.name() == a.name);
            if a.xacro || !plain {
                let names = definition
                    .params
                    .iter()
                    .filter(|p| matches!(p, Param::Plain { .. }))
                    .map(|p| p.name().to_string())
                    .collect();
                let how = format!("a parameter of macro `{name}`");
                return Err(unresolved(a.location.clone(), &label, "macro parameter", &a.name, names, &how));
            }
            let value = subst::evaluate(&Place { value: &a.value, span: &a.span, element: &label }, self)?.literal();
            properties.insert(a.name.clone(), Property::Value(value));
        }
        self.enter(&e.location, &label)?;
        let mut content = Vec::new();
        self.nodes(&e.children, &label, &mut content)?;
        let mut blocks = content.into_iter().filter_map(|n| match n {
            Node::Element(element) => Some(element),
            _ => None,
        });
        for param in &definition.params {
            match param {
                Param::Plain { name: param, default } if !properties.contains_key(param) => {
                    let Some((text, span)) = default else {
                        return Err(ImportError::MissingAttribute {
                            location: e.location.clone(),
                            element: label,
                            attribute: param.clone(),
                        });
                    };
                    let value = subst::evaluate(&Place { value: text, span, element: &label }, self)?.literal();
                    properties.insert(param.clone(), Property::Value(value));
                }
                Param::Plain { .. } => {}
                Param::Block { name: param, content } => {
                    let Some(block) = blocks.next() else {
                        return Err(ImportError::Xacro {
                            location: e.location.clone(),
                            element: label,
                            problem: format!(
                                "no element inside the call for block parameter `{param}` of macro `{name}`"
                            ),
                            expected: "one element inside the call per block parameter, in order".to_string(),
                        });
                    };
                    let nodes = if *content { block.children } else { vec![Node::Element(block)] };
                    properties.insert(param.clone(), Property::Block { nodes: Rc::new(nodes), expanded: true });
                }
            }
        }
        if let Some(extra) = blocks.next() {
            return Err(ImportError::Xacro {
                location: extra.location.clone(),
                element: extra.label(),
                problem: format!("an element inside the call of macro `{name}` that no block parameter takes"),
                expected: "one element inside the call per block parameter (`*name` in params)".to_string(),
            });
        }
        self.macro_depth += 1;
        self.scopes.push(properties);
        self.nodes(&definition.body, &label, out)?;
        self.scopes.pop();
        self.macro_depth -= 1;
        self.nesting -= 1;
        Ok(())
    }

    /// One level deeper in the nesting of elements, calls, includes and blocks.
    fn enter(&mut self, location: &Location, label: &str) -> Result<(), ImportError> {
        self.nesting += 1;
        if self.nesting > MAX_NESTING {
            return Err(limit(
                location.clone(),
                label,
                format!("elements, macro calls and includes nest more than {MAX_NESTING} deep"),
                "MAX_NESTING",
                MAX_NESTING,
            ));
        }
        Ok(())
    }

    /// Counts `bytes` more of output.
    fn charge(&mut self, bytes: usize, location: &Location, label: &str) -> Result<(), ImportError> {
        self.output = self.output.saturating_add(bytes);
        if self.output > MAX_OUTPUT_BYTES {
            return Err(limit(
                location.clone(),
                label,
                format!("the expansion grows over {MAX_OUTPUT_BYTES} bytes"),
                "MAX_OUTPUT_BYTES",
                MAX_OUTPUT_BYTES,
            ));
        }
        Ok(())
    }

    fn main_location(&self) -> Location {
        let file = self.files.last().cloned().unwrap_or_default();
        Location { file, line: 1, column: 1 }
    }
}

/// The error of a limit against hostile input.
fn limit(location: Location, element: &str, problem: String, name: &str, value: usize) -> ImportError {
    ImportError::Xacro {
        location,
        element: element.to_string(),
        problem,
        expected: format!("at most {value} (xacro::{name}, a limit against runaway or hostile input)"),
    }
}

/// \[bytes\] roughly, of `node` written out.
fn size(node: &Node) -> usize {
    match node {
        Node::Element(e) => {
            let attributes: usize = e.attributes.iter().map(|a| a.name.len() + a.value.len() + 4).sum();
            2 * e.name.len() + 5 + attributes + e.children.iter().map(size).sum::<usize>()
        }
        Node::Text(text, _) | Node::Comment(text) => text.len(),
        Node::Instruction { target, value } => target.len() + value.as_ref().map_or(0, String::len) + 5,
    }
}

impl Names for Expander<'_> {
    fn property(&mut self, name: &str, place: &Place, offset: usize) -> Result<Option<Value>, ImportError> {
        let visible = self.visible.unwrap_or(self.scopes.len());
        let Some(frame) = self.scopes.find(name, visible) else {
            return Ok(None);
        };
        match self.scopes.get(frame, name) {
            None => Ok(None),
            Some(Property::Value(value)) => Ok(Some(value.clone())),
            Some(Property::Block { .. }) => Err(place.problem(
                offset,
                format!("`{name}` is a block"),
                "a value property here (a block goes into <xacro:insert_block name=…>)",
            )),
            Some(Property::Evaluating) => {
                let first = self.evaluating.iter().position(|n| n == name).unwrap_or(0);
                let chain: Vec<&str> = self.evaluating.iter().skip(first).map(String::as_str).chain([name]).collect();
                Err(place.problem(
                    offset,
                    format!("circular property definition {}", chain.join(" → ")),
                    "properties that do not depend on themselves",
                ))
            }
            Some(Property::Lazy { .. }) => {
                if self.evaluating.len() >= MAX_EVALUATION_DEPTH {
                    let problem = format!("properties depend on each other more than {MAX_EVALUATION_DEPTH} deep");
                    return Err(limit(
                        place.location(offset),
                        place.element,
                        problem,
                        "MAX_EVALUATION_DEPTH",
                        MAX_EVALUATION_DEPTH,
                    ));
                }
                let Some(Property::Lazy { text, span, element }) = self.scopes.set(frame, name, Property::Evaluating)
                else {
                    return Ok(None);
                };
                self.evaluating.push(name.to_string());
                let outer = self.visible.replace(frame + 1);
                let value = subst::evaluate(&Place { value: &text, span: &span, element: &element }, self)?.literal();
                self.visible = outer;
                self.evaluating.pop();
                self.scopes.set(frame, name, Property::Value(value.clone()));
                Ok(Some(value))
            }
        }
    }

    fn defined(&self) -> Vec<String> {
        self.scopes.property_names(self.visible.unwrap_or(self.scopes.len()))
    }
}

impl Substitutions for Expander<'_> {
    fn arg(&self, name: &str) -> Option<String> {
        self.args.get(name).cloned()
    }

    fn args(&self) -> Vec<String> {
        self.args.keys().cloned().collect()
    }

    fn package_paths(&self) -> &[PathBuf] {
        &self.options.package_paths
    }

    fn warn(&mut self, warning: Warning) {
        self.warnings.push(warning);
    }

    fn check_length(&self, place: &Place, length: usize) -> Result<(), ImportError> {
        if length > MAX_OUTPUT_BYTES {
            let problem = format!("a value grows over {MAX_OUTPUT_BYTES} bytes");
            return Err(limit(place.location(0), place.element, problem, "MAX_OUTPUT_BYTES", MAX_OUTPUT_BYTES));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::site::Span;
    use super::*;

    #[test]
    fn sizes_count_names_attributes_and_text() {
        let location = Location { file: PathBuf::from("a"), line: 1, column: 1 };
        let span = Span { start: location.clone(), exact: true };
        let text = Node::Text("abc".into(), span);
        let element = Element {
            name: "e".into(),
            xacro: None,
            namespaces: Vec::new(),
            attributes: Vec::new(),
            children: vec![text],
            location,
        };
        assert_eq!(size(&Node::Element(element)), 2 + 5 + 3);
    }
}
