//! A swing's time series held column by column (structure of arrays), filled by the batched
//! evaluation: every grid sample computed once, four at a time, for the columns and the summary alike.

use crate::columns::{self, Column, TIME_SERIES};
use crate::error::{Error, Result};
use crate::lanes::{Batch, Lane};
use crate::limits::MAX_GRID_SAMPLES;
use crate::motion::Motion;
use crate::sample::{Sample, SamplePlan};
use crate::summary::{SummaryBuilder, SwingSummary};
use crate::swing::Swing;
use alloc::vec::Vec;

/// The time series of one swing, column by column: for each [`TIME_SERIES`] column, one value per grid
/// sample, in the column's unit. Filled by [`Swing::evaluate_into`]; reusing one buffer for many swings
/// allocates only when a grid is longer than any before.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SampleColumns {
    /// One vector per column, in [`TIME_SERIES`] order (empty before the first evaluation).
    columns: Vec<Vec<f64>>,
}

impl SampleColumns {
    /// An empty buffer.
    pub fn new() -> Self {
        Self::default()
    }

    /// Samples per column.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Whether no swing has been evaluated into it yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of [`TIME_SERIES`]`[index]`, one per sample, or `None` beyond the last column.
    pub fn get(&self, index: usize) -> Option<&[f64]> {
        self.columns.get(index).map(Vec::as_slice)
    }

    /// The values of the column named `name` (a [`TIME_SERIES`] name), one per sample.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.get(TIME_SERIES.iter().position(|c| c.name == name)?)
    }

    /// Every column with its definition, in [`TIME_SERIES`] order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static Column, &[f64])> + '_ {
        TIME_SERIES
            .iter()
            .zip(self.columns.iter().map(Vec::as_slice))
    }

    /// Sample `index` across the columns, in [`TIME_SERIES`] order (one CSV record).
    ///
    /// # Panics
    /// When `index ≥ len()`.
    pub fn row(&self, index: usize) -> impl Iterator<Item = f64> + '_ {
        self.columns.iter().map(move |column| column[index])
    }

    /// Emptied, with room for `samples` samples per column.
    fn reset(&mut self, samples: usize) {
        self.columns.resize_with(TIME_SERIES.len(), Vec::new);
        for column in &mut self.columns {
            column.clear();
            column.reserve(samples);
        }
    }

    /// Appends the first `len` samples of every column of `block`.
    fn append(&mut self, block: &Block) {
        for (column, values) in self.columns.iter_mut().zip(&block.values) {
            column.extend_from_slice(&values[..block.len]);
        }
    }
}

/// Samples a [`Block`] holds: 64 × 47 values, 24 kB, stays in the L1 cache.
const BLOCK: usize = 64;

/// The columns of the next few grid samples, gathered before they go to [`SampleColumns`]: writing 47
/// columns a chunk at a time would keep 47 store streams open, more than the caches track; a block
/// is copied out column by column in runs of [`BLOCK`] values.
struct Block {
    values: [[f64; BLOCK]; TIME_SERIES.len()],
    len: usize,
}

impl Block {
    /// Appends the first `count` lanes of `sample`; false once full.
    #[inline]
    fn push(&mut self, count: usize, sample: &Sample<Batch>) -> bool {
        let (values, len) = (&mut self.values, self.len);
        columns::lane_values(sample, |index, value| {
            let lanes = value.to_array();
            // A whole chunk is a fixed-size copy the compiler inlines; only the last may be shorter.
            if count == lanes.len() {
                values[index][len..len + lanes.len()].copy_from_slice(&lanes);
            } else {
                values[index][len..len + count].copy_from_slice(&lanes[..count]);
            }
        });
        self.len += count;
        self.len + Batch::LANES <= BLOCK
    }
}

impl<P: Motion> Swing<P> {
    /// Evaluates every sample of the `samples`-point grid (0 to `ta`, both ends) once, four at a time
    /// in SIMD lanes, writing the time series into `columns` (replacing what it held) and returning the
    /// whole-swing summary of the same samples. The values are those of [`Self::sample`] and
    /// [`Self::summary`], bit for bit.
    ///
    /// # Errors
    /// [`Error::TooFewSamples`] below 2 samples; [`Error::OutOfRange`] above
    /// [`MAX_GRID_SAMPLES`] (the memory it would take: 8 bytes per column and sample).
    pub fn evaluate_into(
        &self,
        samples: usize,
        columns: &mut SampleColumns,
    ) -> Result<SwingSummary> {
        crate::dispatch::fastest(
            #[inline(always)]
            || self.evaluate_into_portable(samples, columns),
        )
    }

    /// [`Self::evaluate_into`] in whichever instruction set the caller runs (the body that
    /// [`crate::dispatch::fastest`] compiles twice).
    #[inline(always)]
    pub(crate) fn evaluate_into_portable(
        &self,
        samples: usize,
        columns: &mut SampleColumns,
    ) -> Result<SwingSummary> {
        if samples > MAX_GRID_SAMPLES {
            return Err(Error::OutOfRange {
                name: "samples",
                value: samples as f64,
                min: 2.0,
                max: MAX_GRID_SAMPLES as f64,
                unit: "",
            });
        }
        let grid = self.grid(samples)?;
        let mut builder = SummaryBuilder::new(samples, self.duration(), self.model().convention())?;
        columns.reset(samples);
        let mut block = Block {
            values: [[0.0; BLOCK]; TIME_SERIES.len()],
            len: 0,
        };
        // Inlined for the dispatched copy's target features (see `Swing::summary_portable`).
        self.for_each_chunk(
            &grid,
            SamplePlan::FULL,
            #[inline(always)]
            |first, count, sample| {
                if !block.push(count, sample) {
                    columns.append(&block);
                    block.len = 0;
                }
                self.summarize_chunk(&mut builder, &grid, (first, count), sample);
            },
        );
        columns.append(&block);
        builder.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_addressed_by_index_and_name_and_rows_cut_across_them() {
        let swing = Swing::lin_2004();
        let mut columns = SampleColumns::new();
        assert!(columns.is_empty());
        swing.evaluate_into(7, &mut columns).unwrap();
        assert_eq!(columns.len(), 7);
        assert_eq!(columns.column("t_s"), columns.get(0));
        assert_eq!(columns.get(0).unwrap().last(), Some(&0.3));
        assert!(columns.get(TIME_SERIES.len()).is_none() && columns.column("t").is_none());
        assert_eq!(columns.iter().count(), TIME_SERIES.len());
        let row: Vec<f64> = columns.row(6).collect();
        assert_eq!(row.len(), TIME_SERIES.len());
        assert_eq!(row[0], 0.3);
    }

    #[test]
    fn grids_beyond_the_limit_are_refused_before_allocating() {
        let err = Swing::lin_2004()
            .evaluate_into(MAX_GRID_SAMPLES + 1, &mut SampleColumns::new())
            .unwrap_err();
        assert_eq!(
            err.to_string(),
            "samples = 100002 is outside the accepted range [2, 100001]"
        );
    }
}
