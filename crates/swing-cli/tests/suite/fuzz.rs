//! Hostile input, generated: flags, config files, torque files, kinematics CSVs, `swing launch`'s
//! ball flags and launch configs, `swing optimize`'s flags and motion-capture files (random bytes;
//! a valid synthetic C3D changed or cut at random offsets; random marker maps) built from the
//! grammar of each (known keys, unknown keys, every kind of value: huge, tiny, negative, NaN, ∞, text,
//! tables, arrays, BOMs, truncations) and run through the `swing` binary. Every run must
//!
//! - end by itself within its time limit, under a memory limit (`ulimit -v`),
//! - exit 0, 2 (bad input) or 3 (a search found no feasible swing) — never 1 (the machine failed:
//!   nothing here can fail the machine, so a 1 is a bug, such as a report whose audit fails), a panic
//!   (101) or a signal,
//! - on failure print exactly one line, `error: …` (after one `warning: …` line per tolerated defect of
//!   an input file), and leave the output directory as it was,
//! - on exit 3 end with one `error: no feasible swing found …` line, write the least-penalised swing
//!   whole with its summary's `feasible` row 0, so nobody reads it as an optimum,
//! - on success (and exit 3) write only finite numbers (no `NaN`/`inf` cell in any CSV).
//!
//! A C3D reader that panics — even where the capture pipeline catches it natively — prints the panic
//! to stderr besides the `error:` line and so fails the one-line rule: this probes that the guard in
//! front of `c3dio` refuses every such file first (in the browser a panic would abort the module).
//!
//! The families added by the audit of issue 24 check more than the exit: arrays where a table goes
//! in every config, torque and launch file are refused (exit 2); a C3D whose header and parameters
//! agree on a wrong frame rate or scale, or that holds a single-frame spike, is refused, never
//! analysed; a config path swapped between a regular file and a FIFO never blocks a run; a run
//! killed while it writes leaves only whole files, and its staging is removed by the next run;
//! concurrent writers to one directory all succeed and leave one run's files, not a mixture.
//!
//! `SWING_FUZZ_CASES=N` sets the cases per kind (default 48, which CI runs); a long run, e.g.
//! `SWING_FUZZ_CASES=5000 cargo test --release -p swing-cli --test suite fuzz:: -- --nocapture`, prints how
//! many inputs of each kind were tried and how each ended; `SWING_FUZZ_SHOW=1` prints every message.
//! Eleven kinds run N cases each (the eight of `run_kind`, arrays, impossible captures, the FIFO swap),
//! the kill and concurrency kinds N/8 and N/16 runs, and the infeasible search a fixed few: about
//! 11.19 N in all, so ≥ 10⁵ cases takes `SWING_FUZZ_CASES=9000` (100,687 cases).
use crate::common;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;
use std::sync::Mutex;

/// Wall-clock limit of one run, s: far above any input that passes the limits, far below a hang.
const TIME_LIMIT_S: u64 = 60;
/// Address-space limit of one run, KiB (4 GiB).
const MEMORY_LIMIT_KIB: u64 = 4 << 20;

fn cases() -> u32 {
    std::env::var("SWING_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48)
}

/// How the runs of each kind ended: (kind, exit code) → count.
static TALLY: Mutex<BTreeMap<(&str, i32), u32>> = Mutex::new(BTreeMap::new());

/// A value as text, of every kind a person or a script might type.
fn number_text() -> impl Strategy<Value = String> {
    prop_oneof![
        (-1000.0f64..1000.0).prop_map(|v| format!("{v}")),
        (-1.0f64..1.0).prop_map(|v| format!("{v}")),
        prop::sample::select(vec![
            "0", "-0", "1e308", "-1e308", "1e-320", "nan", "NaN", "inf", "-inf", "1e300", "0.3",
            "90", "-135", "110", "0.1", "2", "1e9", "-1", "",
        ])
        .prop_map(str::to_owned),
        "[0-9a-z.+-]{0,12}",
    ]
}

/// Keys of `swing run`: the real ones, near misses and nonsense.
fn run_key() -> impl Strategy<Value = String> {
    let mut keys: Vec<String> = swing_core::inputs::params()
        .map(|p| p.key.to_owned())
        .collect();
    keys.extend(["head", "convention", "psi_F", "spin", "links", "m9", ""].map(str::to_owned));
    prop::sample::select(keys)
}

/// One flag of `swing run` with a value.
fn run_flag() -> impl Strategy<Value = Vec<String>> {
    let flags: Vec<&str> = swing_core::inputs::params()
        .filter_map(|p| p.flag)
        .chain(["samples", "head", "convention", "g", "plane-angle", "bogus"])
        .collect();
    prop_oneof![
        (prop::sample::select(flags), number_text()).prop_map(|(f, v)| vec![format!("--{f}"), v]),
        (run_key(), number_text()).prop_map(|(k, v)| vec!["--set".into(), format!("{k}={v}")]),
        prop::sample::select(vec![
            "--gravity",
            "--no-gravity",
            "--json",
            "--print-config"
        ])
        .prop_map(|f| vec![f.to_owned()]),
        (prop::sample::select(vec!["350cc", "470cc-principal", "460cc", ""]))
            .prop_map(|h| vec!["--head".into(), h.to_owned()]),
    ]
}

/// A TOML or JSON value of any type.
fn config_value(json: bool) -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        number_text().prop_map(move |v| if v.is_empty() { "\"\"".into() } else { v }),
        "\"[a-z0-9 ]{0,8}\"",
        prop::sample::select(vec![
            "true",
            "false",
            "[]",
            "[1, 2]",
            "\"350cc\"",
            "\"physical\""
        ])
        .prop_map(str::to_owned),
    ];
    leaf.prop_map(move |v| {
        // JSON has no nan/inf literals: they become invalid documents, which is fine too.
        if json && v == "1979-05-27" {
            "0".into()
        } else {
            v
        }
    })
}

