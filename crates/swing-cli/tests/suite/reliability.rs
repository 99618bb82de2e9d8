//! Issue 24's reliability rules through the binary: every setting takes effect or is refused; bad
//! input exits 2 with one readable line (names, not debug text; long values cut); output paths that
//! cannot hold the outputs are bad input; a kinematics file may end in a comment without a newline;
//! no `-0.0` in a straight shot's summary.
use crate::common;

use common::{files, swing, text, thesis_capture_c3d};
use std::path::Path;

/// A torque file that sets its start (the thesis' top of the backswing, β = α − 180° + wrist cock)
/// and βf and has no coordinate follow the sine law: no key of the sine law is read.
const SELF_CONTAINED: &str = "space = \"joint\"\nbeta_f_deg = 0\n[start]\npsi_deg = 0\nalpha_deg = -135\nbeta_deg = -225\ngamma_deg = 0\n[drive.hub]\ntype = \"hill\"\n[drive.shoulder]\ntype = \"hill\"\n[prescribe]\ngamma = \"held\"\n";
/// The same drives from the swing's own start and βf.
const FROM_THE_SWING: &str = "space = \"joint\"\n[drive.hub]\ntype = \"hill\"\n[drive.shoulder]\ntype = \"hill\"\n[prescribe]\ngamma = \"held\"\n";

fn simulate(dir: &Path, torques: &str, extra: &[&str]) -> (Option<i32>, String, String) {
    let torque_path = dir.join("t.toml");
    std::fs::write(&torque_path, torques).unwrap();
    let out = dir.join("out");
    let _ = std::fs::remove_dir_all(&out);
    let args = [
        &[
            "simulate",
            "--torques",
            torque_path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ][..],
        extra,
    ]
    .concat();
    let run = swing(&args);
    let (_, err) = text(&run);
    let series = std::fs::read_to_string(out.join("timeseries.csv")).unwrap_or_default();
    (run.status.code(), err, series)
}

/// Every key of the prescribed motion, for `swing simulate`: each one either changes the simulated
/// swing or is refused — never accepted and ignored.
#[test]
fn every_motion_key_changes_a_simulation_or_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for torques in [SELF_CONTAINED, FROM_THE_SWING] {
        let (code, err, baseline) = simulate(dir.path(), torques, &[]);
        assert_eq!(code, Some(0), "{err}");
        for p in swing_core::inputs::params().filter(|p| p.role == swing_core::inputs::Role::Motion)
        {
            let value = p.effective(
                &swing_core::inputs::SwingInputs::default(),
                &swing_core::Swing::lin_2004(),
            );
            // A nearby value within every key's rules (times stay positive, fractions below 1).
            let changed = if value == 0.0 { 1.0 } else { value * 0.97 };
            let set = format!("{}={changed}", p.key);
            let (code, err, series) = simulate(dir.path(), torques, &["--set", &set]);
            match code {
                Some(0) => assert_ne!(
                    series, baseline,
                    "--set {set} was accepted but changed nothing (torque file {torques:?})"
                ),
                Some(2) => assert!(
                    err.contains("would be ignored") || err.contains(p.key),
                    "--set {set} refused without naming why: {err}"
                ),
                other => panic!("--set {set}: exit {other:?}: {err}"),
            }
        }
    }
    // The audit's cases, by name.
    let (code, err, _) = simulate(dir.path(), SELF_CONTAINED, &["--set", "psi_f=120"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("psi_f would be ignored"), "{err}");
    let (code, err, _) = simulate(dir.path(), SELF_CONTAINED, &["--set", "psi_0=-10"]);
    assert_eq!(code, Some(2), "the file sets its start: {err}");
}

fn refused(args: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let args = [args, &["--out", out.to_str().unwrap()][..]].concat();
    let run = swing(&args);
    let (_, err) = text(&run);
    assert_eq!(run.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected {needle:?} in {err}"
    );
    assert!(!out.exists(), "{args:?} wrote on failure");
}

#[test]
fn settings_a_command_would_ignore_are_refused() {
    refused(&["optimize", "--set", "tr=0.2"], "tr would be ignored");
    refused(
        &["optimize", "--set", "psi_f=100"],
        "psi_f would be ignored",
    );
    refused(
        &["optimize", "--set", "beta_f=10"],
        "beta_f would be ignored",
    );
    refused(
        &["study", "moments", "--psi-f", "100"],
        "--psi-f would be ignored",
    );
    refused(
        &["study", "moments", "--hub-max-velocity", "25"],
        "--hub-max-velocity would be ignored",
    );
    refused(
        &["sweep", "--tr", "0.15", "--vary", "tr=0.1:0.2:0.05"],
        "--vary tr=",
    );
    refused(
        &["sweep", "--set", "tr=0.15", "--vary", "tr=0.1:0.2:0.05"],
        "--vary tr=",
    );
}

