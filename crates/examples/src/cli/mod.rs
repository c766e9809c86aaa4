//! One module per `faultline` command; each returns the text to print.

pub mod bench;
pub mod clearance;
pub mod clearance_study;
pub mod common;
pub mod cost;
pub mod finite;
pub mod format;
pub mod frames;
pub mod ik;
pub mod map;
pub mod measure;
pub mod moments;
pub mod optimize;
pub mod paper;
pub mod plot;
pub mod self_motion;
pub mod settle;
pub mod track;
pub mod view;
