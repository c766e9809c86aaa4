//! `faultline` for Python (module `faultline._faultline`; the Python package re-exports it).
//!
//! - [`robot`]: `Robot` — load a URDF or D-H file; frames, moments, joint errors, the
//!   paper's measures and gradients, settle, IK, optimize, self-motion.
//! - [`clearance`]: `Robot.clearance` — failure motions against a scene of obstacles.
//! - [`results`]: the read-only result objects (numpy arrays inside).
//! - [`map`]: workspace failure-tolerance maps (`map_points`, CSV and Parquet files).
//! - [`view`]: `View` — the 3-D page of `faultline view` (Jupyter, `.save`).
//! - [`errors`]: the exception classes and the mapping from every crate's error.
//! - [`convert`]: numpy in and out without copying results, argument parsing.
//!
//! The work goes through the `faultline` crate's application layer (specs, costs, tasks,
//! measures, resolvers, maps and their cost keys), the one the command line uses too: the
//! modules here convert arguments and results and map errors onto exception classes.
//!
//! Equation numbers are those of English & Maciejewski (2000).
#![forbid(unsafe_code)]

pub mod clearance;
pub mod convert;
pub mod errors;
pub mod map;
pub mod results;
pub mod robot;
pub mod view;

use pyo3::prelude::*;

/// The extension module.
#[pymodule]
fn _faultline(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<robot::Robot>()?;
    m.add_class::<results::Frames>()?;
    m.add_class::<results::Moments>()?;
    m.add_class::<results::Settle>()?;
    m.add_class::<results::IkSolution>()?;
    m.add_class::<results::Optimum>()?;
    m.add_class::<results::LoopPoint>()?;
    m.add_class::<results::Loop>()?;
    m.add_class::<results::SelfMotion>()?;
    m.add_class::<view::View>()?;
    map::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
