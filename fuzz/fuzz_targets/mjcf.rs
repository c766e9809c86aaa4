#![no_main]
//! Fuzz target `mjcf`: see `faultline_fuzz_targets::mjcf` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::mjcf(data));
