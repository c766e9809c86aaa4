//! What an optimisation at a fixed task seeks and ends with: the [`Direction`] (best or
//! worst case), the [`StopReason`] reason and the [`Optimum`]. Gradient projection produces an
//! optimum; the extended-Jacobian polish and path tracking read one, so these types sit
//! below both.

/// Which extreme to seek: the best case descends f (−∇f), the worst case ascends (+∇f).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// Minimise f (the paper's best case).
    Best,
    /// Maximise f (the paper's worst case).
    Worst,
}

impl Direction {
    /// +1 for Best (minimise f), −1 for Worst: the optimiser minimises sign · f.
    pub fn sign(self) -> f64 {
        match self {
            Direction::Best => 1.0,
            Direction::Worst => -1.0,
        }
    }

    /// `best` or `worst`.
    pub fn as_str(self) -> &'static str {
        match self {
            Direction::Best => "best",
            Direction::Worst => "worst",
        }
    }
}

/// Why an optimisation stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The projected gradient fell below tolerance with no joint at a limit.
    Converged,
    /// The projected gradient of the free joints fell below tolerance with at least one
    /// joint saturated at a limit (a constrained optimum).
    JointLimit,
    /// The task Jacobian's smallest singular value fell below `singular_tolerance`.
    Singular,
    /// The iteration budget ran out.
    MaxIterations,
    /// The line search could not improve f any more (step below `min_step`).
    Stalled,
}

impl StopReason {
    /// The kebab-case name used in output (`converged`, `joint-limit`, …).
    pub fn as_str(self) -> &'static str {
        match self {
            StopReason::Converged => "converged",
            StopReason::JointLimit => "joint-limit",
            StopReason::Singular => "singular",
            StopReason::MaxIterations => "max-iterations",
            StopReason::Stalled => "stalled",
        }
    }
}

/// The result of [`optimize`](crate::optimize).
#[derive(Debug, Clone, PartialEq)]
pub struct Optimum {
    /// Best or worst.
    pub direction: Direction,
    /// The start configuration (rad or m).
    pub start_q: Vec<f64>,
    /// The final configuration, inside the limits, on the task.
    pub q: Vec<f64>,
    /// f at the start (after projecting it onto the task).
    pub start_value: f64,
    /// f at the end.
    pub value: f64,
    /// Final task error ‖e‖ (m and rad).
    pub task_error: f64,
    /// Final ‖(I − J⁺J)∇f‖ over the free joints (f per rad).
    pub projected_gradient_norm: f64,
    /// First-order iterations taken (at most `max_iterations`).
    pub iterations: usize,
    /// Reduced-Newton polish steps accepted after them (0 without [`GpOptions::newton_polish`](crate::GpOptions::newton_polish)).
    pub polish_steps: usize,
    /// Why it stopped (after the polish, if any: `Converged` when the polish met the tolerance).
    pub stop: StopReason,
    /// Joints (1..n) saturated at a limit at the end.
    pub active_limits: Vec<usize>,
    /// f after each accepted iteration: `history[0]` at the start (projected onto the
    /// task), then one per accepted first-order iteration (a `Stalled` last one took no
    /// step), then the value after the Newton polish
    /// when it took a step.
    pub history: Vec<f64>,
}
