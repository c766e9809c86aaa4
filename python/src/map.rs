//! Workspace failure-tolerance maps (filled in once `faultline-maps` lands).

use pyo3::prelude::*;

/// Adds the map functions to the module.
pub fn register(_m: &Bound<'_, PyModule>) -> PyResult<()> {
    Ok(())
}
