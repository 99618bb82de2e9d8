//! Helpers shared by the integration tests: run the `swing` binary, read its CSV output.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `swing` with `args`.
pub fn swing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swing"))
        .args(args)
        .output()
        .expect("the swing binary runs")
}

/// stdout, stderr as text.
pub fn text(out: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A CSV file's header and rows (comment lines skipped).
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header = r.headers().unwrap().iter().map(str::to_owned).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(str::to_owned).collect())
        .collect();
    (header, rows)
}

/// Every file under `dir`, relative, sorted.
pub fn files(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    out.sort();
    out
}

/// Runs `swing COMMAND FLAG DIR/NAME --out DIR/out` with the file `name` holding `content`: the exit
/// code, stderr, and every file written under `DIR/out`.
pub fn run_on_file(
    command: &str,
    flag: &str,
    name: &str,
    content: &str,
) -> (Option<i32>, String, Vec<String>) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join(name);
    std::fs::write(&file, content).unwrap();
    let out_dir = dir.path().join("out");
    let out = swing(&[
        command,
        flag,
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    (out.status.code(), text(&out).1, files(&out_dir))
}

/// The thesis swing's synthetic capture (swing-core's synthesiser, default options) written as the
/// C3D file `dir/name`.
pub fn thesis_capture_c3d(dir: &Path, name: &str) -> PathBuf {
    let thesis = swing_core::Swing::lin_2004();
    let path = dir.join(name);
    swing_core::capture::synthesize(
        thesis.motion(),
        thesis.model().links(),
        &swing_core::capture::SynthesisOptions::default(),
    )
    .expect("the thesis swing synthesises")
    .write_c3d(&path)
    .expect("the synthetic capture is written");
    path
}
