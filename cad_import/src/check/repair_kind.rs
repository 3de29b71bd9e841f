//! The repairs [`super::repair`] can apply, by name.

use serde::{Deserialize, Serialize};

/// A kind of repair, named on the command line as `lagrange check --repair NAME`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RepairKind {
    /// `mesh-inertia`: the tensor about the centre of mass replaced by the link's mesh's
    /// (uniform density, the link's mass kept; for a massless link, the mass from
    /// [`super::RepairOptions::density`] and the mesh's centre of mass) when it is
    /// impossible or implausible.
    MeshInertia,
    /// `mirrored-inertia`: a negative-definite tensor negated, when its negation is
    /// physical (a mirrored part whose export flipped the sign).
    MirroredInertia,
    /// `mirror-twin`: an impossible tensor (not positive definite, breaking the triangle
    /// inequality, or mirrored) of a link with a mirror twin — the link whose name has
    /// a left/right marker swapped (`_L_` ↔ `_R_`, `_l_` ↔ `_r_`, `Left` ↔ `Right`,
    /// `left` ↔ `right`, a leading `L_` ↔ `R_`, a trailing `_L` ↔ `_R`, tried in that
    /// order) and whose own tensor is physical — replaced by the twin's tensor reflected
    /// through the mirror plane (normal to the line joining the two centres of mass in
    /// the world at q = 0), and the link's mass by the twin's; the link's centre of
    /// mass is kept. A link whose centre of mass coincides with its twin's (no plane)
    /// is left alone. For CAD exports that write a mirrored part's mass properties
    /// wrong, such as SimMechanics Link from Creo.
    MirrorTwin,
    /// `balance-inertia`: principal moments breaking the triangle inequality all set to
    /// their mean, as MuJoCo's `balanceinertia` does (the trace is kept).
    BalanceInertia,
    /// `mesh-scale`: a millimetre mesh given the scale 0.001.
    MeshScale,
    /// `swap-limits`: `lower > upper` swapped (and then enforced).
    SwapLimits,
}

impl RepairKind {
    /// Every repair.
    pub const ALL: [RepairKind; 6] = [
        RepairKind::MeshInertia,
        RepairKind::MirroredInertia,
        RepairKind::MirrorTwin,
        RepairKind::BalanceInertia,
        RepairKind::MeshScale,
        RepairKind::SwapLimits,
    ];

    /// The name used on the command line (`mesh-inertia`).
    pub fn name(&self) -> &'static str {
        match self {
            RepairKind::MeshInertia => "mesh-inertia",
            RepairKind::MirroredInertia => "mirrored-inertia",
            RepairKind::MirrorTwin => "mirror-twin",
            RepairKind::BalanceInertia => "balance-inertia",
            RepairKind::MeshScale => "mesh-scale",
            RepairKind::SwapLimits => "swap-limits",
        }
    }

    /// The repair called `name` ([`RepairKind::name`]).
    pub fn from_name(name: &str) -> Option<RepairKind> {
        RepairKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The repairs a command-line value names: one repair's [`RepairKind::name`], or
    /// `all`. The error lists the names.
    pub fn from_arg(name: &str) -> Result<Vec<RepairKind>, String> {
        if name == "all" {
            return Ok(RepairKind::ALL.to_vec());
        }
        RepairKind::from_name(name).map(|k| vec![k]).ok_or_else(|| {
            let names: Vec<&str> = RepairKind::ALL.iter().map(|k| k.name()).collect();
            format!("no repair is called `{name}`; expected one of {} or all", names.join(", "))
        })
    }

    /// The command-line option that applies it (`--repair mesh-inertia`).
    pub fn option(&self) -> String {
        format!("--repair {}", self.name())
    }
}
