//! Redundancy resolution: gradient projection, extended and augmented Jacobian (not built yet).
