//! Failure specs: the strings a command line or configuration file names a failure model
//! with, parsed into a [`FailureSpec`] and built into a boxed [`FailureModel`] for a robot.
//!
//! | spec | model |
//! |---|---|
//! | `calibration:B` | [`Calibration`]: every joint's q̃ = B (rad or m, B ≥ 0) |
//! | `calibration:B1,B2,...,Bn` | [`Calibration`]: joint i's q̃ = B_i (exactly n bounds) |
//! | `locked:J=V` or `locked:J=V,K=W,...` | [`Locked`]: joint J (1..n) locked at V (rad or m), the others free |
//! | `locked:V1,V2,...,Vn` | [`Locked`]: one entry per joint, a value (rad or m) or `-` for a free joint |
//! | `free-swinging` | [`FreeSwinging`]: every joint, physical masses from the robot file, its gravity |
//! | `free-swinging:J` | [`FreeSwinging`]: joint J (1..n) only |
//!
//! Spaces around items are ignored; numbers are plain decimals (`0.1`, `-1.5e-2`); NaN and
//! infinities are rejected (write `-` for a free joint, not `nan`). Anything else is a
//! [`FailuresError::BadSpec`] naming the spec and what is wrong with it.

use std::str::FromStr;

use faultline_kinematics::Robot;

use crate::calibration::Calibration;
use crate::error::{FailuresError, Result, SpecProblem};
use crate::free_swinging::FreeSwinging;
use crate::locked::Locked;
use crate::model::FailureModel;

/// A parsed failure spec, not yet tied to a robot (see the module docs for the syntax).
/// Joint numbers here are as written, 1..n.
#[derive(Debug, Clone, PartialEq)]
pub enum FailureSpec {
    /// `calibration:B`: the same bound for every joint (rad or m).
    CalibrationUniform(f64),
    /// `calibration:B1,...,Bn`: one bound per joint (rad or m).
    Calibration(Vec<f64>),
    /// `locked:J=V,...`: (joint 1..n, locked value in rad or m) pairs.
    LockedJoints(Vec<(usize, f64)>),
    /// `locked:V1,...,Vn`: one entry per joint, `None` for a free joint (`-`).
    Locked(Vec<Option<f64>>),
    /// `free-swinging` (`None`: every joint) or `free-swinging:J` (joint J only).
    FreeSwinging(Option<usize>),
}

impl FailureSpec {
    /// Parses a spec string (see the module docs).
    ///
    /// ```
    /// use faultline_failures::FailureSpec;
    /// assert_eq!(FailureSpec::parse("locked:2=0.5").unwrap(), FailureSpec::LockedJoints(vec![(2, 0.5)]));
    /// assert!(FailureSpec::parse("stuck").is_err());
    /// ```
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = |problem: SpecProblem| FailuresError::BadSpec { spec: spec.to_string(), problem };
        let text = spec.trim();
        let (name, args) = match text.split_once(':') {
            Some((name, args)) => (name.trim(), Some(args.trim())),
            None => (text, None),
        };
        match name {
            "calibration" => {
                let args = args.ok_or(bad(SpecProblem::MissingArguments { model: "calibration" }))?;
                // Bounds are checked (finite, non-negative) once, by `Calibration::new`.
                let bounds = args.split(',').map(number).collect::<std::result::Result<Vec<f64>, _>>();
                Ok(match bounds.map_err(bad)?.as_slice() {
                    [b] => FailureSpec::CalibrationUniform(*b),
                    bounds => FailureSpec::Calibration(bounds.to_vec()),
                })
            }
            "locked" => {
                let args = args.ok_or(bad(SpecProblem::MissingArguments { model: "locked" }))?;
                let items: Vec<&str> = args.split(',').map(str::trim).collect();
                if items.iter().any(|s| s.contains('=')) {
                    let mut pairs: Vec<(usize, f64)> = Vec::with_capacity(items.len());
                    for item in items {
                        let (j, v) =
                            item.split_once('=').ok_or(bad(SpecProblem::Mixed { item: item.to_string() }))?;
                        let j = joint_number(j).map_err(bad)?;
                        if pairs.iter().any(|(k, _)| *k == j) {
                            return Err(bad(SpecProblem::LockedTwice { joint: j }));
                        }
                        pairs.push((j, number(v).map_err(bad)?));
                    }
                    Ok(FailureSpec::LockedJoints(pairs))
                } else {
                    let values = items
                        .iter()
                        .map(|s| if *s == "-" { Ok(None) } else { number(s).map(Some) })
                        .collect::<std::result::Result<Vec<Option<f64>>, _>>()
                        .map_err(bad)?;
                    if values.iter().all(Option::is_none) {
                        return Err(bad(SpecProblem::LocksNothing));
                    }
                    Ok(FailureSpec::Locked(values))
                }
            }
            "free-swinging" | "free_swinging" => match args {
                None => Ok(FailureSpec::FreeSwinging(None)),
                Some(j) => Ok(FailureSpec::FreeSwinging(Some(joint_number(j).map_err(bad)?))),
            },
            "" => Err(bad(SpecProblem::Empty)),
            other => Err(bad(SpecProblem::UnknownModel { name: other.to_string() })),
        }
    }

    /// The model this spec names for `robot` (its n, limits, inertials and gravity); wrong
    /// counts and joint numbers are typed errors.
    ///
    /// ```
    /// use faultline_failures::FailureSpec;
    /// use faultline_kinematics::{LoadOptions, Robot};
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
    /// let robot = Robot::load(path.as_ref(), &LoadOptions::default()).unwrap();
    /// let model = FailureSpec::parse("calibration:0.1").unwrap().build(&robot).unwrap();
    /// assert_eq!(model.name(), "calibration");
    /// ```
    pub fn build(&self, robot: &Robot) -> Result<Box<dyn FailureModel>> {
        let n = robot.chain.dof();
        let length = |got: usize| match got == n {
            true => Ok(()),
            false => Err(FailuresError::SpecLength { spec: self.to_string(), expected: n, got }),
        };
        Ok(match self {
            FailureSpec::CalibrationUniform(b) => Box::new(Calibration::uniform(n, *b)?),
            FailureSpec::Calibration(bounds) => {
                length(bounds.len())?;
                Box::new(Calibration::new(bounds.clone())?)
            }
            FailureSpec::LockedJoints(pairs) => {
                let mut locked = vec![None; n];
                for &(j, v) in pairs {
                    locked[joint_index(j, n)?] = Some(v);
                }
                Box::new(Locked::new(locked)?)
            }
            FailureSpec::Locked(values) => {
                length(values.len())?;
                Box::new(Locked::new(values.clone())?)
            }
            FailureSpec::FreeSwinging(joint) => {
                let model = FreeSwinging::from_robot(robot)?;
                Box::new(match joint {
                    Some(j) => model.only(joint_index(*j, n)?)?,
                    None => model,
                })
            }
        })
    }
}

