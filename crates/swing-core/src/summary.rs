//! Whole-swing results over a uniform time grid: extremes with their times, impact values, and
//! generalised work and angular impulse by quadrature — accumulated sample by sample, no allocation.

use crate::coords::Joints;
use crate::error::{Error, Result};
use crate::lanes::{Lane, MAX_LANES};
use crate::params::Convention;
use crate::sample::Sample;

/// A value and the time it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Extremum {
    /// The value, in the unit of the quantity tracked.
    pub value: f64,
    /// When it occurs, s.
    pub time: f64,
}

/// The smallest and largest value of a quantity over the grid, with their times.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Extremes {
    /// The minimum (most negative) value and its time.
    pub min: Extremum,
    /// The maximum value and its time.
    pub max: Extremum,
}

impl Extremes {
    /// Extremes of a single observation.
    pub fn new(time: f64, value: f64) -> Self {
        let e = Extremum { value, time };
        Extremes { min: e, max: e }
    }

    /// Takes one more observation into account; the earliest time wins ties.
    pub fn update(&mut self, time: f64, value: f64) {
        if value < self.min.value {
            self.min = Extremum { value, time };
        }
        if value > self.max.value {
            self.max = Extremum { value, time };
        }
    }

    /// Whichever of min and max is larger in magnitude (the signed peak); max on a tie.
    pub fn peak(&self) -> Extremum {
        if -self.min.value > self.max.value {
            self.min
        } else {
            self.max
        }
    }
}

/// Which quadrature rule the integrals used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Quadrature {
    /// Two samples: the trapezoid rule, error O(h²).
    Trapezoid,
    /// An even number of intervals: composite Simpson, error O(h⁴) where the integrand is smooth.
    Simpson,
    /// An odd number of intervals (≥ 3): Simpson on all but the last three, Simpson's 3/8 on those; O(h⁴).
    SimpsonThreeEighths,
}

impl Quadrature {
    /// The rule used for `samples` equally spaced samples (`samples ≥ 2`).
    pub fn for_samples(samples: usize) -> Self {
        match samples.saturating_sub(1) {
            0 | 1 => Quadrature::Trapezoid,
            n if n % 2 == 0 => Quadrature::Simpson,
            _ => Quadrature::SimpsonThreeEighths,
        }
    }

    /// The weight of sample `index` of `samples`, in units of the step `h`.
    pub fn weight(self, index: usize, samples: usize) -> f64 {
        let intervals = samples - 1;
        let simpson = |i: usize, n: usize| {
            if i == 0 || i == n {
                1.0 / 3.0
            } else if i % 2 == 1 {
                4.0 / 3.0
            } else {
                2.0 / 3.0
            }
        };
        match self {
            Quadrature::Trapezoid => 0.5,
            Quadrature::Simpson => simpson(index, intervals),
            Quadrature::SimpsonThreeEighths => {
                let split = intervals - 3;
                let head = if index <= split && split > 0 {
                    simpson(index, split)
                } else {
                    0.0
                };
                let tail = if index >= split {
                    [3.0, 9.0, 9.0, 3.0][index - split] / 8.0
                } else {
                    0.0
                };
                head + tail
            }
        }
    }
}

