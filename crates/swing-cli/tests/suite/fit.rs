//! `swing fit FILE.c3d --vary KEY=FROM:TO:STEP`: club-fitting what-ifs from a captured swing.
//!
//! - A bad `--vary` (reversed, zero step, not a number, an unknown key, an impossible value, more
//!   than 200 clubs, a key twice) is refused with exit 2 and one `error:` line naming it, before the
//!   capture is read.
//! - On a synthetic capture, a grid point equal to the club's own head mass reproduces the replica
//!   (`swing optimize --replica` with the same search) bit for bit with the same timing, and the JSON
//!   has the documented shape in grid order; the files are written.
//! - On the shared capture (failing under CI, skipped with a `skipped:` line elsewhere, when absent):
//!   the trends with the same timing — a heavier head is slower; its ball-speed change has the sign
//!   and, within 1 %, the size the impact's momentum exchange implies for a central strike of a
//!   ball of 45.93 g (`m v / (m + m_ball)`); a longer club swings faster, as Kenny, Wallace & Otto
//!   (2008) found ball speed rising with length. Each message prints both values. The run's numbers
//!   go to the generated region `fit` of docs/forward.md, checked here (`SWING_BLESS=1` rewrites).
use crate::common;
use crate::generated_region::check_generated_region;
use crate::shared_data;
use common::{files, swing, text, thesis_capture_c3d};
use serde_json::Value;

fn refused(vary: &[&str], names: &str) {
    let mut args = vec!["fit", "/nonexistent/capture.c3d"];
    for v in vary {
        args.extend(["--vary", v]);
    }
    let out = swing(&args);
    let (_, stderr) = text(&out);
    assert_eq!(out.status.code(), Some(2), "{vary:?}: {stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{vary:?}: one line, got {stderr}");
    assert!(
        lines[0].starts_with("error:") && lines[0].contains(names),
        "{vary:?}: {stderr} should name {names}"
    );
}

#[test]
fn a_bad_vary_is_refused_with_one_line() {
    refused(
        &["head_mass=0.21:0.19:0.01"],
        "STOP must not be below START",
    );
    refused(&["head_mass=0.19:0.21:0"], "STEP must be positive");
    refused(&["head_mass=0.19:nan:0.01"], "finite");
    refused(&["grip_size=1:2:1"], "grip_size is not a club property");
    refused(&["head_mass=0.45:0.6:0.05"], "0.55");
    refused(&["club_length=1.1:1.3:0.05"], "1.25");
    refused(&["head_mass=0.1:0.5:0.001"], "at most 200");
    refused(&["head_mass=0.1:0.2:0.01", "loft=5:30:1"], "at most 200");
    refused(&["loft=9:10:1", "loft=10:11:1"], "varied twice");
    refused(&["loft"], "KEY=START:STOP:STEP");
}

fn json(out: &std::process::Output) -> Value {
    let (stdout, stderr) = text(out);
    assert!(out.status.success(), "{stderr}");
    serde_json::from_str(&stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"))
}

const SEARCH: [&str; 4] = ["--starts", "2", "--max-iterations", "20"];

#[test]
fn the_own_head_mass_reproduces_the_replica_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let file = thesis_capture_c3d(dir.path(), "synthetic.c3d");
    let file = file.to_str().unwrap();
    let mut replica_args = vec!["optimize", "--replica", file, "--json"];
    replica_args.extend(SEARCH);
    let out_r = dir.path().join("replica");
    replica_args.extend(["--out", out_r.to_str().unwrap()]);
    let replica = json(&swing(&replica_args));
    let want = replica["impact_club_head_speed_m_per_s"].as_f64().unwrap();

    let out = dir.path().join("fit");
    let mut args = vec![
        "fit",
        file,
        "--vary",
        "head_mass=0.19:0.21:0.01",
        "--target-line",
        "swing-plane",
        "--json",
    ];
    args.extend(SEARCH);
    args.extend(["--out", out.to_str().unwrap()]);
    let doc = json(&swing(&args));
    let clubs = doc["clubs"].as_array().unwrap();
    assert_eq!(clubs.len(), 6, "3 clubs × 2 timings");
    let masses: Vec<f64> = clubs
        .iter()
        .map(|c| c["head_mass_kg"].as_f64().unwrap())
        .collect();
    assert_eq!(masses, [0.19, 0.19, 0.2, 0.2, 0.21, 0.21], "grid order");
    let timings: Vec<&str> = clubs
        .iter()
        .map(|c| c["timing"].as_str().unwrap())
        .collect();
    assert_eq!(timings, ["same", "reoptimised"].repeat(3));
    let own = &clubs[2];
    let got = own["club_head_speed_m_per_s"].as_f64().unwrap();
    assert_eq!(
        got.to_bits(),
        want.to_bits(),
        "head_mass 0.2 kg (the own head), same timing: {got} m/s, the replica {want} m/s"
    );
    assert_eq!(own["feasible"], Value::Bool(true));
    for key in [
        "club_length_m",
        "ball_speed_m_per_s",
        "launch_angle_deg",
        "spin_rpm",
        "carry_m",
        "lateral_m",
    ] {
        assert!(own[key].is_number(), "{key}: {own}");
    }
    // A re-optimised row either stands (feasible) or carries no numbers.
    for c in clubs.iter().filter(|c| c["timing"] == "reoptimised") {
        assert_eq!(
            c["feasible"].as_bool().unwrap(),
            c["club_head_speed_m_per_s"].is_number(),
            "{c}"
        );
    }
    let settings = &doc["settings"];
    assert_eq!(settings["club"], "driver");
    assert!(settings["notes"].as_array().unwrap().len() >= 4);
    assert_eq!(
        files(&out),
        ["carry.svg", "club_head_speed.svg", "clubs.csv", "report.md"]
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("What it optimises: **carry**"), "{report}");
}

