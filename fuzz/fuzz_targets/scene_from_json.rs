//! libFuzzer target: `Scene::from_json` and every model entry point behind
//! it, with the invariants of `crates/softgrasp-model/tests/fuzz_support`.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../crates/softgrasp-model/tests/fuzz_support/mod.rs"]
mod fuzz_support;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Err(broken) = fuzz_support::check_scene_text(text) {
            panic!("{broken}");
        }
    }
});
