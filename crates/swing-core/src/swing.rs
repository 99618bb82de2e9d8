//! A model driven by a prescribed motion: evaluation at any time, uniform grids and whole-swing summaries.

use crate::error::{Error, Result};
use crate::lanes::{Batch, Lane};
use crate::limits::{MAX_DURATION, MIN_PHASE};
use crate::model::Model;
use crate::motion::{DerivedConstants, Motion, SineProfile, SwingParams};
use crate::sample::{Sample, SamplePlan};
use crate::summary::{SummaryBuilder, SwingSummary};

/// A validated, immutable swing: a [`Model`] moving along a prescribed [`Motion`] (by default the thesis' sine profile).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Swing<P = SineProfile> {
    model: Model,
    motion: P,
}

impl Swing<SineProfile> {
    /// The thesis' sine profile with `params` on `model`.
    ///
    /// # Errors
    /// Every rule of [`SineProfile::new`].
    pub fn new(model: Model, params: SwingParams) -> Result<Self> {
        let motion = SineProfile::new(params, model.links())?;
        Ok(Swing { model, motion })
    }

    /// The thesis' standard swing: [`Model::lin_2004`] (κ = 2) with [`SwingParams::lin_2004`].
    pub fn lin_2004() -> Self {
        Swing {
            model: Model::lin_2004(),
            motion: SineProfile::lin_2004(),
        }
    }

    /// The inputs of the sine profile.
    pub fn params(&self) -> &SwingParams {
        self.motion.params()
    }

    /// The derived constants P, R, S, W, β(tr), α̇(tr), α̈(tr) (thesis Table 3.7).
    pub fn constants(&self) -> &DerivedConstants {
        self.motion.constants()
    }
}

impl<P: Motion> Swing<P> {
    /// Any motion profile on `model`.
    ///
    /// # Errors
    /// [`Error::InvalidDuration`] when the profile's duration is not finite or outside
    /// `[2 ms, 100 s]` ([`crate::limits`]).
    pub fn with_motion(model: Model, motion: P) -> Result<Self> {
        let duration = motion.duration();
        if !(duration.is_finite() && (2.0 * MIN_PHASE..=MAX_DURATION).contains(&duration)) {
            return Err(Error::InvalidDuration {
                duration,
                min: 2.0 * MIN_PHASE,
                max: MAX_DURATION,
            });
        }
        Ok(Swing { model, motion })
    }

    /// The mechanical model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The prescribed motion.
    pub fn motion(&self) -> &P {
        &self.motion
    }

    /// The downswing time `ta` (impact), s.
    pub fn duration(&self) -> f64 {
        self.motion.duration()
    }

    /// Everything at time `t` (s).
    ///
    /// # Errors
    /// [`Error::TimeOutsideSwing`] unless `0 ≤ t ≤ ta`.
    pub fn sample(&self, t: f64) -> Result<Sample> {
        let duration = self.duration();
        if !(t >= 0.0 && t <= duration) {
            return Err(Error::TimeOutsideSwing { t, duration });
        }
        Ok(self.sample_in_range(t))
    }

    fn sample_in_range(&self, t: f64) -> Sample {
        Sample::new(&self.model, &self.motion.state(t))
    }

    /// The grid of `samples` instants evaluated four at a time in SIMD lanes, in order: `visit(first,
    /// count, sample)` gets what `plan` names of grid samples `first .. first + count` in the first
    /// `count` lanes. A short
    /// last chunk repeats its last instant in the lanes it does not use. Each lane holds the bits
    /// [`Self::sample`] gives for its instant.
    #[inline(always)]
    pub(crate) fn for_each_chunk(
        &self,
        grid: &TimeGrid,
        plan: SamplePlan,
        mut visit: impl FnMut(usize, usize, &Sample<Batch>),
    ) {
        let samples = grid.samples;
        let mut first = 0;
        while first < samples {
            let count = (samples - first).min(Batch::LANES);
            let t = Batch::from_fn(|lane| grid.time((first + lane).min(samples - 1)));
            visit(
                first,
                count,
                &Sample::planned(&self.model, &self.motion.state_lanes(t), plan),
            );
            first += count;
        }
    }

