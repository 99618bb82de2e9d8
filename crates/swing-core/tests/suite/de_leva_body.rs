//! The de Leva (1996) body the torque-driven optimiser swings (`optimize::body_model`, the capture
//! analysis' own mapping), re-derived by hand from the cited Table 4 rows (male) for an 80 kg,
//! 1.80 m golfer: each link's mass, mass centre and moment of inertia; the segments used weigh less
//! than the body; the thesis body is left alone; the published generators' torque–velocity curve has
//! its defining properties.

#![cfg(feature = "optimize")]

use swing_core::analysis::{BodySource, Golfer, Sex};
use swing_core::forward::{cited_peak_torque, GeneratorParams, GeneratorSwing, TorqueGenerator};
use swing_core::optimize::body_model;
use swing_core::{Coordinate, Link, Model};

const MASS: f64 = 80.0;
const HEIGHT: f64 = 1.80;

fn close(what: &str, ours: f64, hand: f64, tolerance: f64) {
    assert!(
        (ours - hand).abs() <= tolerance,
        "{what}: ours {ours}, hand calculation {hand} (tolerance {tolerance})"
    );
}

/// Link `which`'s mass, mass-centre distance and moment of inertia about its proximal joint (parallel
/// axes from its own centre) against the hand calculation's, to 1e-12.
fn close_link(which: &str, link: &Link, mass: f64, com_distance: f64, about_joint: f64) {
    close(&format!("m{which}"), link.mass, mass, 1e-12);
    close(&format!("d{which}"), link.com_distance, com_distance, 1e-12);
    close(
        &format!("I{which}"),
        link.inertia + link.mass * link.com_distance.powi(2),
        about_joint,
        1e-12,
    );
}

fn golfer() -> BodySource {
    BodySource::DeLeva(Golfer {
        mass_kg: MASS,
        height_m: HEIGHT,
        sex: Sex::Male,
        arms: Default::default(),
        hub: Default::default(),
    })
}

/// `m ½ ((r_s L)² + (r_t L)²)`: the analysis' in-plane moment (mean of the two transverse axes).
fn in_plane(m: f64, l: f64, r_sagittal: f64, r_transverse: f64) -> f64 {
    m * 0.5 * ((r_sagittal * l).powi(2) + (r_transverse * l).powi(2))
}

#[test]
fn links_match_a_hand_calculation_from_the_table_rows() {
    let thesis = Model::lin_2004();
    let links = *body_model(&golfer(), &thesis).unwrap().links();
    let t = thesis.links();
    let scale = HEIGHT / 1.741;
    // Hub link: upper trunk SUPR–XYPH, 15.96 % of the mass, 170.7 mm, longitudinal r 65.9 %.
    let m1 = 0.1596 * MASS;
    close("m1", links.shoulder.mass, m1, 1e-12);
    close("d1", links.shoulder.com_distance, 0.0, 0.0);
    close(
        "I1",
        links.shoulder.inertia,
        m1 * (0.659 * 0.1707 * scale).powi(2),
        1e-12,
    );
    close("L1", links.shoulder.length, t.shoulder.length, 0.0);
    // Arm link: the lead upper arm (2.71 %, 281.7 mm, CM 57.72 %, r 28.5/26.9 %) and forearm
    // (1.62 %, 268.9 mm, CM 45.74 %, r 27.6/26.5 %), shoulder to wrist.
    let (m_ua, l_ua) = (0.0271 * MASS, 0.2817 * scale);
    let (m_fa, l_fa) = (0.0162 * MASS, 0.2689 * scale);
    let (c_ua, c_fa) = (0.5772 * l_ua, l_ua + 0.4574 * l_fa);
    let m2 = m_ua + m_fa;
    let d2 = (m_ua * c_ua + m_fa * c_fa) / m2;
    let about_shoulder = in_plane(m_ua, l_ua, 0.285, 0.269)
        + m_ua * c_ua * c_ua
        + in_plane(m_fa, l_fa, 0.276, 0.265)
        + m_fa * c_fa * c_fa;
    close("L2", links.arm.length, l_ua + l_fa, 1e-12);
    close_link("2 (about the shoulder)", &links.arm, m2, d2, about_shoulder);
    // Club link: the thesis shaft's 0.1 kg as a uniform rod over L3, and the lead hand (0.61 %,
    // WJC–MET3 86.2 mm, CM 79.00 %, r 62.8/51.3 %) out along the shaft from the wrist.
    let (m_s, l3) = (t.shaft.mass, t.shaft.length);
    let (m_h, l_h) = (0.0061 * MASS, 0.0862 * scale);
    let m3 = m_s + m_h;
    let d3 = (m_s * 0.5 * l3 + m_h * 0.79 * l_h) / m3;
    let about_wrist = m_s * l3 * l3 / 12.0
        + m_s * (0.5 * l3).powi(2)
        + in_plane(m_h, l_h, 0.628, 0.513)
        + m_h * (0.79 * l_h).powi(2);
    close_link("3 (about the wrist)", &links.shaft, m3, d3, about_wrist);
}

