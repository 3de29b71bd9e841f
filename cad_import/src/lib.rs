//! # lagrange_cad — robot descriptions for Lagrange
//!
//! Reads a robot description file into a [`lagrange::Model`] plus what the
//! dynamics do not need (visual and collision geometry, materials, transmissions)
//! and an [`ImportReport`] of everything suspicious. Reading happens in two layers:
//! the XML is first read into raw structures that remember where each element
//! stands in the file, then validated and converted. Every problem is either a
//! typed [`ImportError`] naming file, line, column, element and what was expected,
//! or a [`Warning`] in the report; nothing is dropped or mapped silently.
//!
//! | format | reader |
//! |---|---|
//! | any of these, told by the root element, as one [`Description`] | [`load`], [`parse_str`] |
//! | URDF | [`urdf::load`], [`urdf::parse_str`] |
//! | xacro (expanded to URDF) | [`urdf::load`], [`xacro::expand_file`] |
//! | Simscape Multibody / SimMechanics XML, both generations | [`simscape::load`], [`simscape::parse_str`] |
//! | `*.robot.toml` (DH rows or a URDF source, plus actuators and poses) | [`robot_toml::load`], [`robot_toml::parse_str`] |
//! | SRDF beside a URDF (disabled collision pairs, group states as poses) | read by [`load`]; [`load_with_srdf`], [`srdf::load`] |
//!
//! Then: [`check::check`] and [`check::repair`] for physical defects, [`mesh`] for mesh
//! files and their mass properties, [`mod@write`] for URDF and robot.toml output, and
//! [`xml_document`] for the guards against hostile files.
//!
//! Units are SI, as in URDF (m, rad, kg, kg m²).
//!
//! ```
//! use std::path::Path;
//! use lagrange_cad::urdf::{parse_str, UrdfOptions};
//!
//! let text = r#"<robot name="arm">
//!   <link name="base"/>
//!   <link name="arm">
//!     <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
//!   </link>
//!   <joint name="shoulder" type="continuous">
//!     <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
//!   </joint>
//! </robot>"#;
//! let robot = parse_str(text, Path::new("arm.urdf"), &UrdfOptions::default()).unwrap();
//! assert_eq!(robot.model.nv(), 1);
//! // `base` has no <inertial>: imported massless, with a warning.
//! assert_eq!(robot.report.warnings.len(), 1);
//! ```

#![warn(missing_docs)]

pub mod check;
mod collision;
mod description;
pub mod error;
pub mod format;
mod geometry;
pub mod gravity;
mod load;
mod material;
pub mod mesh;
mod model_folder;
mod package;
mod read_xml;
mod reader_tail;
pub mod report;
mod robot;
pub mod robot_toml;
pub mod simscape;
pub mod srdf;
mod transmission;
pub mod urdf;
pub mod write;
pub mod xacro;
pub mod xml_document;

pub use collision::{Collision, DisabledPair, PairSource, Surface};
pub use description::{Description, GeometryRole, MeshReference};
pub use error::{ImportError, Location};
pub use geometry::{Geometry, LinkGeometry};
pub use gravity::GravitySource;
pub use load::{load, load_with_srdf, parse_str};
pub use material::Material;
pub use report::{ImportReport, Warning, WarningKind};
pub use robot::Robot;
pub use transmission::Transmission;
