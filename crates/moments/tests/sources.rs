//! Tests of `src/sources/`: each source against closed forms and quasi-Monte-Carlo.

#[path = "../common/mod.rs"]
mod common;

mod capsule;
mod cuboid;
mod curve;
mod cylinder;
mod points;
mod primitive;
mod solid;
mod sphere;
mod surface;
