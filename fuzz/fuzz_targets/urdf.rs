#![no_main]
//! Fuzz target `urdf`: see `faultline_fuzz::urdf` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::urdf(data));
