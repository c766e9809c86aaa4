#![no_main]
//! Fuzz target `failure_spec`: see `faultline_fuzz::failure_spec` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::failure_spec(data));
