//! Shared helpers and proptest strategies for the workspace tests.