    /// Feeds `builder` with the chunk `sample` of grid samples `first .. first + count`.
    #[inline(always)]
    pub(crate) fn summarize_chunk(
        &self,
        builder: &mut SummaryBuilder,
        grid: &TimeGrid,
        (first, count): (usize, usize),
        sample: &Sample<Batch>,
    ) {
        builder.push_lanes(sample, count, |lane| {
            self.sample_in_range(grid.time(first + lane))
        });
    }

    /// A uniform grid of `samples` times from 0 to `ta`, both ends included.
    ///
    /// # Errors
    /// [`Error::TooFewSamples`] when `samples < 2`.
    pub fn grid(&self, samples: usize) -> Result<TimeGrid> {
        TimeGrid::new(self.duration(), samples)
    }

    /// The swing evaluated on [`Self::grid`], lazily (no allocation).
    ///
    /// # Errors
    /// As [`Self::grid`].
    pub fn samples(&self, samples: usize) -> Result<impl ExactSizeIterator<Item = Sample> + '_> {
        Ok(self.grid(samples)?.map(move |t| self.sample_in_range(t)))
    }

    /// Extremes, impact values, work and impulse over `samples` grid points.
    ///
    /// # Errors
    /// As [`Self::grid`].
    pub fn summary(&self, samples: usize) -> Result<SwingSummary> {
        crate::dispatch::fastest(
            #[inline(always)]
            || self.summary_portable(samples),
        )
    }

    /// [`Self::summary`] in whichever instruction set the caller runs (the body that
    /// [`crate::dispatch::fastest`] compiles twice).
    #[inline(always)]
    pub(crate) fn summary_portable(&self, samples: usize) -> Result<SwingSummary> {
        let mut builder = SummaryBuilder::new(samples, self.duration(), self.model.convention())?;
        let grid = self.grid(samples)?;
        // Only what the summary reads between the grid's ends (it evaluates the two ends whole).
        // Always inlined, as the loop around it: a closure is compiled with the target features of the
        // function it is written in, so a call left out of line would run the baseline build of the
        // summary's updates inside the AVX2 copy of the loop (crate::dispatch).
        self.for_each_chunk(
            &grid,
            SamplePlan::SUMMARY,
            #[inline(always)]
            |first, count, sample| {
                self.summarize_chunk(&mut builder, &grid, (first, count), sample);
            },
        );
        builder.finish()
    }
}

/// `samples` equally spaced instants over `[0, duration]`; the last is exactly `duration`.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeGrid {
    duration: f64,
    samples: usize,
    next: usize,
}

impl TimeGrid {
    /// # Errors
    /// [`Error::TooFewSamples`] when `samples < 2`.
    pub fn new(duration: f64, samples: usize) -> Result<Self> {
        if samples < 2 {
            return Err(Error::TooFewSamples {
                count: samples,
                min: 2,
            });
        }
        Ok(TimeGrid {
            duration,
            samples,
            next: 0,
        })
    }

    /// The time of sample `index`, s.
    pub fn time(&self, index: usize) -> f64 {
        if index + 1 >= self.samples {
            self.duration
        } else {
            self.duration * index as f64 / (self.samples - 1) as f64
        }
    }

    /// The spacing `h`, s.
    pub fn step(&self) -> f64 {
        self.duration / (self.samples - 1) as f64
    }
}

impl Iterator for TimeGrid {
    type Item = f64;
    fn next(&mut self) -> Option<f64> {
        if self.next >= self.samples {
            return None;
        }
        let t = self.time(self.next);
        self.next += 1;
        Some(t)
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.samples - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for TimeGrid {}
