//! Benchmarks that run the pipeline, above `semcell-recon`; the numbers they report are
//! computed by `semcell-metrics`.
//!
//! - [`trials`]: timing trials of the online stage (the design's Figures 5.7-5.9), in
//!   three perception configurations, with per-stage times, summaries and figures.
//! - [`fusion`]: fusion speed of posed sequences (the live map's integrate path,
//!   occupancy alone, the whole live step) for peers on the same input.
//! - [`live`]: the live map's figures: stability and held-back frames on a real
//!   sequence, the synthetic sequences' figures against their truth.
//! - [`sweep`]: the segmenter at input sizes 64-512 on COCO boxes (the design's
//!   Table 5.2): PA/mPA/mIoU/fwIoU and time per size.
//!
//! ```
//! use semcell_bench::trials::Summary;
//! let s = Summary::of(&[1.0, 2.0, 3.0, 4.0]).unwrap();
//! assert_eq!(s.median_ms, 2.5); // numpy's linear median
//! assert_eq!(s.n, 4);
//! ```

pub mod fusion;
pub mod live;
pub mod sweep;
pub mod trials;