/// A config file: known and unknown keys at the top level and in the tables, in TOML or JSON.
fn config_file() -> impl Strategy<Value = (String, &'static str)> {
    let entries = prop::collection::vec((run_key(), config_value(false)), 0..8);
    let tables = prop::collection::vec(
        (
            prop::sample::select(vec!["links", "head_inertia", "start", "bogus"]),
            prop::collection::vec(
                (
                    prop::sample::select(vec!["m1", "L2", "d3", "I1", "i11", "i23", "ta", "zz"]),
                    config_value(false),
                ),
                0..4,
            ),
        ),
        0..3,
    );
    (entries, tables, any::<bool>(), any::<bool>()).prop_map(|(entries, tables, json, bom)| {
        let text = if json {
            let mut fields: Vec<String> = entries
                .iter()
                .map(|(k, v)| format!("\"{k}\": {v}"))
                .collect();
            for (t, inner) in &tables {
                let inner: Vec<String> =
                    inner.iter().map(|(k, v)| format!("\"{k}\": {v}")).collect();
                fields.push(format!("\"{t}\": {{{}}}", inner.join(", ")));
            }
            format!("{{{}}}", fields.join(", "))
        } else {
            let mut text: String = entries
                .iter()
                .map(|(k, v)| format!("{k} = {v}\n"))
                .collect();
            for (t, inner) in &tables {
                text += &format!("[{t}]\n");
                text.extend(inner.iter().map(|(k, v)| format!("{k} = {v}\n")));
            }
            text
        };
        let text = if bom { format!("\u{feff}{text}") } else { text };
        (text, if json { "c.json" } else { "c.toml" })
    })
}

/// One drive table of a torque file: mostly the fields of its type with plausible values, sometimes
/// a stray field, a wrong type or a bad value.
fn drive_table() -> impl Strategy<Value = String> {
    let value =
        prop_oneof![4 => (0.0f64..200.0).prop_map(|v| format!("{v}")), 1 => config_value(false)];
    let hill_field = prop::sample::select(vec![
        "max_torque_N_m",
        "max_velocity_rad_per_s",
        "shape",
        "activation_time_s",
        "onset_s",
    ]);
    let hill = prop::collection::vec((hill_field, value.clone()), 0..4).prop_map(|fields| {
        let mut text = "type = \"hill\"\n".to_owned();
        let mut seen = Vec::new();
        for (k, v) in fields {
            if !seen.contains(&k) {
                text += &format!("{k} = {v}\n");
                seen.push(k);
            }
        }
        text
    });
    let constant = value
        .clone()
        .prop_map(|v| format!("type = \"constant\"\ntorque_N_m = {v}\n"));
    let table = prop::sample::select(vec![
        "t_s = [0.0, 0.1, 0.2]\ntorque_N_m = [0.0, 50.0, 0.0]\n",
        "t_s = [0.0, 0.1]\ntorque_N_m = [0.0, 50.0, 0.0]\n",
        "t_s = [0.2, 0.1, 0.3]\ntorque_N_m = [1, 2, 3]\n",
        "file = \"/dev/zero\"\n",
        "file = \"missing.csv\"\n",
    ])
    .prop_map(|fields| format!("type = \"table\"\n{fields}"));
    let generator_field = prop::sample::select(vec![
        "max_torque_N_m",
        "max_velocity_rad_per_s",
        "curvature",
        "eccentric_plateau",
        "eccentric_slope_ratio",
        "onset_s",
        "rise_s",
        "activation",
        "sense",
    ]);
    let generator_value = prop_oneof![
        3 => value.clone(),
        1 => prop::sample::select(vec!["\"exponential\"", "\"smooth\"", "\"linear\"", "\"negative\"", "\"positive\"", "\"up\""])
            .prop_map(str::to_owned),
    ];
    let generator =
        prop::collection::vec((generator_field, generator_value), 0..5).prop_map(|fields| {
            let mut text = "type = \"generator\"\n".to_owned();
            let mut seen = Vec::new();
            for (k, v) in fields {
                if !seen.contains(&k) {
                    text += &format!("{k} = {v}\n");
                    seen.push(k);
                }
            }
            text
        });
    let stray = (
        prop::sample::select(vec!["off", "spring", "hill", "generator"]),
        run_key(),
        config_value(false),
    )
        .prop_map(|(kind, k, v)| format!("type = \"{kind}\"\n{k} = {v}\n"));
    prop_oneof![3 => hill, 3 => generator, 1 => constant, 1 => table, 1 => stray, 1 => Just("type = \"off\"\n".to_owned())]
}

/// A torque file: the example's structure with random drives, release and integrator settings.
fn torque_file() -> impl Strategy<Value = String> {
    let drive = (
        prop::sample::select(vec![
            "hub", "shoulder", "wrist", "hub", "shoulder", "psi", "elbow",
        ]),
        drive_table(),
    );
    let integrator = prop::collection::vec(
        (
            prop::sample::select(vec![
                "relative_tolerance",
                "absolute_tolerance",
                "time_limit_s",
                "min_step_s",
                "max_step_s",
                "output_step_s",
            ]),
            prop_oneof![
                prop::sample::select(vec!["1e-6", "1e-9", "0.5", "2", "1e-4", "1e-3", "0.01"])
                    .prop_map(str::to_owned),
                number_text()
            ],
        ),
        0..3,
    );
    let release = prop::option::of(prop_oneof![
        Just("\"natural\"".to_owned()),
        (0.0f64..0.5).prop_map(|v| format!("{v}")),
        config_value(false),
    ]);
    let passive = prop::option::of(prop::collection::vec(
        (
            prop::sample::select(vec![
                "lower_deg",
                "upper_deg",
                "scale_N_m",
                "exponent_per_rad",
                "damping_N_m_s_per_rad",
                "stiffness",
            ]),
            prop_oneof![
                prop::sample::select(vec!["-100", "20", "2", "20", "0", "1e3", "-1"])
                    .prop_map(str::to_owned),
                number_text()
            ],
        ),
        0..4,
    ));
    (
        prop::sample::select(vec!["joint", "joint", "joint", "generalized", "polar"]),
        prop::collection::vec(drive, 0..4),
        integrator,
        release,
        passive,
    )
        .prop_map(|(space, drives, integrator, release, passive)| {
            let mut text = format!("space = \"{space}\"\n");
            let mut seen = Vec::new();
            for (key, table) in drives {
                if !seen.contains(&key) {
                    text += &format!("[drive.{key}]\n{table}");
                    seen.push(key);
                }
            }
            if let Some(r) = release {
                text += &format!("[wrist_stop]\nrelease = {r}\n");
            }
            if let Some(fields) = passive {
                text += "[passive_wrist]\n";
                let mut seen = Vec::new();
                for (k, v) in fields.iter().filter(|(_, v)| !v.is_empty()) {
                    if !seen.contains(k) {
                        text += &format!("{k} = {v}\n");
                        seen.push(*k);
                    }
                }
            }
            text += "[integrator]\n";
            let mut seen = Vec::new();
            for (k, v) in integrator.iter().filter(|(_, v)| !v.is_empty()) {
                if !seen.contains(k) {
                    text += &format!("{k} = {v}\n");
                    seen.push(*k);
                }
            }
            text
        })
}

