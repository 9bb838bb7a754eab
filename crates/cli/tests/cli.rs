//! The `manikin` command as a user meets it: help on every subcommand, and hostile input answered with a
//! non-zero exit code and one clear line, never a panic.

use std::path::PathBuf;
use std::process::{Command, Output};

fn manikin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_manikin"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("manikin_cli_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Fails unless `out` is a clean refusal: exit code 1, one `error:` line naming `needle`, no panic.
fn refused(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "one line expected: {err}");
    assert!(
        lines[0].starts_with("error: ") && lines[0].contains(needle),
        "{err}"
    );
}

#[test]
fn every_subcommand_has_help() {
    let top = manikin(&["--help"]);
    assert!(top.status.success());
    let text = String::from_utf8_lossy(&top.stdout);
    let subcommands = [
        "avatar",
        "retarget",
        "smplx",
        "fit",
        "train-back",
        "eval-back",
        "make-body",
    ];
    for sub in subcommands {
        assert!(text.contains(sub), "{sub} missing from:\n{text}");
        let help = manikin(&[sub, "--help"]);
        assert!(help.status.success(), "{sub} --help");
        assert!(
            String::from_utf8_lossy(&help.stdout).contains("--"),
            "{sub}"
        );
    }
    // Unknown options are clap's business: exit code 2 and a usage line.
    let bad = manikin(&["avatar", "--no-such-option"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn hostile_files_get_one_clear_line() {
    let dir = scratch("hostile");
    let missing = dir.join("missing.png");
    refused(
        &manikin(&[
            "avatar",
            "--front",
            missing.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]),
        "missing.png",
    );
    let garbage = dir.join("garbage.png");
    std::fs::write(&garbage, b"this is not a PNG").unwrap();
    refused(
        &manikin(&[
            "avatar",
            "--front",
            garbage.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]),
        "garbage.png",
    );
    let bvh = dir.join("broken.bvh");
    std::fs::write(&bvh, "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n").unwrap();
    let glb = dir.join("out.glb");
    refused(
        &manikin(&[
            "retarget",
            "--bvh",
            bvh.to_str().unwrap(),
            "--out",
            glb.to_str().unwrap(),
        ]),
        "broken.bvh",
    );
    assert!(!glb.exists(), "nothing written on failure");
    let npz = dir.join("params.npz");
    std::fs::write(&npz, b"PK\x03\x04 truncated").unwrap();
    refused(
        &manikin(&[
            "smplx",
            "--params",
            npz.to_str().unwrap(),
            "--out",
            dir.join("o.npz").to_str().unwrap(),
        ]),
        "params.npz",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_unknown_backend_is_named() {
    refused(
        &manikin(&["avatar", "--backend", "tpu", "--no-pictures"]),
        "tpu",
    );
}
