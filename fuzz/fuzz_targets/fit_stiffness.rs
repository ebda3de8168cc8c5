//! libFuzzer target: the Appendix B fit `fit::fit_stiffness` on arbitrary
//! samples and radii.
#![no_main]

use libfuzzer_sys::fuzz_target;
use softgrasp_model::fit::Sample;

#[path = "../../crates/softgrasp-model/tests/fuzz_support/mod.rs"]
mod fuzz_support;

fuzz_target!(|input: (Vec<[f64; 5]>, f64)| {
    let (rows, radius) = input;
    let samples: Vec<Sample> = rows
        .iter()
        .map(|r| Sample {
            delta_r: r[0],
            phi: r[1],
            delta_phi: r[2],
            f_r: r[3],
            f_phi: r[4],
        })
        .collect();
    if let Err(broken) = fuzz_support::check_fit(&samples, radius) {
        panic!("{broken}");
    }
});
