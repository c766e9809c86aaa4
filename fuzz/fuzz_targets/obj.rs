#![no_main]
//! Fuzz target `obj`: see `faultline_fuzz_targets::obj` (crates/fuzz-targets/src/lib.rs).
libfuzzer_sys::fuzz_target!(|data: &[u8]| faultline_fuzz_targets::obj(data));