#[test]
fn the_segments_used_weigh_less_than_the_body_and_the_thesis_body_is_unchanged() {
    let thesis = Model::lin_2004();
    let links = *body_model(&golfer(), &thesis).unwrap().links();
    let body_part =
        links.shoulder.mass + links.arm.mass + links.shaft.mass - thesis.links().shaft.mass;
    close(
        "segments' mass",
        body_part,
        (0.1596 + 0.0271 + 0.0162 + 0.0061) * MASS,
        1e-9,
    );
    assert!(body_part < MASS, "segments {body_part} kg, body {MASS} kg");
    assert_eq!(body_model(&BodySource::Thesis, &thesis).unwrap(), thesis);
}

#[test]
fn a_golfer_out_of_range_is_refused_naming_the_value() {
    for (mass, height, name) in [(10.0, 1.8, "body_mass"), (80.0, f64::NAN, "height")] {
        let body = BodySource::DeLeva(Golfer {
            mass_kg: mass,
            height_m: height,
            sex: Sex::Male,
            arms: Default::default(),
            hub: Default::default(),
        });
        let message = body_model(&body, &Model::lin_2004())
            .unwrap_err()
            .to_string();
        assert!(
            message.contains(name),
            "mass {mass}, height {height}: {message}"
        );
    }
}

#[test]
fn published_generators_have_the_torque_velocity_curve_of_thesis_eq_1_16() {
    let swing = GeneratorSwing::published(1.0, [0.0; 3], true, core::f64::consts::FRAC_PI_2);
    let params: [GeneratorParams; 3] = [swing.hub, swing.shoulder, swing.wrist.unwrap()];
    for (joint, p) in [Coordinate::Psi, Coordinate::Alpha, Coordinate::Beta]
        .into_iter()
        .zip(params)
    {
        if let Some(range) = cited_peak_torque(joint) {
            close(
                "Tmax = the cited central value",
                p.max_torque,
                range.value,
                1e-12,
            );
            assert!(
                range.low < range.value && range.value < range.high,
                "{range:?}"
            );
        }
        let g = TorqueGenerator::new(p).unwrap();
        close("f(0)", g.velocity_factor(0.0), 1.0, 1e-15);
        close("f(ωmax)", g.velocity_factor(p.max_velocity), 0.0, 0.0);
        let mut previous = f64::INFINITY;
        for i in 0..=200 {
            let omega = p.max_velocity * f64::from(i) / 200.0;
            let f = g.velocity_factor(omega);
            assert!(f <= previous, "{joint:?}: f({omega}) = {f} > {previous}");
            let hill = (p.max_velocity - omega) / (p.max_velocity + p.curvature * omega);
            close("Hill hyperbola", f, hill, 1e-12);
            previous = f;
        }
    }
    // The shoulder's isometric Tmax turns back into the measured 116.7 N·m at 60 °/s.
    let shoulder = TorqueGenerator::new(swing.shoulder).unwrap();
    let measured = swing.shoulder.max_torque * shoulder.velocity_factor(60f64.to_radians());
    close("shoulder torque at 60 °/s", measured, 116.7, 1e-9);
}
