#![no_main]
//! Fuzz target `configuration`: see `faultline_fuzz_targets::configuration` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::configuration(data));
