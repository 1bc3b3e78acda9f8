//! Spending the thread budget on the crops of one frame: the crops are independent, so
//! they run side by side on the segmenter's lanes (one worker thread each, a lane's
//! share of the threads), which uses the cores better than threads inside one small run.
//!
//! Wall time for `n` crops of one-thread time `t1` (and `t2` for one crop on two
//! threads) on two lanes (ARCHITECTURE.md, Segmentation, "Threads"):
//! - even `n`: `n/2 · t1`, the lanes side by side;
//! - one crop: `t2`, alone with the whole budget;
//! - odd `n ≥ 3` with the model cut in two ([`Segmenter::split`], parts of about
//!   `t1/2`): lane 0 runs the odd crop's head first, then takes whole crops; the lane
//!   that first finds no whole crop left runs the odd crop's tail. Both lanes finish at
//!   about `n/2 · t1`, against `(n-1)/2 · t1 + t2` with the odd crop alone on both
//!   threads at the end (the schedule without a cut, and with more lanes: a crop that
//!   would run alone, `n % lanes == 1`, runs last with the whole budget).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Mutex};
use std::time::Instant;

use semcell_core::{BBox, Mask, PixelWindow, RgbImage};

use super::two_stage::{crop_input, crop_mask, crop_output_mask, SegmentTimings};
use super::{SegmentConfig, SegmentError, Segmenter};
use crate::backend::{RunWidth, SplitModel, Tensor};

/// The segmenter's full-image masks of `jobs` (box, segmenter class), in order, each as
/// [`super::segmenter_mask`] makes it, scheduled on the segmenter's lanes as the module
/// says. Stage times are summed over the crops into `timings` (so with several lanes
/// they add up to more than the wall time).
pub fn segmenter_masks(
    image: &RgbImage,
    jobs: &[(BBox, usize)],
    seg: &Segmenter,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Vec<Mask>, SegmentError> {
    let lanes = seg.lanes();
    let alone = usize::from(lanes > 1 && jobs.len() % lanes == 1);
    if let Some(split) = seg.split().filter(|_| alone == 1 && jobs.len() > 1) {
        return masks_in_lanes(image, jobs, seg, Some(split), config, timings);
    }
    let (side_by_side, last) = jobs.split_at(jobs.len() - alone);
    let mut masks = masks_in_lanes(image, side_by_side, seg, None, config, timings)?;
    for (bbox, class) in last {
        let how = (None, RunWidth::Budget);
        masks.push(crop_mask(image, bbox, seg, *class, config, timings, how)?);
    }
    Ok(masks)
}

/// The head's result for the odd crop: its window in the image and the tensor at the
/// cut, or `None` when the box is outside the image.
type Head = Result<Option<(PixelWindow, Tensor)>, SegmentError>;

/// `jobs` on `lanes.min(jobs)` workers, each crop with a lane's threads (the whole
/// budget when one worker is all there is); with `split`, the last job is the odd crop
/// run in two parts as the module says.
fn masks_in_lanes(
    image: &RgbImage,
    jobs: &[(BBox, usize)],
    seg: &Segmenter,
    split: Option<&SplitModel>,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Vec<Mask>, SegmentError> {
    let workers = seg.lanes().min(jobs.len());
    if workers <= 1 {
        return jobs
            .iter()
            .map(|(bbox, class)| {
                let how = (None, RunWidth::Budget);
                crop_mask(image, bbox, seg, *class, config, timings, how)
            })
            .collect();
    }
    let whole = jobs.len() - usize::from(split.is_some());
    let next = AtomicUsize::new(0);
    let tail_taken = AtomicBool::new(false);
    let (head_tx, head_rx) = mpsc::sync_channel::<Head>(1);
    let head_rx = Mutex::new(head_rx);
    // Worker 0 owns the sender, so that the tail's wait ends even if the head panics.
    let work = |head_tx: Option<mpsc::SyncSender<Head>>| {
        let mut t = SegmentTimings::default();
        let mut done = Vec::new();
        if let (Some(tx), Some(split)) = (head_tx, split) {
            let (bbox, _) = &jobs[whole];
            // A send fails only when no worker is left to run the tail: nothing to do.
            let _ = tx.send(run_head(image, bbox, seg, split, config, &mut t));
        }
        loop {
            let i = next.fetch_add(1, Ordering::Relaxed);
            let Some((bbox, class)) = jobs[..whole].get(i) else {
                break;
            };
            let how = (None, RunWidth::Lane);
            let mask = crop_mask(image, bbox, seg, *class, config, &mut t, how);
            let failed = mask.is_err();
            done.push((i, mask));
            if failed {
                // The others stop at their next crop.
                next.store(jobs.len(), Ordering::Relaxed);
                break;
            }
        }
        if let Some(split) = split.filter(|_| !tail_taken.swap(true, Ordering::Relaxed)) {
            let head = head_rx
                .lock()
                .map_err(|_| ())
                .and_then(|rx| rx.recv().map_err(|_| ()));
            let (bbox, class) = &jobs[whole];
            let mask = match head {
                Ok(head) => run_tail(head, image, bbox, seg, split, *class, config, &mut t),
                Err(()) => panic!("the worker running the odd crop's head panicked"),
            };
            done.push((whole, mask));
        }
        (done, t)
    };
    let results: Vec<_> = std::thread::scope(|scope| {
        let mut head_tx = Some(head_tx);
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                let tx = head_tx.take();
                scope.spawn(|| work(tx))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a segmentation worker panicked"))
            .collect()
    });
    let mut masks: Vec<Option<Result<Mask, SegmentError>>> = jobs.iter().map(|_| None).collect();
    for (done, t) in results {
        *timings += t;
        for (i, mask) in done {
            masks[i] = Some(mask);
        }
    }
    // Crops are taken in order, so every crop before a failed one ran: the first error
    // in job order is the one a sequential loop reports.
    masks
        .into_iter()
        .map(|m| m.expect("every crop before a failure ran"))
        .collect()
}

/// The odd crop's first part: crop, prepare, run the head on one lane.
fn run_head(
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    split: &SplitModel,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Head {
    let Some(crop) = crop_input(image, bbox, seg, config, None, timings)? else {
        return Ok(None);
    };
    let t0 = Instant::now();
    let middle = split.run_head(crop.input)?;
    timings.inference += t0.elapsed();
    Ok(Some((crop.window, middle)))
}

/// The odd crop's second part: the tail on the head's tensor, then the mask.
#[allow(clippy::too_many_arguments)]
fn run_tail(
    head: Head,
    image: &RgbImage,
    bbox: &BBox,
    seg: &Segmenter,
    split: &SplitModel,
    class: usize,
    config: &SegmentConfig,
    timings: &mut SegmentTimings,
) -> Result<Mask, SegmentError> {
    let Some((window, middle)) = head? else {
        return Ok(Mask::filled(image.width(), image.height(), false));
    };
    let t0 = Instant::now();
    let output = seg.output_of(split.tail.run(middle)?)?;
    timings.inference += t0.elapsed();
    Ok(crop_output_mask(
        &output, &window, image, bbox, seg, class, config, timings,
    ))
}
