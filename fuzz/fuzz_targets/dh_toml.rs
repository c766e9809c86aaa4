#![no_main]
//! Fuzz target `dh_toml`: see `faultline_fuzz_targets::dh_toml` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::dh_toml(data));
