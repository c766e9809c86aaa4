#![no_main]
//! Fuzz target `measure`: see `faultline_fuzz::measure` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::measure(data));
