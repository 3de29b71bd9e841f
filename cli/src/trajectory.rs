//! A recorded simulation: what `simulate` writes to CSV and plots.

use lagrange::contact::ContactImpulse;
use lagrange::simulate::{SimState, Simulator};

/// The robot's contacts at one sample: how many, and how deep the deepest.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactSample {
    /// The number of contact points.
    pub count: usize,
    /// \[m\] the largest penetration (0 when none interpenetrates).
    pub penetration: f64,
}

impl ContactSample {
    /// The sample of `contacts` (a step's).
    pub fn of(contacts: &[ContactImpulse]) -> Self {
        let deepest = contacts.iter().map(|c| -c.contact.distance).fold(0.0, f64::max);
        Self { count: contacts.len(), penetration: deepest }
    }
}

/// Samples of a run, one row per output step (and the initial state).
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// Names of the configuration coordinates (the joints', and `J.x … J.qw` for
    /// free-flyers and spherical joints; [`lagrange::Model::configuration_names`]).
    pub q_names: Vec<String>,
    /// Names of the velocity coordinates ([`lagrange::Model::velocity_names`]).
    pub v_names: Vec<String>,
    /// \[s\]
    pub time: Vec<f64>,
    /// [rad or m] per sample, per joint.
    pub q: Vec<Vec<f64>>,
    /// [rad/s or m/s]
    pub qd: Vec<Vec<f64>>,
    /// [N m or N] actuator torques, joint side (after the gearbox and saturation,
    /// before friction: τ = rnea(q, q̇, q̈) + friction(q̇) when no joint sticks).
    pub tau: Vec<Vec<f64>>,
    /// [rad/s² or m/s²] the accelerations the simulator computes at the sample's state.
    pub qdd: Vec<Vec<f64>>,
    /// \[A\] motor currents.
    pub current: Vec<Vec<f64>>,
    /// \[J\] kinetic + potential energy.
    pub mechanical_energy: Vec<f64>,
    /// Whether any joint has a DC motor (currents are worth showing).
    pub has_motors: bool,
    /// Per sample, the robot's contacts, when it is in a world (`None` alone).
    pub contacts: Option<Vec<ContactSample>>,
    /// The coupled joints (URDF `<mimic>` followers), in the model's coupling order.
    pub followers: Vec<String>,
    /// [N m or N] per sample, each follower's joint force holding it to its leader.
    pub follower_force: Vec<Vec<f64>>,
    /// [m or rad] per sample, the largest loop-closure residual, when the model has loops.
    pub loop_residual: Option<Vec<f64>>,
}

impl Trajectory {
    /// An empty trajectory for the simulator's robot, with contact columns when it is
    /// `in_world`.
    pub fn new(sim: &Simulator, in_world: bool) -> Self {
        Self {
            contacts: in_world.then(Vec::new),
            q_names: sim.model().configuration_names(),
            v_names: sim.model().velocity_names(),
            has_motors: sim.actuators().iter().any(|a| a.motor.is_some()),
            followers: sim.model().couplings().iter().map(|c| c.spec.follower.clone()).collect(),
            loop_residual: (!sim.model().loops().is_empty()).then(Vec::new),
            ..Self::default()
        }
    }

    /// Records `state` with the torques and currents the simulator computes there, and
    /// the step's `contact` sample (kept when the trajectory has contact columns).
    pub fn record(&mut self, sim: &mut Simulator, state: &SimState, contact: ContactSample) {
        if let Some(contacts) = &mut self.contacts {
            contacts.push(contact);
        }
        sim.evaluate(state);
        self.time.push(state.time);
        self.q.push(state.q.iter().copied().collect());
        self.qd.push(state.qd.iter().copied().collect());
        self.tau.push(sim.applied_torque().iter().copied().collect());
        self.qdd.push(sim.acceleration().iter().copied().collect());
        self.current.push(sim.motor_current().iter().copied().collect());
        let multipliers = sim.constraint_multipliers();
        let couplings = self.followers.len();
        self.follower_force.push(multipliers.rows(multipliers.len() - couplings, couplings).iter().copied().collect());
        self.mechanical_energy.push(sim.mechanical_energy(state));
        if let Some(residual) = &mut self.loop_residual {
            residual.push(sim.constraint_residual(state));
        }
    }

    /// The CSV text: `time` then `q:` per configuration coordinate, `qd:`, `tau:` (and
    /// `current:`), `qdd:` per velocity coordinate, `coupling:` per coupled follower (its
    /// holding force [N m or N]), then `energy` (and `contacts`, the number of contact
    /// points, and `penetration` \[m\], the deepest, in a world; and `loop_residual`
    /// [m or rad], the largest closure error, for a model with loops).
    pub fn to_csv(&self) -> String {
        let mut out = String::from("time");
        for j in &self.q_names {
            out.push_str(&format!(",q:{j}"));
        }
        let current: &[&str] = if self.has_motors { &["current"] } else { &[] };
        for prefix in ["qd", "tau"].iter().chain(current).chain(&["qdd"]) {
            for j in &self.v_names {
                out.push_str(&format!(",{prefix}:{j}"));
            }
        }
        for f in &self.followers {
            out.push_str(&format!(",coupling:{f}"));
        }
        out.push_str(if self.contacts.is_some() { ",energy,contacts,penetration" } else { ",energy" });
        out.push_str(if self.loop_residual.is_some() { ",loop_residual\n" } else { "\n" });
        for s in 0..self.time.len() {
            out.push_str(&format!("{}", self.time[s]));
            let mut groups = vec![&self.q[s], &self.qd[s], &self.tau[s]];
            if self.has_motors {
                groups.push(&self.current[s]);
            }
            groups.push(&self.qdd[s]);
            groups.push(&self.follower_force[s]);
            for group in groups {
                for v in group {
                    out.push_str(&format!(",{v}"));
                }
            }
            out.push_str(&format!(",{}", self.mechanical_energy[s]));
            if let Some(contacts) = &self.contacts {
                out.push_str(&format!(",{},{}", contacts[s].count, contacts[s].penetration));
            }
            if let Some(residual) = &self.loop_residual {
                out.push_str(&format!(",{}", residual[s]));
            }
            out.push('\n');
        }
        out
    }
}
