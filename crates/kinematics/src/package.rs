//! Resolution of mesh file names in robot descriptions (to be written).

use std::path::PathBuf;

/// Resolves `package://NAME/...` and relative mesh file names to paths.
#[derive(Debug, Clone, Default)]
pub struct PackageResolver {
    /// Folders searched for packages, in order.
    pub search: Vec<PathBuf>,
}
