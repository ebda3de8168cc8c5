//! Helpers shared by the root package's integration tests: running the
//! `softgrasp` binary, scratch files, and the precision of the engine's
//! `Real`.

// Each test crate includes this module and uses only some of it.
#![allow(dead_code)]

use rapier_softfinger::rapier::math::Real;
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `softgrasp` binary the tests run: the one named by the environment
/// variable `SOFTGRASP_BIN` when it is set (to run this suite against
/// another build, such as an earlier release, and see which behaviours it
/// lacks), else this package's own.
pub fn binary() -> PathBuf {
    std::env::var_os("SOFTGRASP_BIN").map_or_else(
        || PathBuf::from(env!("CARGO_BIN_EXE_softgrasp")),
        PathBuf::from,
    )
}

/// Runs the `softgrasp` binary with `args`.
pub fn softgrasp<S: AsRef<OsStr>>(args: &[S]) -> Output {
    Command::new(binary())
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Runs the `softgrasp` binary with `args` in the directory `dir`.
pub fn softgrasp_in<S: AsRef<OsStr>>(dir: &Path, args: &[S]) -> Output {
    Command::new(binary())
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// The standard output of a run that must have succeeded.
pub fn success_stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).expect("utf-8")
}

/// The directory `name` under the tests' scratch directory, created.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Writes `bytes` to the file `file` in [`scratch_dir`] `dir`.
///
/// Written beside under a name of this thread's own and renamed into place,
/// so that tests running in parallel that write the same file never read it
/// half written.
pub fn scratch_file(dir: &str, file: &str, bytes: &[u8]) -> PathBuf {
    let p = scratch_dir(dir).join(file);
    let thread = format!("{:?}", std::thread::current().id());
    let part: String = thread.chars().filter(char::is_ascii_alphanumeric).collect();
    let tmp = scratch_dir(dir).join(format!(".{file}.{}.{part}", std::process::id()));
    std::fs::write(&tmp, bytes).expect("scratch file");
    std::fs::rename(&tmp, &p).expect("scratch file in place");
    p
}

/// f32 or f64 engine.
pub fn engine_is_f64() -> bool {
    std::mem::size_of::<Real>() == 8
}

/// Machine epsilon of the engine's `Real` (one ulp at 1).
pub fn real_epsilon() -> f64 {
    if engine_is_f64() {
        f64::EPSILON
    } else {
        f64::from(f32::EPSILON)
    }
}

/// Unit roundoff of the engine's `Real`: half an ulp at 1.
pub fn unit_roundoff() -> f64 {
    real_epsilon() / 2.0
}

/// A world scalar as `f64`.
#[allow(clippy::useless_conversion)]
pub fn to_f64(x: Real) -> f64 {
    x.into()
}

/// An `f64` as a world scalar.
#[allow(clippy::unnecessary_cast)]
pub fn real(x: f64) -> Real {
    x as Real
}
