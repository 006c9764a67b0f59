//! Running the built `ringstiff` binary in the command-line tests.
#![allow(dead_code)]

use serde_json::Value;
use std::process::Command;

/// Exit code, standard output and standard error of `ringstiff args...`.
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ringstiff"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// The one JSON object `ringstiff args...` prints; fails on a non-zero exit or a NaN.
pub fn json(args: &[&str]) -> Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    assert!(!out.contains("NaN") && !out.contains("null,\"z\""), "{out}");
    serde_json::from_str(&out).expect("one JSON object")
}

/// A JSON array of numbers.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}