/// The ball's mass, kg (the Rules of Golf's largest, 45.93 g).
const BALL_MASS_KG: f64 = 0.045_93;

/// `field` of the same-timing clubs whose `column` is each of `values`.
fn pair(doc: &Value, column: &str, values: [f64; 2], field: &str) -> (f64, f64) {
    let clubs = doc["clubs"].as_array().unwrap();
    let [a, b] = values.map(|value| {
        let c = clubs
            .iter()
            .find(|c| (num(c, column) - value).abs() < 1e-9 && c["timing"] == "same")
            .unwrap_or_else(|| panic!("no {column} = {value} same-timing row"));
        num(c, field)
    });
    (a, b)
}

fn num(c: &Value, key: &str) -> f64 {
    c[key].as_f64().unwrap_or_else(|| panic!("{key}: {c}"))
}

#[test]
fn on_the_shared_capture_the_trends_have_the_signs_physics_gives() {
    let Some(path) = shared_data::shared_capture_path("swing fit's trends on the shared capture")
    else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let file = path.to_str().unwrap();
    let run = |vary: &str, name: &str| {
        let out = dir.path().join(name);
        let mut args = vec!["fit", file, "--vary", vary, "--json", "--timing", "same"];
        args.extend(["--starts", "4", "--max-iterations", "150"]);
        args.extend(["--out", out.to_str().unwrap()]);
        json(&swing(&args))
    };
    let mass = run("head_mass=0.19:0.21:0.01", "mass");
    let (v0, v1) = pair(
        &mass,
        "head_mass_kg",
        [0.19, 0.21],
        "club_head_speed_m_per_s",
    );
    assert!(
        v1 < v0,
        "same timing: 210 g head {v1} m/s, 190 g head {v0} m/s: the heavier should be slower"
    );
    let (b0, b1) = pair(&mass, "head_mass_kg", [0.19, 0.21], "ball_speed_m_per_s");
    let momentum = |m: f64, v: f64| m * v / (m + BALL_MASS_KG);
    let implied = momentum(0.21, v1) / momentum(0.19, v0);
    let got = b1 / b0;
    assert!(
        (got - 1.0) * (implied - 1.0) > 0.0 && (got - implied).abs() < 0.01,
        "ball-speed ratio 210 g / 190 g: ours {got:.5}, the central-impact momentum exchange implies {implied:.5}"
    );

    let length = run("club_length=1.13:1.18:0.025", "length");
    let lengths = [1.13, 1.18];
    let (s0, s1) = pair(&length, "club_length_m", lengths, "club_head_speed_m_per_s");
    let (bs0, bs1) = pair(&length, "club_length_m", lengths, "ball_speed_m_per_s");
    assert!(
        s1 > s0 && bs1 > bs0,
        "same timing, 1.18 m vs 1.13 m: club-head speed {s1} vs {s0} m/s, ball speed {bs1} vs {bs0} m/s; Kenny, Wallace & Otto (2008) found +1.8 m/s ball speed over +0.102 m"
    );

    let mut region = String::from(
        "| varied | value | club-head speed (m/s) | ball speed (m/s) | launch (°) | spin (rpm) | carry (m) | lateral (m) |\n|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for (doc, key, column) in [
        (&mass, "head_mass", "head_mass_kg"),
        (&length, "club_length", "club_length_m"),
    ] {
        for c in doc["clubs"].as_array().unwrap() {
            region += &format!(
                "| {key} | {} | {:.2} | {:.2} | {:.1} | {:.0} | {:.1} | {:.1} |\n",
                num(c, column),
                num(c, "club_head_speed_m_per_s"),
                num(c, "ball_speed_m_per_s"),
                num(c, "launch_angle_deg"),
                num(c, "spin_rpm"),
                num(c, "carry_m"),
                num(c, "lateral_m"),
            );
        }
    }
    let s = &mass["settings"];
    region += &format!(
        "\nReplica: RMS misfit {:.3}°, {:.2} m/s at impact (the measured chain: {:.2} m/s), {} simulations.\n",
        num(s, "replica_rms_misfit_deg"),
        num(s, "replica_club_head_speed_m_per_s"),
        num(s, "measured_chain_impact_speed_m_per_s"),
        s["replica_simulations"]
    );
    check_generated_region(
        "docs/forward.md",
        "fit",
        "crates/swing-cli/tests/suite/fit.rs",
        &region,
    );
}
