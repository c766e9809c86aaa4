#![no_main]
//! Fuzz target `configuration`: see `faultline_fuzz::configuration` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::configuration(data));
