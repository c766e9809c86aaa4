#![no_main]
//! Fuzz target `scene_toml`: see `faultline_fuzz_targets::scene_toml` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::scene_toml(data));
