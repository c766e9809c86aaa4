#![no_main]
//! Fuzz target `obj`: see `faultline_fuzz::obj` (src/targets.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz::obj(data));