/// What a whole swing comes to, over a uniform grid of `samples` instants from 0 to `ta`.
///
/// Work `∫ Q_i q̇_i dt` (J) and angular impulse `∫ Q_i dt` (N·m·s) use [`Quadrature`]. The sine
/// profile's jerk jumps at `tr` and `tw`, so near those instants the integrand has a kink and the rule
/// falls to O(h²) there; the work–energy test measures the resulting error (see the crate docs).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SwingSummary {
    /// Number of grid samples, including both ends.
    pub samples: usize,
    /// The convention κ the moments were computed with.
    pub convention: Convention,
    /// The quadrature rule used for work and impulse.
    pub quadrature: Quadrature,
    /// Extremes of the thesis' four generalised forces `Q` (for the absolute angles), N·m.
    pub moments: Joints<Extremes>,
    /// Extremes of the joint torques `(τ_hub, τ_shoulder, τ_wrist, τ_roll)` on the relative joint
    /// angles ([`crate::joint`]), N·m.
    pub joint_torques: Joints<Extremes>,
    /// Extremes of the club-head tensor's part of the wrist-release moment, `κ Q_β,head`, N·m.
    pub head_release_moment: Extremes,
    /// Extremes of the generalised powers `Q_i q̇_i`, W.
    pub power: Joints<Extremes>,
    /// Extremes of the joint powers `τ_j θ̇_j`, W.
    pub joint_power: Joints<Extremes>,
    /// Extremes of the club-head speed, m/s.
    pub club_head_speed: Extremes,
    /// Generalised work `∫ Q_i q̇_i dt` per coordinate, J (not a joint's work).
    pub work: Joints<f64>,
    /// Joint work `∫ τ_j θ̇_j dt` per joint (hub, shoulder, wrist release, wrist roll), J, by the
    /// same quadrature as [`Self::work`]; it adds up to the same total.
    pub joint_work: Joints<f64>,
    /// Angular impulse per coordinate, N·m·s.
    pub impulse: Joints<f64>,
    /// The first sample (t = 0).
    pub start: Sample,
    /// The last sample (t = ta): impact.
    pub impact: Sample,
}

impl SwingSummary {
    /// Total work of the four joints, J (the sum of the generalised work `Σ ∫ Q_i q̇_i dt`).
    pub fn total_work(&self) -> f64 {
        self.work.psi + self.work.alpha + self.work.beta + self.work.gamma
    }

    /// Total joint work `Σ ∫ τ_j θ̇_j dt`, J: [`Self::total_work`] split by joint instead of by
    /// coordinate (equal up to rounding).
    pub fn total_joint_work(&self) -> f64 {
        self.joint_work.psi + self.joint_work.alpha + self.joint_work.beta + self.joint_work.gamma
    }

    /// Change of mechanical energy `(T + V)(ta) − (T + V)(0)`, J; equals [`Self::total_work`] (work–energy theorem).
    pub fn energy_change(&self) -> f64 {
        (self.impact.kinetic_energy + self.impact.potential_energy)
            - (self.start.kinetic_energy + self.start.potential_energy)
    }
}

/// One sample's moments, N·m: the generalised forces `Q` and the joint torques `τ`.
struct Forces {
    generalized: Joints<f64>,
    joint: Joints<f64>,
}

/// One sample's powers, W: generalised (`Q_i q̇_i`) and joint (`τ_j θ̇_j`).
struct Powers {
    generalized: Joints<f64>,
    joint: Joints<f64>,
}

/// Builds a [`SwingSummary`] one sample at a time, so a caller writing a time series computes each sample once.
#[derive(Debug, Clone)]
pub struct SummaryBuilder {
    samples: usize,
    step: f64,
    quadrature: Quadrature,
    convention: Convention,
    next: usize,
    state: Option<SwingSummary>,
}

impl SummaryBuilder {
    /// Prepares for `samples` samples evenly spaced over `[0, duration]`.
    ///
    /// # Errors
    /// [`Error::TooFewSamples`] when `samples < 2`.
    pub fn new(samples: usize, duration: f64, convention: Convention) -> Result<Self> {
        if samples < 2 {
            return Err(Error::TooFewSamples {
                count: samples,
                min: 2,
            });
        }
        Ok(SummaryBuilder {
            samples,
            step: duration / (samples - 1) as f64,
            quadrature: Quadrature::for_samples(samples),
            convention,
            next: 0,
            state: None,
        })
    }

    /// Adds the next sample of the grid (they must come in order, `samples` of them).
    /// Samples beyond the announced count are counted but ignored; [`Self::finish`] then reports the mismatch.
    pub fn push(&mut self, sample: &Sample) {
        self.push_lanes(sample, 1, |_| *sample);
    }

