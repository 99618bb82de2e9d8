//! The batched evaluation (`Swing::evaluate_into`, `Swing::summary`: four instants per SIMD
//! instruction) computes exactly what the scalar path (`Swing::sample`, `SummaryBuilder::push`) does —
//! every time-series column bit for bit, and every summary figure bit for bit — on many swings: both
//! conventions κ, with and without gravity, every head preset, timings across their range, grids whose
//! last chunk is short and chunks that straddle the release and roll events, and motions that only
//! implement `Motion::state` (the minimum-jerk quintic, measured angles). That includes the joint
//! torques, joint rates and joint powers (`tau_*`, `joint_rate_*`, `joint_power_*` columns) and the
//! summary's joint-torque peaks and joint work, which the batched path maps lane by lane.
//!
//! `Swing::summary` takes the plan path (issue 25): between the grid's ends it evaluates only what the
//! summary reads (`Q`, the powers, `κ Q_β,head`, the club head's velocity), and on an x86-64 CPU with
//! AVX2 and FMA it runs the copy of its loop compiled for them. Comparing its every `SUMMARY` figure
//! and its `Debug` text with the scalar builder's checks both: the planned quantities and the
//! dispatched instruction set give the bits of the full, one-at-a-time path.
//!
//! Tolerance: none. The formulas are one generic source evaluated lane-wise with the same IEEE operations
//! in the same order, so any difference is a bug.

use swing_core::columns::{SUMMARY, TIME_SERIES};
use swing_core::{
    deg, ClubHead, Convention, Coordinate, Extremes, Gravity, Joints, Kinematics, Links, Model,
    Motion, QuinticProfile, SampleColumns, SineProfile, Smoothing, SummaryBuilder, Swing,
    SwingParams, SwingSummary, TabulatedMotion,
};

/// Grid sizes: every remainder mod 4, tiny grids, the CLI's and the page's defaults.
const GRIDS: [usize; 9] = [2, 3, 4, 5, 6, 7, 9, 301, 1001];

/// The scalar path's summary: each sample evaluated on its own, pushed one by one.
fn scalar_summary<P: Motion>(swing: &Swing<P>, samples: usize) -> SwingSummary {
    let mut builder =
        SummaryBuilder::new(samples, swing.duration(), swing.model().convention()).unwrap();
    for sample in swing.samples(samples).unwrap() {
        builder.push(&sample);
    }
    builder.finish().unwrap()
}

/// The summary's extremes by the plainest scan there is, independent of `SummaryBuilder`: each
/// sample's values, in grid order, through `Extremes::update` (strict comparisons: the earliest of
/// equal extremes stays). In `SwingSummary`'s order: Q, τ, Q·q̇, τ·θ̇ (ψ, α, β, γ each), the head's
/// part of Q_β, the club-head speed.
fn scanned_extremes<P: Motion>(swing: &Swing<P>, samples: usize) -> Vec<Extremes> {
    let mut scan: Vec<Extremes> = Vec::new();
    for sample in swing.samples(samples).unwrap() {
        let t = sample.t();
        let mut values = Vec::new();
        for joints in [
            sample.moments,
            sample.joint_torques(),
            sample.power,
            sample.joint_power(),
        ] {
            values.extend(Coordinate::ALL.map(|c| joints[c]));
        }
        values.extend([sample.head.release, sample.club_head_speed()]);
        if scan.is_empty() {
            scan = values.iter().map(|&v| Extremes::new(t, v)).collect();
        } else {
            for (extremes, v) in scan.iter_mut().zip(values) {
                extremes.update(t, v);
            }
        }
    }
    scan
}

/// `summary`'s extremes in [`scanned_extremes`]' order.
fn summary_extremes(summary: &SwingSummary) -> Vec<Extremes> {
    let mut all = Vec::new();
    for joints in [
        &summary.moments,
        &summary.joint_torques,
        &summary.power,
        &summary.joint_power,
    ] {
        all.extend(Coordinate::ALL.map(|c| joints[c]));
    }
    all.extend([summary.head_release_moment, summary.club_head_speed]);
    all
}

