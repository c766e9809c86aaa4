#![no_main]
//! Fuzz target `dae`: see `faultline_fuzz::dae` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::dae(data));
