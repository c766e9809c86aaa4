#![no_main]
//! Fuzz target `measure`: see `faultline_fuzz_targets::measure` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::measure(data));