/// Every column and the summary of `swing` on `samples` points, batched against scalar.
fn assert_batched_equals_scalar<P: Motion>(what: &str, swing: &Swing<P>, samples: usize) {
    let mut columns = SampleColumns::new();
    let batched = swing.evaluate_into(samples, &mut columns).unwrap();
    assert_eq!(columns.len(), samples, "{what}: column length");
    for (i, sample) in swing.samples(samples).unwrap().enumerate() {
        for (column, values) in columns.iter() {
            let (scalar, lane) = ((column.value)(&sample), values[i]);
            assert!(
                scalar.to_bits() == lane.to_bits(),
                "{what}, {samples} samples, sample {i} (t = {} s), {}: batched {lane:e} vs scalar {scalar:e}",
                sample.t(),
                column.name
            );
        }
    }
    let scalar_summary_value = scalar_summary(swing, samples);
    for field in SUMMARY {
        let (lane, scalar) = (
            (field.value)(&batched),
            (field.value)(&scalar_summary_value),
        );
        assert!(
            lane.to_bits() == scalar.to_bits(),
            "{what}, {samples} samples, summary {}: batched {lane:e} vs scalar {scalar:e}",
            field.key
        );
    }
    // Debug prints every f64 with round-trip digits (and the sign of zero): equal text, equal bits.
    let scalar = format!("{:?}", scalar_summary(swing, samples));
    assert_eq!(
        format!("{batched:?}"),
        scalar,
        "{what}, {samples} samples: evaluate_into's summary"
    );
    let planned = swing.summary(samples).unwrap();
    // Against a reference that shares no code with the builder: a change to how the builder keeps
    // its extremes (e.g. lane by lane, merged at the end) cannot move both sides alike.
    let scanned = scanned_extremes(swing, samples);
    for (name, summary) in [
        ("evaluate_into", &batched),
        ("summary()", &planned),
        ("push", &scalar_summary_value),
    ] {
        for (i, (ours, scan)) in summary_extremes(summary).iter().zip(&scanned).enumerate() {
            assert_eq!(
                format!("{ours:?}"),
                format!("{scan:?}"),
                "{what}, {samples} samples, {name}'s extremes of series {i} against a plain scan"
            );
        }
    }
    for field in SUMMARY {
        let (lane, scalar) = (
            (field.value)(&planned),
            (field.value)(&scalar_summary_value),
        );
        assert!(
            lane.to_bits() == scalar.to_bits(),
            "{what}, {samples} samples, summary() (the plan path) {}: {lane:e} vs scalar {scalar:e}",
            field.key
        );
    }
    let summary = format!("{planned:?}");
    assert_eq!(summary, scalar, "{what}, {samples} samples: summary()");
}

/// Models: both conventions, three heads, gravity off and on two planes.
fn models() -> Vec<(String, Model)> {
    let heads = [
        ("350cc", ClubHead::driver_350cc()),
        ("470cc", ClubHead::driver_470cc()),
        ("470cc principal", ClubHead::driver_470cc().principal()),
    ];
    let mut models = Vec::new();
    for convention in [Convention::Thesis, Convention::Physical] {
        for (head_name, head) in heads {
            for plane in [None, Some(60.0), Some(90.0)] {
                let model = Model::new(Links::lin_2004(), head, convention)
                    .unwrap()
                    .with_gravity(plane.map(|p| Gravity::standard(deg(p))))
                    .unwrap();
                let name = format!("{convention:?}, {head_name}, plane {plane:?}°");
                models.push((name, model));
            }
        }
    }
    models
}

/// Timings and angles across their range (a deterministic spread, not the thesis' swing alone).
fn params() -> Vec<SwingParams> {
    let mut all = vec![SwingParams::lin_2004()];
    for i in 0..12u32 {
        let x = f64::from(i) / 11.0;
        let ta = 0.2 + 0.3 * x;
        all.push(SwingParams {
            ta,
            tr: ta * (0.15 + 0.7 * x),
            tw: ta * (0.85 - 0.6 * x),
            psi_f: deg(60.0 + 60.0 * x),
            alpha_0: deg(-150.0 + 40.0 * x),
            wrist_cock: deg(70.0 + 40.0 * (1.0 - x)),
            gamma_f: deg(90.0 * (1.0 - 2.0 * x)),
            ..SwingParams::lin_2004()
        });
    }
    all
}

#[test]
fn sine_swings_batched_equal_scalar_bit_for_bit() {
    for (name, model) in models() {
        for (k, p) in params().into_iter().enumerate() {
            let swing = Swing::new(model, p).unwrap();
            for samples in GRIDS {
                assert_batched_equals_scalar(&format!("{name}, params #{k}"), &swing, samples);
            }
        }
    }
}

#[test]
fn motions_without_lane_formulas_batched_equal_scalar() {
    let model = Model::lin_2004()
        .with_gravity(Some(Gravity::standard(deg(60.0))))
        .unwrap();
    let sine = SineProfile::new(SwingParams::lin_2004(), model.links()).unwrap();
    let quintic = Swing::with_motion(model, QuinticProfile::from_sine(&sine)).unwrap();
    let times: Vec<f64> = (0..=150).map(|i| 0.002 * f64::from(i)).collect();
    let angles: Vec<Joints<f64>> = times.iter().map(|&t| sine.state(t).q).collect();
    let measured =
        TabulatedMotion::new(&Kinematics::new(times, angles).unwrap(), Smoothing::Gcv).unwrap();
    let tabulated = Swing::with_motion(model, measured).unwrap();
    for samples in GRIDS {
        assert_batched_equals_scalar("quintic", &quintic, samples);
        assert_batched_equals_scalar("tabulated", &tabulated, samples);
    }
}

#[test]
fn the_columns_are_the_time_series_in_order() {
    let swing = Swing::lin_2004();
    let mut columns = SampleColumns::new();
    swing.evaluate_into(5, &mut columns).unwrap();
    let names: Vec<&str> = columns.iter().map(|(c, _)| c.name).collect();
    let expected: Vec<&str> = TIME_SERIES.iter().map(|c| c.name).collect();
    assert_eq!(names, expected);
    // Reuse: a shorter grid replaces the longer one entirely.
    swing.evaluate_into(1001, &mut columns).unwrap();
    swing.evaluate_into(3, &mut columns).unwrap();
    assert_eq!(columns.column("t_s"), Some(&[0.0, 0.15, 0.3][..]));
}
