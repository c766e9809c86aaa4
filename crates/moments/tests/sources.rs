//! Tests of `src/sources/`: each source against closed forms and quasi-Monte-Carlo, one
//! file per source under `tests/sources/`, mirroring `src/sources/`.

mod common;

mod sources {
    mod capsule;
    mod cuboid;
    mod curve;
    mod cylinder;
    mod points;
    mod primitive;
    mod solid;
    mod sphere;
    mod surface;
}