#[test]
fn list_flags_are_capped_and_take_negative_values() {
    let many = vec!["100"; 30].join(",");
    refused(
        &["study", "shoulder-rom", "--psi-f", &many],
        "at most 20 values",
    );
    // `-10,20` is a list, not the flag `-1`: refused for its value (ψf outside the shoulder's range
    // or accepted), never as an unknown argument.
    let dir = tempfile::tempdir().unwrap();
    let run = swing(&[
        "study",
        "shoulder-rom",
        "--psi-f",
        "-10,20",
        "--samples",
        "101",
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    let (_, err) = text(&run);
    assert!(!err.contains("unexpected argument"), "{err}");
    assert!(matches!(run.status.code(), Some(0 | 2)), "{err}");
}

#[test]
fn bad_input_is_exit_2_with_a_readable_line() {
    // Names of the missing arguments, not just "(see --help)".
    let run = swing(&["capture"]);
    let (_, err) = text(&run);
    assert_eq!(run.status.code(), Some(2));
    assert!(err.contains("<FILE.c3d"), "{err}");
    // A 100 kB argument is not echoed back whole.
    let long = "x".repeat(100_000);
    let run = swing(&["run", "--head", &long]);
    let (_, err) = text(&run);
    assert_eq!(run.status.code(), Some(2));
    assert!(err.len() < 2_000, "{} bytes of message", err.len());
    // A 300-digit number is printed with six significant digits.
    let tiny = format!("0.{}1", "0".repeat(300));
    let dir = tempfile::tempdir().unwrap();
    let kinematics =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/data/sine_swing_noisy.csv");
    let run = swing(&[
        "inverse",
        "--kinematics",
        kinematics.to_str().unwrap(),
        "--smoothing",
        &tiny,
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    let (_, err) = text(&run);
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(err.len() < 300 && err.contains("1e-301"), "{err}");
    // A Butterworth cut-off that leaves no finite filter: bad input, not a machine failure.
    let capture = thesis_capture_c3d(dir.path(), "c.c3d");
    refused(
        &[
            "capture",
            capture.to_str().unwrap(),
            "--smoothing",
            "butterworth=1e-8",
        ],
        "at least 1 Hz",
    );
}

#[test]
fn help_to_a_full_stdout_says_so() {
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_swing"))
        .arg("--help")
        .stdout(std::fs::File::create("/dev/full").unwrap())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{err}");
    assert!(
        err.starts_with("error: cannot write to standard output"),
        "{err:?}"
    );
}

#[test]
fn an_output_path_that_cannot_hold_the_outputs_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join("dangling");
    std::os::unix::fs::symlink(dir.path().join("missing"), &link).unwrap();
    let run = swing(&["run", "--samples", "11", "--out", link.to_str().unwrap()]);
    let (_, err) = text(&run);
    assert_eq!(run.status.code(), Some(2), "{err}");
    assert!(err.contains("symbolic link to a missing target"), "{err}");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let run = swing(&["run", "--samples", "11", "--out", file.to_str().unwrap()]);
    assert_eq!(run.status.code(), Some(2), "{}", text(&run).1);
}

#[test]
fn a_kinematics_file_may_end_in_a_comment_without_a_newline() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("t_s,psi_deg,alpha_deg,beta_deg,gamma_deg\n");
    for i in 0..8 {
        let t = i as f64 * 0.03;
        csv += &format!("{t},{},{},{},0\n", 10.0 * t, 20.0 * t, 30.0 * t);
    }
    csv += "# end of the capture";
    let path = dir.path().join("k.csv");
    std::fs::write(&path, csv).unwrap();
    let out = dir.path().join("o");
    let run = swing(&[
        "inverse",
        "--kinematics",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", text(&run).1);
    assert!(files(&out).contains(&"timeseries.csv".to_owned()));
}

#[test]
fn a_straight_shot_prints_no_negative_zero() {
    let dir = tempfile::tempdir().unwrap();
    let run = swing(&[
        "launch",
        "--ball-speed",
        "70",
        "--launch-angle",
        "12",
        "--spin",
        "2500",
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    let (out, err) = text(&run);
    assert!(run.status.success(), "{err}");
    for line in out.lines() {
        let cells: Vec<&str> = line.split_whitespace().collect();
        assert!(
            !cells.iter().any(|c| {
                c.strip_prefix('-')
                    .is_some_and(|r| !r.is_empty() && r.chars().all(|ch| ch == '0' || ch == '.'))
            }),
            "negative zero in {line:?}"
        );
    }
}

/// `swing run --print-config --set KEY=V` for every numeric key: the printed file reads back, and
/// printing from it gives the same file (so every key round-trips, `tr_fraction` included).
#[test]
fn print_config_round_trips_for_every_key() {
    let dir = tempfile::tempdir().unwrap();
    let swing_default = swing_core::Swing::lin_2004();
    for p in swing_core::inputs::params() {
        let value = p.effective(&swing_core::inputs::SwingInputs::default(), &swing_default);
        let changed = match p.key {
            // Unset by default (gravity off): a value that switches it on within its rules.
            "g" => 9.81,
            "plane_angle" => 60.0,
            "tr_fraction" => 0.5,
            _ if value == 0.0 => 0.5,
            _ => value * 0.97,
        };
        let mut args = vec!["run".to_owned(), "--print-config".to_owned()];
        if p.key == "plane_angle" {
            args.extend(["--set".into(), "g=9.81".into()]);
        }
        args.extend(["--set".into(), format!("{}={changed}", p.key)]);
        let printed = swing(&args.iter().map(String::as_str).collect::<Vec<_>>());
        let (first, err) = text(&printed);
        if printed.status.code() == Some(2) {
            // A value the model refuses here (e.g. a start angle past a limit) proves nothing.
            continue;
        }
        assert!(printed.status.success(), "--set {}={changed}: {err}", p.key);
        let path = dir.path().join("c.toml");
        std::fs::write(&path, &first).unwrap();
        let again = swing(&["run", "--print-config", "--config", path.to_str().unwrap()]);
        let (second, err) = text(&again);
        assert!(
            again.status.success(),
            "the printed config of --set {}={changed} does not read back: {err}",
            p.key
        );
        assert_eq!(
            first, second,
            "--set {}={changed} does not round-trip",
            p.key
        );
    }
}

#[test]
fn a_kinematics_file_beyond_the_row_cap_is_refused_before_the_fit() {
    let dir = tempfile::tempdir().unwrap();
    let mut csv = String::from("t_s,psi_deg,alpha_deg,beta_deg,gamma_deg\n");
    for i in 0..100_001 {
        csv += &format!("{},0,0,0,0\n", i as f64 * 1e-5);
    }
    let path = dir.path().join("k.csv");
    std::fs::write(&path, csv).unwrap();
    let started = std::time::Instant::now();
    refused(
        &["inverse", "--kinematics", path.to_str().unwrap()],
        "more than 100000 data rows",
    );
    let seconds = started.elapsed().as_secs_f64();
    assert!(
        seconds < 20.0,
        "the refusal took {seconds} s: it must come before the fit"
    );
}

#[test]
fn print_launch_config_refuses_inputs_it_would_ignore() {
    refused(
        &[
            "launch",
            "--print-launch-config",
            "--ball-speed",
            "70",
            "--launch-config",
            "missing.toml",
        ],
        "would be ignored",
    );
    let alone = swing(&["launch", "--print-launch-config"]);
    assert!(alone.status.success(), "{}", text(&alone).1);
}

#[test]
fn a_full_stdout_writes_no_output_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_swing"))
        .args(["run", "--samples", "11", "--json", "--out"])
        .arg(&out)
        .stdout(std::fs::File::create("/dev/full").unwrap())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{err}");
    assert!(
        !out.exists(),
        "the outputs were written although the command failed: {err}"
    );
}

#[test]
fn gravity_on_a_replica_that_has_it_already_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let capture = thesis_capture_c3d(dir.path(), "c.c3d");
    refused(
        &[
            "optimize",
            "--replica",
            capture.to_str().unwrap(),
            "--gravity",
        ],
        "--gravity would be ignored",
    );
}

#[test]
fn a_seed_without_draws_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let capture = thesis_capture_c3d(dir.path(), "c.c3d");
    refused(
        &[
            "capture",
            capture.to_str().unwrap(),
            "--uncertainty-draws",
            "0",
            "--seed",
            "7",
        ],
        "--seed would be ignored",
    );
}
