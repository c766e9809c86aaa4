#![no_main]
//! Fuzz target `failure_spec`: see `faultline_fuzz_targets::failure_spec` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::failure_spec(data));