/// A kinematics CSV: mostly well formed (the accepted header, plausible angles, increasing times)
/// with random damage, sometimes a random header and random cells.
fn kinematics_file() -> impl Strategy<Value = String> {
    let column = prop::sample::select(vec![
        "t_s",
        "psi_deg",
        "alpha_deg",
        "beta_deg",
        "gamma_deg",
        "psi_rad",
        "alpha_rad",
        "beta_rad",
        "gamma_rad",
        "x",
    ]);
    let random_header = prop::collection::vec(column, 0..7).prop_map(|h| h.join(","));
    let header = prop_oneof![
        3 => Just("t_s,psi_deg,alpha_deg,beta_deg,gamma_deg".to_owned()),
        1 => Just("t_s,psi_rad,alpha_rad,beta_rad,gamma_rad".to_owned()),
        1 => random_header,
    ];
    let plausible = (-400.0f64..400.0).prop_map(|v| format!("{v}"));
    let damage = prop::option::weighted(0.4, (0usize..60, 0usize..5, number_text()));
    (
        header,
        prop::collection::vec(prop::collection::vec(plausible, 4), 0..60),
        prop::sample::select(vec![1e-7, 0.002, 0.002, 0.01, 1.0]),
        damage,
    )
        .prop_map(|(header, rows, step, damage)| {
            let mut text = header + "\n";
            for (i, row) in rows.iter().enumerate() {
                let mut cells = vec![format!("{}", step * i as f64)];
                cells.extend(row.iter().cloned());
                if let Some((at, column, cell)) = &damage {
                    if *at == i {
                        cells[*column] = cell.clone();
                    }
                }
                text += &(cells.join(",") + "\n");
            }
            text
        })
}

/// Runs `swing args…` under the time and memory limits in a fresh directory whose `out` holds a
/// sentinel file, and checks every promise of the module docs.
fn check_run(
    kind: &'static str,
    args: &[String],
    files: &[(&str, &[u8])],
) -> Result<(), TestCaseError> {
    let dir = tempfile::tempdir().unwrap();
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).unwrap();
    }
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("sentinel.csv"), "untouched\n").unwrap();
    let quoted: Vec<String> = args.iter().map(|a| shell_quote(a)).collect();
    let script = format!(
        "ulimit -v {MEMORY_LIMIT_KIB}; exec timeout -s KILL {TIME_LIMIT_S} {} {} --out out",
        env!("CARGO_BIN_EXE_swing"),
        quoted.join(" ")
    );
    let result = Command::new("sh")
        .arg("-c")
        .arg(&script)
        .current_dir(dir.path())
        .output()
        .expect("sh runs");
    let stderr = String::from_utf8_lossy(&result.stderr);
    let code = result.status.code();
    *TALLY
        .lock()
        .unwrap()
        .entry((kind, code.unwrap_or(-1)))
        .or_default() += 1;
    prop_assert!(
        matches!(code, Some(0 | 2 | 3)),
        "swing {args:?} ended with {:?} (1: a failure of the machine or a bug; 137: killed at the time or memory limit): {stderr}",
        result.status
    );
    if std::env::var_os("SWING_FUZZ_SHOW").is_some() {
        eprintln!("{kind} exit {code:?}: {}", stderr.trim());
    }
    if code == Some(3) {
        prop_assert!(
            infeasible_report(&stderr),
            "swing {args:?} exited 3 but did not end with one `error: no feasible swing found` line, printed {stderr:?}"
        );
        let summary = std::fs::read_to_string(out.join("summary.csv")).unwrap_or_default();
        let feasible = summary
            .lines()
            .find_map(|l| l.strip_prefix("feasible,"))
            .and_then(|rest| rest.split(',').nth(1))
            .and_then(|v| v.parse::<f64>().ok());
        prop_assert_eq!(
            feasible,
            Some(0.0),
            "swing {:?} exited 3, so its summary.csv must say feasible = 0",
            args
        );
    }
    if code != Some(0) && code != Some(3) {
        prop_assert!(
            one_error_line(&stderr),
            "swing {args:?} must fail with one `error:` line (after any `warning:` lines), printed {stderr:?}"
        );
        let listing = common::files(&out);
        prop_assert_eq!(
            &listing,
            &vec!["sentinel.csv".to_owned()],
            "swing {:?} wrote on failure",
            args
        );
    } else {
        for name in common::files(&out).iter().filter(|n| n.ends_with(".csv")) {
            let text = std::fs::read_to_string(out.join(name)).unwrap();
            let bad = text
                .lines()
                .filter(|l| !l.starts_with('#'))
                .flat_map(|l| l.split(','))
                .find(|c| matches!(*c, "NaN" | "inf" | "-inf"));
            prop_assert!(bad.is_none(), "swing {args:?} wrote {bad:?} into {name}");
        }
    }
    Ok(())
}

fn shell_quote(text: &str) -> String {
    format!("'{}'", text.replace('\'', "'\\''"))
}