/// The spec in the syntax [`FailureSpec::parse`] reads (numbers as Rust prints them).
///
/// ```
/// use faultline_failures::FailureSpec;
/// assert_eq!(FailureSpec::Locked(vec![None, Some(0.5)]).to_string(), "locked:-,0.5");
/// ```
impl std::fmt::Display for FailureSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let list = |items: Vec<String>| items.join(",");
        match self {
            FailureSpec::CalibrationUniform(b) => write!(f, "calibration:{b}"),
            FailureSpec::Calibration(bounds) => {
                write!(f, "calibration:{}", list(bounds.iter().map(f64::to_string).collect()))
            }
            FailureSpec::LockedJoints(pairs) => {
                write!(f, "locked:{}", list(pairs.iter().map(|(j, v)| format!("{j}={v}")).collect()))
            }
            FailureSpec::Locked(values) => {
                let entry = |v: &Option<f64>| v.map_or("-".to_string(), |v| v.to_string());
                write!(f, "locked:{}", list(values.iter().map(entry).collect()))
            }
            FailureSpec::FreeSwinging(None) => write!(f, "free-swinging"),
            FailureSpec::FreeSwinging(Some(j)) => write!(f, "free-swinging:{j}"),
        }
    }
}

impl FromStr for FailureSpec {
    type Err = FailuresError;
    /// Same as [`FailureSpec::parse`].
    fn from_str(s: &str) -> Result<Self> {
        FailureSpec::parse(s)
    }
}

/// Parses `spec` and builds its model for `robot` in one step.
///
/// ```
/// use faultline_kinematics::{LoadOptions, Robot};
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/robots/planar3.toml");
/// let robot = Robot::load(path.as_ref(), &LoadOptions::default()).unwrap();
/// let model = faultline_failures::parse_failure("locked:-,0.2,-", &robot).unwrap();
/// assert_eq!(model.name(), "locked");
/// ```
pub fn parse_failure(spec: &str, robot: &Robot) -> Result<Box<dyn FailureModel>> {
    FailureSpec::parse(spec)?.build(robot).map_err(|e| match e {
        // the spec as the user wrote it, not as it prints
        FailuresError::SpecLength { expected, got, .. } => {
            FailuresError::SpecLength { spec: spec.trim().to_string(), expected, got }
        }
        e => e,
    })
}

/// A finite decimal number, or the problem with `text`.
fn number(text: &str) -> std::result::Result<f64, SpecProblem> {
    let t = text.trim();
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(SpecProblem::NotANumber { text: t.to_string() }),
    }
}

/// A joint number 1..n as written (not yet checked against n).
fn joint_number(text: &str) -> std::result::Result<usize, SpecProblem> {
    let t = text.trim();
    match t.parse::<usize>() {
        Ok(j) if j >= 1 => Ok(j),
        _ => Err(SpecProblem::NotAJoint { text: t.to_string() }),
    }
}

/// The index (0..n) of joint number `joint` (1..n), or [`FailuresError::NoSuchJoint`].
pub fn joint_index(joint: usize, n: usize) -> Result<usize> {
    if joint == 0 || joint > n {
        return Err(FailuresError::NoSuchJoint { joint, n });
    }
    Ok(joint - 1)
}
