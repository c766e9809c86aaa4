#![no_main]
//! Fuzz target `dh_toml`: see `faultline_fuzz::dh_toml` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::dh_toml(data));