/// Whether a failed run's stderr is one `error:` line, after any `warning:` lines: a file's tolerated
/// defects come first, one warning each (a damaged C3D can carry several), and a panic's message, a
/// second error or anything else fails the rule.
fn one_error_line(stderr: &str) -> bool {
    let lines: Vec<&str> = stderr.lines().collect();
    let Some((last, before)) = lines.split_last() else {
        return false;
    };
    last.starts_with("error: ") && before.iter().all(|l| l.starts_with("warning: "))
}

/// Whether an infeasible search's stderr ends with its one `error: no feasible swing found` line,
/// after the `wrote …` line naming what it wrote and any `warning:` lines.
fn infeasible_report(stderr: &str) -> bool {
    let lines: Vec<&str> = stderr.lines().collect();
    let Some((last, before)) = lines.split_last() else {
        return false;
    };
    last.starts_with("error: no feasible swing found")
        && before
            .iter()
            .all(|l| l.starts_with("warning: ") || l.starts_with("wrote "))
}

fn run_kind(
    kind: &'static str,
    strategy: impl Strategy<Value = (Vec<String>, Vec<(String, Vec<u8>)>)>,
) {
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&strategy, |(args, files)| {
            let files: Vec<(&str, &[u8])> = files
                .iter()
                .map(|(n, b)| (n.as_str(), b.as_slice()))
                .collect();
            check_run(kind, &args, &files)
        })
        .unwrap_or_else(|e| panic!("{kind}: {e}"));
    let tally = TALLY.lock().unwrap();
    let line: Vec<String> = tally
        .iter()
        .filter(|((k, _), _)| *k == kind)
        .map(|((_, code), n)| format!("exit {code}: {n}"))
        .collect();
    eprintln!("fuzz {kind}: {} inputs ({})", cases(), line.join(", "));
}

#[test]
fn hostile_flags() {
    let strategy = (
        prop::sample::select(vec!["run", "sweep", "inverse", "simulate", "study"]),
        prop::collection::vec(run_flag(), 0..5),
    )
        .prop_map(|(command, flags)| {
            let mut args = vec![command.to_owned()];
            match command {
                "sweep" => args.extend(["--vary".into(), "tr=0.05:0.2:0.05".into()]),
                "study" => args.push("gravity".into()),
                "inverse" => args.extend(["--kinematics".into(), example("sine_swing_noisy.csv")]),
                "simulate" => args.extend(["--torques".into(), example("muscle_swing.toml")]),
                _ => {}
            }
            args.extend(flags.into_iter().flatten());
            (args, Vec::new())
        });
    run_kind("flags", strategy);
}

#[test]
fn hostile_config_files() {
    let strategy = config_file().prop_map(|(text, name)| {
        (
            vec![
                "run".into(),
                "--config".into(),
                name.into(),
                "--samples".into(),
                "51".into(),
            ],
            vec![(name.to_owned(), text.into_bytes())],
        )
    });
    run_kind("config files", strategy);
}

#[test]
fn hostile_torque_files() {
    let strategy = (torque_file(), any::<bool>()).prop_map(|(text, truncate)| {
        let bytes = if truncate {
            text.as_bytes()[..text.len() / 2].to_vec()
        } else {
            text.into_bytes()
        };
        (
            vec!["simulate".into(), "--torques".into(), "t.toml".into()],
            vec![("t.toml".to_owned(), bytes)],
        )
    });
    run_kind("torque files", strategy);
}

#[test]
fn hostile_kinematics_files() {
    let strategy = kinematics_file().prop_map(|text| {
        (
            vec![
                "inverse".into(),
                "--kinematics".into(),
                "k.csv".into(),
                "--samples".into(),
                "51".into(),
            ],
            vec![("k.csv".to_owned(), text.into_bytes())],
        )
    });
    run_kind("kinematics files", strategy);
}

/// A value of a ball input: any text of [`number_text`], or a plausible one (so that many runs fly).
fn launch_value() -> impl Strategy<Value = String> {
    prop_oneof![number_text(), (0.0f64..80.0).prop_map(|v| format!("{v}"))]
}

/// One flag of `swing launch`: a ball input's, a mode or output switch, or one of `swing run`'s.
fn launch_flag() -> impl Strategy<Value = Vec<String>> {
    let flags: Vec<&str> = swing_core::ball::inputs::params()
        .map(|p| p.flag)
        .chain(["trajectory-interval", "bogus"])
        .collect();
    prop_oneof![
        4 => (prop::sample::select(flags), launch_value())
            .prop_map(|(f, v)| vec![format!("--{f}"), v]),
        1 => prop::sample::select(vec!["--from-swing", "--json", "--print-launch-config"])
            .prop_map(|f| vec![f.to_owned()]),
        1 => run_flag(),
    ]
}

/// A launch config: ball keys, near misses and nonsense with values of any type, TOML or JSON.
fn launch_config() -> impl Strategy<Value = (String, &'static str)> {
    let mut keys: Vec<String> = swing_core::ball::inputs::params()
        .map(|p| p.key.to_owned())
        .collect();
    keys.extend(["spinn", "head", "psi_f", ""].map(str::to_owned));
    let entries = prop::collection::vec((prop::sample::select(keys), config_value(false)), 0..8);
    (entries, any::<bool>()).prop_map(|(entries, json)| {
        let text = if json {
            let fields: Vec<String> = entries
                .iter()
                .map(|(k, v)| format!("\"{k}\": {v}"))
                .collect();
            format!("{{{}}}", fields.join(", "))
        } else {
            entries
                .iter()
                .map(|(k, v)| format!("{k} = {v}\n"))
                .collect()
        };
        (text, if json { "b.json" } else { "b.toml" })
    })
}

/// A valid synthetic capture of the thesis' swing (the fuzz's seed for C3D mutations).
fn synthetic_c3d() -> &'static [u8] {
    static BYTES: std::sync::OnceLock<Vec<u8>> = std::sync::OnceLock::new();
    BYTES.get_or_init(|| {
        let swing = swing_core::Swing::lin_2004();
        // Small (120 Hz, short backswing and follow-through) so that `--replica` fits it quickly.
        let options = swing_core::capture::SynthesisOptions {
            rate_hz: 120.0,
            address_s: 0.1,
            backswing_s: 0.3,
            follow_through_s: 0.1,
            ..swing_core::capture::SynthesisOptions::default()
        };
        swing_core::capture::synthesize(swing.motion(), swing.model().links(), &options)
            .and_then(|c| c.to_c3d_bytes())
            .expect("synthetic capture")
    })
}

