#![no_main]
//! Fuzz target `stl`: see `faultline_fuzz::stl` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::stl(data));
