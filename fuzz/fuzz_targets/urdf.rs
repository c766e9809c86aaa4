#![no_main]
//! Fuzz target `urdf`: see `faultline_fuzz_targets::urdf` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::urdf(data));
