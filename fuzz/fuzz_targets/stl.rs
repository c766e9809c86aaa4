#![no_main]
//! Fuzz target `stl`: see `faultline_fuzz_targets::stl` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::stl(data));