/// A C3D file: random bytes, or the synthetic capture with bytes changed (mostly in the parameter
/// section, which the reader trusts) or cut at a random offset.
fn c3d_file() -> impl Strategy<Value = Vec<u8>> {
    let changes = prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..10);
    prop_oneof![
        1 => prop::collection::vec(any::<u8>(), 0..3000),
        3 => (changes, any::<bool>()).prop_map(|(changes, in_parameters)| {
            let mut bytes = synthetic_c3d().to_vec();
            let data = 512 * (usize::from(u16::from_le_bytes([bytes[16], bytes[17]])) - 1);
            for (at, value) in changes {
                let at = if in_parameters { 512 + at.index(data - 512) } else { at.index(bytes.len()) };
                bytes[at] = value;
            }
            bytes
        }),
        1 => any::<prop::sample::Index>().prop_map(|cut| {
            let bytes = synthetic_c3d();
            bytes[..cut.index(bytes.len())].to_vec()
        }),
        1 => Just(synthetic_c3d().to_vec()),
    ]
}

/// A marker map: the real keys, a near miss and nonsense, with lists of real, unknown or no labels,
/// or values of the wrong type; sometimes cut short.
fn marker_map() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "left_shoulder",
        "right_shoulder",
        "hub",
        "left_wrist",
        "right_wrist",
        "club_head",
        "club_shaft",
        "club-head",
        "elbow",
    ]);
    let label = prop::sample::select(vec![
        "\"LShoulderBack\"",
        "\"RShoulderBack\"",
        "\"LWristTop\"",
        "\"RWristTop\"",
        "\"Marker_2:2:1\"",
        "\"Marker_3:3:2\"",
        "\"LElbow\"",
        "\"\"",
        "3",
    ]);
    let value = prop_oneof![
        prop::collection::vec(label, 0..4).prop_map(|l| format!("[{}]", l.join(", "))),
        number_text(),
        Just("\"LWristTop\"".to_owned()),
    ];
    (prop::collection::vec((key, value), 0..6), any::<bool>()).prop_map(|(entries, cut)| {
        let text: String = entries
            .iter()
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect();
        if cut {
            text[..text.len() / 2].to_owned()
        } else {
            text
        }
    })
}

#[test]
fn hostile_launch() {
    let bases = vec![
        "--ball-speed 70 --launch-angle 12 --spin 2500",
        "--club-head-speed 45",
        "--from-swing",
        "",
    ];
    let strategy = (
        prop::sample::select(bases),
        prop::collection::vec(launch_flag(), 0..5),
        prop::option::of(launch_config()),
    )
        .prop_map(|(base, flags, config)| {
            let mut args: Vec<String> = std::iter::once("launch")
                .chain(base.split_whitespace())
                .map(str::to_owned)
                .collect();
            args.extend(flags.into_iter().flatten());
            let mut files = Vec::new();
            if let Some((text, name)) = config {
                args.extend(["--launch-config".to_owned(), name.to_owned()]);
                files.push((name.to_owned(), text.into_bytes()));
            }
            (args, files)
        });
    run_kind("launch", strategy);
}

/// `swing optimize` with hostile flags: every flag of its own with values of every kind, model flags,
/// and `--replica` with damaged captures (random bytes, a synthetic C3D cut short or with bytes
/// changed). `--starts` and `--max-iterations` are always given, from sets whose valid products stay
/// small, so that a valid search ends well inside the time limit of the debug build.
#[test]
fn hostile_optimize() {
    let flag = prop_oneof![
        (
            prop::sample::select(vec![
                "--strength",
                "--latest-onset",
                "--hub-max-velocity",
                "--seed",
                "--wrist-generator",
                "--ball",
            ]),
            prop_oneof![
                number_text(),
                prop::sample::select(vec!["on", "off", "free", "thesis", "maybe"])
                    .prop_map(str::to_owned)
            ],
        )
            .prop_map(|(f, v)| vec![f.to_owned(), v]),
        prop::sample::select(vec!["--rise", "--json", "--gravity", "--no-gravity"])
            .prop_map(|f| vec![f.to_owned()]),
        run_flag(),
    ];
    let count = |values: Vec<&'static str>| prop::sample::select(values).prop_map(str::to_owned);
    let capture = synthetic_c3d();
    let damaged = prop_oneof![
        prop::collection::vec(any::<u8>(), 0..600),
        (0.0f64..1.0).prop_map(move |f| capture[..(f * capture.len() as f64) as usize].to_vec()),
        (prop::collection::vec((0usize..4000, any::<u8>()), 1..6)).prop_map({
            move |edits| {
                let mut bytes = synthetic_c3d().to_vec();
                for (at, b) in edits {
                    let i = at % bytes.len();
                    bytes[i] = b;
                }
                bytes
            }
        }),
    ];
    let strategy = (
        count(vec!["1", "1", "2", "3", "64", "0", "65", "x"]),
        count(vec!["1", "2", "3", "3", "0", "10001", "1.5"]),
        prop::collection::vec(flag, 0..4),
        prop::option::weighted(0.3, damaged),
    )
        .prop_map(|(starts, iterations, flags, replica)| {
            let mut args = vec![
                "optimize".to_owned(),
                "--starts".into(),
                starts,
                "--max-iterations".into(),
                iterations,
            ];
            args.extend(flags.into_iter().flatten());
            let mut files = Vec::new();
            if let Some(bytes) = replica {
                args.extend(["--replica".into(), "c.c3d".into()]);
                files.push(("c.c3d".to_owned(), bytes));
            }
            (args, files)
        });
    run_kind("optimize", strategy);
}

