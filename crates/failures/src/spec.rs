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
use crate::error::{FailuresError, Result};
use crate::free_swinging::FreeSwinging;
use crate::locked::Locked;
use crate::model::{check_joint, FailureModel};

/// A parsed failure spec, not yet tied to a robot (see the module docs for the syntax).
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
        let bad = |message: String| FailuresError::BadSpec { spec: spec.to_string(), message };
        let text = spec.trim();
        let (name, args) = match text.split_once(':') {
            Some((name, args)) => (name.trim(), Some(args.trim())),
            None => (text, None),
        };
        match name {
            "calibration" => {
                let args = args.ok_or_else(|| bad("calibration needs bounds: calibration:B".into()))?;
                let bounds = args
                    .split(',')
                    .map(|s| number(s, "bound").map_err(&bad))
                    .collect::<Result<Vec<f64>>>()?;
                if let Some(b) = bounds.iter().find(|b| **b < 0.0) {
                    return Err(bad(format!("bound {b} is negative (a bound is a magnitude)")));
                }
                Ok(match bounds.as_slice() {
                    [b] => FailureSpec::CalibrationUniform(*b),
                    _ => FailureSpec::Calibration(bounds),
                })
            }
            "locked" => {
                let args =
                    args.ok_or_else(|| bad("locked needs values: locked:J=V or locked:V1,...,Vn".into()))?;
                let items: Vec<&str> = args.split(',').map(str::trim).collect();
                if items.iter().any(|s| s.contains('=')) {
                    let mut pairs = Vec::with_capacity(items.len());
                    for item in items {
                        let (j, v) = item.split_once('=').ok_or_else(|| {
                            bad(format!("'{item}' is not J=V (do not mix J=V and positional values)"))
                        })?;
                        let j: usize = j
                            .trim()
                            .parse()
                            .map_err(|_| bad(format!("'{}' is not a joint number 1..n", j.trim())))?;
                        if j == 0 {
                            return Err(bad("joints are numbered from 1".into()));
                        }
                        if pairs.iter().any(|(k, _)| *k == j) {
                            return Err(bad(format!("joint {j} is locked twice")));
                        }
                        pairs.push((j, number(v, "locked value").map_err(&bad)?));
                    }
                    Ok(FailureSpec::LockedJoints(pairs))
                } else {
                    let values = items
                        .iter()
                        .map(|s| {
                            if *s == "-" {
                                Ok(None)
                            } else {
                                number(s, "locked value").map(Some).map_err(&bad)
                            }
                        })
                        .collect::<Result<Vec<Option<f64>>>>()?;
                    if values.iter().all(Option::is_none) {
                        return Err(bad("locks no joint (every entry is -)".into()));
                    }
                    Ok(FailureSpec::Locked(values))
                }
            }
            "free-swinging" | "free_swinging" => match args {
                None => Ok(FailureSpec::FreeSwinging(None)),
                Some(j) => {
                    let j: usize = j.parse().map_err(|_| bad(format!("'{j}' is not a joint number 1..n")))?;
                    if j == 0 {
                        return Err(bad("joints are numbered from 1".into()));
                    }
                    Ok(FailureSpec::FreeSwinging(Some(j)))
                }
            },
            "" => Err(bad("empty spec".into())),
            other => Err(bad(format!("unknown failure model '{other}'"))),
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
        Ok(match self {
            FailureSpec::CalibrationUniform(b) => Box::new(Calibration::uniform(n, *b)?),
            FailureSpec::Calibration(bounds) => {
                if bounds.len() != n {
                    return Err(FailuresError::WrongLength {
                        what: "calibration bounds",
                        expected: n,
                        got: bounds.len(),
                    });
                }
                Box::new(Calibration::new(bounds.clone())?)
            }
            FailureSpec::LockedJoints(pairs) => {
                let mut locked = vec![None; n];
                for &(j, v) in pairs {
                    check_joint(j, n)?;
                    locked[j - 1] = Some(v);
                }
                Box::new(Locked::new(locked)?)
            }
            FailureSpec::Locked(values) => {
                if values.len() != n {
                    return Err(FailuresError::WrongLength {
                        what: "locked values",
                        expected: n,
                        got: values.len(),
                    });
                }
                Box::new(Locked::new(values.clone())?)
            }
            FailureSpec::FreeSwinging(joint) => {
                let model = FreeSwinging::from_robot(robot)?;
                Box::new(match joint {
                    Some(j) => model.only(*j)?,
                    None => model,
                })
            }
        })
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
    FailureSpec::parse(spec)?.build(robot)
}

/// A finite decimal number, or a message saying why `text` is not one.
fn number(text: &str, what: &str) -> std::result::Result<f64, String> {
    let t = text.trim();
    let v: f64 = t.parse().map_err(|_| format!("{what} '{t}' is not a number"))?;
    if !v.is_finite() {
        return Err(format!("{what} '{t}' is not finite"));
    }
    Ok(v)
}
