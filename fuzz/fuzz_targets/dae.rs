#![no_main]
//! Fuzz target `dae`: see `faultline_fuzz_targets::dae` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::dae(data));