/// The case a clean-clone CI drew: one start of one iteration under gravity misses the ball, so the
/// search ends infeasible (exit 3) with its least-penalised swing written and labelled as such.
#[test]
fn an_infeasible_search_exits_3_with_its_swing_labelled() {
    let args: Vec<String> = [
        "optimize",
        "--starts",
        "1",
        "--max-iterations",
        "1",
        "--gravity",
    ]
    .map(str::to_owned)
    .to_vec();
    check_run("optimize-infeasible", &args, &[]).unwrap();
    let tally = TALLY.lock().unwrap();
    assert_eq!(
        tally.get(&("optimize-infeasible", 3)),
        Some(&1),
        "this one-iteration search under gravity is expected to miss the ball and exit 3; tally {tally:?}"
    );
}

#[test]
fn hostile_c3d_files() {
    let flags = prop::sample::select(vec![
        vec![],
        vec!["--list-markers"],
        vec!["--json"],
        vec!["--smoothing", "butterworth"],
        vec!["--vertical", "+z", "--handedness", "left"],
        vec!["--top", "1.0", "--impact", "1.3"],
    ]);
    let strategy =
        (c3d_file(), prop::option::of(marker_map()), flags).prop_map(|(c3d, map, flags)| {
            // Two draws: the bands' code runs on every file the pipeline accepts, without 200 of them.
            let mut args: Vec<String> = vec![
                "capture".into(),
                "c.c3d".into(),
                "--uncertainty-draws".into(),
                "2".into(),
            ];
            args.extend(flags.into_iter().map(str::to_owned));
            let mut files = vec![("c.c3d".to_owned(), c3d)];
            if let Some(map) = map {
                args.extend(["--marker-map".into(), "m.toml".into()]);
                files.push(("m.toml".to_owned(), map.into_bytes()));
            }
            (args, files)
        });
    run_kind("c3d files", strategy);
}

/// Two hostile files as one session: a trial that fails is a `warning:` line and the other still
/// runs; a session whose every trial failed is one `error:` line after them and writes nothing (its
/// progress bar draws nothing when stderr is not a terminal, as here).
#[test]
fn hostile_c3d_sessions() {
    let strategy = (c3d_file(), c3d_file(), any::<bool>()).prop_map(|(first, second, json)| {
        let mut args: Vec<String> = ["capture", "a.c3d", "b.c3d", "--uncertainty-draws", "2"]
            .map(str::to_owned)
            .to_vec();
        if json {
            args.push("--json".into());
        }
        (
            args,
            vec![("a.c3d".to_owned(), first), ("b.c3d".to_owned(), second)],
        )
    });
    run_kind("c3d sessions", strategy);
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/data")
        .join(name)
        .display()
        .to_string()
}

/// Runs `swing args…` in `dir` under the time and memory limits: exit code (`None`: a signal) and stderr.
fn run_in(dir: &Path, args: &[String], time_limit_s: u64) -> (Option<i32>, String) {
    let quoted: Vec<String> = args.iter().map(|a| shell_quote(a)).collect();
    let script = format!(
        "ulimit -v {MEMORY_LIMIT_KIB}; exec timeout -s KILL {time_limit_s} {} {}",
        env!("CARGO_BIN_EXE_swing"),
        quoted.join(" ")
    );
    let result = Command::new("sh")
        .arg("-c")
        .arg(&script)
        .current_dir(dir)
        .output()
        .expect("sh runs");
    (
        result.status.code(),
        String::from_utf8_lossy(&result.stderr).into_owned(),
    )
}

/// Where each file kind expects a table, with the command that reads such a file.
fn table_positions() -> Vec<(&'static str, &'static str, Vec<&'static str>)> {
    // (file name, key path whose value must be a table — "" for the whole document, command)
    vec![
        ("c.json", "", vec!["run", "--config", "c.json"]),
        ("c.json", "links", vec!["run", "--config", "c.json"]),
        ("c.toml", "links", vec!["run", "--config", "c.toml"]),
        ("c.toml", "head_inertia", vec!["run", "--config", "c.toml"]),
        ("l.json", "", vec!["launch", "--launch-config", "l.json"]),
        ("t.json", "", vec!["simulate", "--torques", "t.json"]),
        ("t.toml", "drive", vec!["simulate", "--torques", "t.toml"]),
        (
            "t.toml",
            "drive.psi",
            vec!["simulate", "--torques", "t.toml"],
        ),
        (
            "t.json",
            "drive.alpha",
            vec!["simulate", "--torques", "t.json"],
        ),
        (
            "t.toml",
            "wrist_stop",
            vec!["simulate", "--torques", "t.toml"],
        ),
        (
            "t.toml",
            "passive_wrist",
            vec!["simulate", "--torques", "t.toml"],
        ),
        ("t.toml", "start", vec!["simulate", "--torques", "t.toml"]),
        (
            "t.toml",
            "integrator",
            vec!["simulate", "--torques", "t.toml"],
        ),
    ]
}

/// The document with `array` where the table at `key` goes (TOML dotted keys, nested JSON objects).
fn with_array_at(name: &str, key: &str, array: &str) -> String {
    let json = name.ends_with(".json");
    let head = if name.starts_with('t') && !key.is_empty() {
        if json {
            "\"space\": \"swing\", "
        } else {
            "space = \"swing\"\n"
        }
    } else {
        ""
    };
    match (json, key.split_once('.')) {
        (true, _) if key.is_empty() => array.to_owned(),
        (true, Some((outer, inner))) => format!("{{{head}\"{outer}\": {{\"{inner}\": {array}}}}}"),
        (true, None) => format!("{{{head}\"{key}\": {array}}}"),
        (false, Some((outer, inner))) => format!("{head}[{outer}]\n{inner} = {array}\n"),
        (false, None) => format!("{head}{key} = {array}\n"),
    }
}