    /// Adds the next `count` samples of the grid, held in the first `count` lanes of `sample`, in
    /// lane order: the same updates, in the same order, as `count` calls of [`Self::push`].
    /// `scalar(lane)` gives that lane's sample as an `f64` [`Sample`]; it is called only for the first
    /// and the last grid sample, which the summary keeps whole.
    // Always inlined, so the AVX2 copy of the loop (crate::dispatch) compiles it for AVX2 too.
    #[inline(always)]
    pub(crate) fn push_lanes<L: Lane>(
        &mut self,
        sample: &Sample<L>,
        count: usize,
        scalar: impl Fn(usize) -> Sample,
    ) {
        // The joint maps are lane-wise too: the same operations as on each lane's `f64`s, so the same
        // bits, four at a time. Unpacked once per chunk (a lane read per value and lane costs more
        // than the update).
        let unpack = |x: L| -> [f64; MAX_LANES] { core::array::from_fn(|i| x.lane(i % L::LANES)) };
        let (m, p) = (sample.moments.map(unpack), sample.power.map(unpack));
        let tau = crate::joint::joint_from_generalized(&sample.moments).map(unpack);
        let joint_p = crate::joint::joint_powers(&sample.moments, &sample.state.qd).map(unpack);
        let [t, head, speed] =
            [sample.t(), sample.head.release, sample.club_head_speed()].map(unpack);
        for lane in 0..count {
            let at = |x: [f64; MAX_LANES]| x[lane];
            let values = (head[lane], speed[lane]);
            let forces = Forces {
                generalized: m.map(at),
                joint: tau.map(at),
            };
            let powers = Powers {
                generalized: p.map(at),
                joint: joint_p.map(at),
            };
            self.push_values(t[lane], forces, powers, values, || scalar(lane));
        }
    }

    /// One sample's contribution: time `t` (s), generalised forces and joint torques (N·m), powers (W), the head's part
    /// of `Q_β` (N·m) with the club-head speed (m/s), and the whole sample for the ends of the grid.
    // Always inlined into `push_lanes`, for the same reason.
    #[inline(always)]
    fn push_values(
        &mut self,
        t: f64,
        Forces {
            generalized: moments,
            joint: joint_torques,
        }: Forces,
        Powers {
            generalized: power,
            joint: joint_power,
        }: Powers,
        (head_release, speed): (f64, f64),
        whole: impl FnOnce() -> Sample,
    ) {
        if self.next >= self.samples {
            self.next += 1;
            return;
        }
        let w = self.quadrature.weight(self.next, self.samples) * self.step;
        match &mut self.state {
            None => {
                let first = whole();
                self.state = Some(SwingSummary {
                    samples: self.samples,
                    convention: self.convention,
                    quadrature: self.quadrature,
                    moments: moments.map(|q| Extremes::new(t, q)),
                    joint_torques: joint_torques.map(|tau| Extremes::new(t, tau)),
                    head_release_moment: Extremes::new(t, head_release),
                    power: power.map(|p| Extremes::new(t, p)),
                    joint_power: joint_power.map(|p| Extremes::new(t, p)),
                    club_head_speed: Extremes::new(t, speed),
                    work: power.map(|p| w * p),
                    joint_work: joint_power.map(|p| w * p),
                    impulse: moments.map(|q| w * q),
                    start: first,
                    impact: first,
                });
            }
            Some(s) => {
                for c in crate::Coordinate::ALL {
                    s.moments[c].update(t, moments[c]);
                    s.power[c].update(t, power[c]);
                    s.work[c] += w * power[c];
                    s.joint_torques[c].update(t, joint_torques[c]);
                    s.joint_power[c].update(t, joint_power[c]);
                    s.joint_work[c] += w * joint_power[c];
                    s.impulse[c] += w * moments[c];
                }
                s.head_release_moment.update(t, head_release);
                s.club_head_speed.update(t, speed);
                if self.next + 1 == self.samples {
                    s.impact = whole();
                }
            }
        }
        self.next += 1;
    }

    /// The summary, once every sample has been pushed.
    ///
    /// # Errors
    /// [`Error::SampleCountMismatch`] when more or fewer samples were pushed than announced.
    pub fn finish(self) -> Result<SwingSummary> {
        match self.state {
            Some(s) if self.next == self.samples => Ok(s),
            _ => Err(Error::SampleCountMismatch {
                expected: self.samples,
                pushed: self.next,
            }),
        }
    }
}