#[test]
fn arrays_where_tables_go_are_refused() {
    let element = prop_oneof![
        (-1000.0f64..1000.0).prop_map(|v| format!("{v}")),
        Just("\"constant\"".to_owned()),
        Just("true".to_owned()),
    ];
    let strategy = (
        prop::sample::select(table_positions()),
        prop::collection::vec(element, 0..6),
    );
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&strategy, |((name, key, command), elements)| {
            let array = format!("[{}]", elements.join(", "));
            let dir = tempfile::tempdir().unwrap();
            std::fs::write(dir.path().join(name), with_array_at(name, key, &array)).unwrap();
            let mut args: Vec<String> = command.iter().map(|a| (*a).to_owned()).collect();
            args.extend(["--out".into(), "out".into()]);
            let (code, stderr) = run_in(dir.path(), &args, TIME_LIMIT_S);
            *TALLY
                .lock()
                .unwrap()
                .entry(("arrays as tables", code.unwrap_or(-1)))
                .or_default() += 1;
            prop_assert_eq!(
                code,
                Some(2),
                "{} with {}: {:?} must be refused as bad input: {}",
                name,
                key,
                array,
                stderr
            );
            prop_assert!(one_error_line(&stderr), "one error line: {stderr:?}");
            prop_assert!(
                !dir.path().join("out").exists(),
                "nothing may be written: {stderr}"
            );
            Ok(())
        })
        .unwrap_or_else(|e| panic!("arrays as tables: {e}"));
    // The plainest cases the audit found, by name: each refused with the array named.
    for (name, text, command) in [
        ("c.json", "[0.5,0.2]", vec!["run", "--config", "c.json"]),
        (
            "c.toml",
            "links = [2, 0.5]\n",
            vec!["run", "--config", "c.toml"],
        ),
        (
            "c.toml",
            "head_inertia = [1,2,3]\n",
            vec!["run", "--config", "c.toml"],
        ),
        (
            "l.json",
            "[70,12,2500]",
            vec!["launch", "--launch-config", "l.json"],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(name), text).unwrap();
        let args: Vec<String> = command.iter().map(|a| (*a).to_owned()).collect();
        let (code, stderr) = run_in(dir.path(), &args, TIME_LIMIT_S);
        assert_eq!(code, Some(2), "{name} {text:?}: {stderr}");
        assert!(
            stderr.contains("an array where"),
            "{name} {text:?}: {stderr}"
        );
    }
}

/// The synthetic capture's markers changed by `f(marker label, frame, position)` at `rate_hz`, as a
/// C3D whose header and parameters agree (written through c3dio).
fn consistent_c3d(
    rate_factor: f64,
    f: impl Fn(&str, usize, nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64>,
) -> Vec<u8> {
    use swing_core::capture::{MarkerData, SynthesisOptions};
    let swing = swing_core::Swing::lin_2004();
    let mut synthetic = swing_core::capture::synthesize(
        swing.motion(),
        swing.model().links(),
        &SynthesisOptions::default(),
    )
    .unwrap();
    let data = &synthetic.markers;
    let tracks = data
        .tracks()
        .iter()
        .zip(data.labels())
        .map(|(t, label)| {
            t.iter()
                .enumerate()
                .map(|(i, p)| p.map(|p| f(label, i, p)))
                .collect()
        })
        .collect();
    synthetic.markers = MarkerData::new(
        data.rate_hz() * rate_factor,
        data.first_frame(),
        data.labels().to_vec(),
        tracks,
    )
    .unwrap();
    synthetic.to_c3d_bytes().unwrap()
}

/// Sets the header's (and any `POINT:SCALE`'s) scale factor to `scale` (a positive one means integer data,
/// so the floats the file holds are read as integers).
fn with_point_scale(mut bytes: Vec<u8>, scale: f32) -> Vec<u8> {
    bytes[12..16].copy_from_slice(&scale.to_le_bytes());
    let start = 512 * (usize::from(bytes[0]) - 1);
    let end = 512 * (usize::from(u16::from_le_bytes([bytes[16], bytes[17]])) - 1);
    let section = &bytes[start..end];
    let find = |name: &[u8], group: bool| -> Vec<usize> {
        (2..section.len() - name.len())
            .filter(|&i| {
                &section[i..i + name.len()] == name
                    && section[i - 2] as i8 == name.len() as i8
                    && ((section[i - 1] as i8) < 0) == group
            })
            .collect()
    };
    let point_id = -(section[find(b"POINT", true)[0] - 1] as i8);
    // c3dio writes the scale in the header only; where the file has POINT:SCALE, it agrees.
    let at = find(b"SCALE", false)
        .into_iter()
        .find(|&i| section[i - 1] as i8 == point_id);
    if let Some(at) = at {
        // name, then a 2-byte offset, the type (4: float) and 0 dimensions, then the value.
        assert_eq!(section[at + 5 + 2], 4, "POINT:SCALE is a float");
        let value = start + at + 5 + 4;
        bytes[value..value + 4].copy_from_slice(&scale.to_le_bytes());
    }
    bytes
}

#[test]
fn impossible_captures_are_refused() {
    #[derive(Debug, Clone)]
    enum Defect {
        Rate(f64),
        Scale(f64),
        Spike {
            marker: usize,
            frame: usize,
            metres: f64,
        },
        IntegerScale(f32),
    }
    let strategy = prop_oneof![
        (4.0f64..30.0).prop_map(Defect::Rate),
        prop_oneof![25.0f64..1000.0, 0.001f64..0.05].prop_map(Defect::Scale),
        (0usize..5, 0usize..600, 1.0f64..100.0).prop_map(|(marker, frame, metres)| Defect::Spike {
            marker,
            frame,
            metres
        }),
        prop::sample::select(vec![0.001f32, 0.01, 0.1, 1.0]).prop_map(Defect::IntegerScale),
    ];
    let mapped = [
        "LShoulderBack",
        "RShoulderBack",
        "LWristTop",
        "RWristTop",
        "Marker_2:2:1",
    ];
    let mut runner = TestRunner::new(Config {
        cases: cases(),
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&strategy, |defect| {
            let bytes = match &defect {
                Defect::Rate(k) => consistent_c3d(*k, |_, _, p| p),
                Defect::Scale(k) => consistent_c3d(1.0, |_, _, p| p * *k),
                Defect::Spike {
                    marker,
                    frame,
                    metres,
                } => consistent_c3d(1.0, |l, i, p| {
                    if l == mapped[*marker] && i == *frame {
                        p + nalgebra::Vector3::new(*metres, 0.0, 0.0)
                    } else {
                        p
                    }
                }),
                Defect::IntegerScale(s) => with_point_scale(consistent_c3d(1.0, |_, _, p| p), *s),
            };
            let dir = tempfile::tempdir().unwrap();
            std::fs::write(dir.path().join("c.c3d"), bytes).unwrap();
            let args: Vec<String> = ["capture", "c.c3d", "--out", "out"]
                .map(str::to_owned)
                .into();
            let (code, stderr) = run_in(dir.path(), &args, TIME_LIMIT_S);
            *TALLY
                .lock()
                .unwrap()
                .entry(("impossible captures", code.unwrap_or(-1)))
                .or_default() += 1;
            prop_assert_eq!(code, Some(2), "{:?} must be refused: {}", defect, stderr);
            prop_assert!(one_error_line(&stderr), "one error line: {stderr:?}");
            if !matches!(defect, Defect::IntegerScale(_)) {
                prop_assert!(
                    stderr.contains("implausible capture") || stderr.contains("spike"),
                    "{defect:?} must be refused by a plausibility gate: {stderr}"
                );
            }
            prop_assert!(!dir.path().join("out").exists(), "nothing may be written");
            Ok(())
        })
        .unwrap_or_else(|e| panic!("impossible captures: {e}"));
}

#[test]
fn a_config_swapped_with_a_fifo_never_blocks() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("regular"), "psi_f = 110.0\n").unwrap();
    let made = Command::new("mkfifo").arg(d.join("pipe")).status().unwrap();
    assert!(made.success(), "mkfifo");
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let swapper = {
        let (d, stop) = (d.to_owned(), stop.clone());
        std::thread::spawn(move || {
            let mut k = 0u64;
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                let source = if k.is_multiple_of(2) {
                    "pipe"
                } else {
                    "regular"
                };
                let staged = d.join("staged.toml");
                let _ = std::fs::remove_file(&staged);
                std::fs::hard_link(d.join(source), &staged).unwrap();
                std::fs::rename(&staged, d.join("cfg.toml")).unwrap();
                k += 1;
                std::thread::yield_now();
            }
        })
    };
    let args: Vec<String> = ["run", "--print-config", "--config", "cfg.toml"]
        .map(str::to_owned)
        .into();
    let mut ends: BTreeMap<i32, u32> = BTreeMap::new();
    for _ in 0..cases().max(100) {
        let (code, stderr) = run_in(d, &args, 10);
        *ends.entry(code.unwrap_or(-1)).or_default() += 1;
        assert!(
            matches!(code, Some(0 | 2)),
            "a run with cfg.toml swapped between a file and a FIFO ended with {code:?} (137: blocked until killed): {stderr}"
        );
        if code == Some(2) {
            assert!(stderr.contains("not a regular file"), "{stderr}");
        }
    }
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    swapper.join().unwrap();
    eprintln!("fuzz FIFO swap: {ends:?}");
}

#[test]
fn a_run_killed_while_writing_leaves_whole_files_and_its_staging_is_removed() {
    let runs = (cases() / 8).max(4);
    for k in 0..runs {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("o");
        std::fs::create_dir(&out).unwrap();
        std::fs::write(out.join("sentinel.csv"), "untouched\n").unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_swing"))
            .args(["run", "--samples", "20001", "--out"])
            .arg(&out)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Kill at staggered moments: while computing, staging or renaming.
        std::thread::sleep(std::time::Duration::from_millis(
            200 + 400 * u64::from(k % 8),
        ));
        let _ = child.kill();
        let _ = child.wait();
        for name in common::files(&out) {
            if name == "sentinel.csv" || name.contains(".swing-staging-") {
                continue;
            }
            let text = std::fs::read_to_string(out.join(&name)).unwrap();
            assert!(text.ends_with('\n'), "{name} is cut short after a kill");
            if name == "timeseries.csv" {
                let rows = text.lines().filter(|l| !l.starts_with('#')).count();
                assert_eq!(
                    rows, 20002,
                    "timeseries.csv must hold the header and every row"
                );
            }
        }
        let stale = common::files(&out)
            .iter()
            .any(|n| n.contains(".swing-staging-"));
        let next = common::swing(&["run", "--samples", "11", "--out", out.to_str().unwrap()]);
        let (_, stderr) = common::text(&next);
        assert!(next.status.success(), "{stderr}");
        assert!(
            !common::files(&out)
                .iter()
                .any(|n| n.contains(".swing-staging-")),
            "the next run must remove the killed run's staging"
        );
        if stale {
            assert!(
                stderr.contains("killed"),
                "the removal must be reported: {stderr}"
            );
        }
        assert!(out.join("sentinel.csv").is_file());
    }
}

#[test]
fn concurrent_writers_leave_one_runs_files() {
    for round in 0..(cases() / 16).max(2) {
        let dir = tempfile::tempdir().unwrap();
        // A directory that does not exist yet: every writer creates it.
        let out = dir.path().join("new").join("deeper");
        let children: Vec<_> = (0..6)
            .map(|i| {
                let convention = if (i + round) % 2 == 0 {
                    "thesis"
                } else {
                    "physical"
                };
                Command::new(env!("CARGO_BIN_EXE_swing"))
                    .args([
                        "run",
                        "--samples",
                        "2001",
                        "--convention",
                        convention,
                        "--out",
                    ])
                    .arg(&out)
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::piped())
                    .spawn()
                    .unwrap()
            })
            .collect();
        for child in children {
            let done = child.wait_with_output().unwrap();
            assert!(
                done.status.success(),
                "every concurrent writer must succeed: {}",
                String::from_utf8_lossy(&done.stderr)
            );
        }
        let kappa = |name: &str| -> String {
            std::fs::read_to_string(out.join(name))
                .unwrap()
                .lines()
                .find(|l| l.starts_with('#') && l.contains('κ'))
                .unwrap_or_else(|| panic!("{name} names κ"))
                .to_owned()
        };
        assert_eq!(
            kappa("timeseries.csv"),
            kappa("summary.csv"),
            "the files come from different runs"
        );
        assert_eq!(
            common::files(&out),
            vec!["summary.csv".to_owned(), "timeseries.csv".to_owned()],
            "no staging may remain"
        );
    }
}
