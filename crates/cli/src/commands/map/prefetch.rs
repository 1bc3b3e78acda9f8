//! Frames loaded ahead of the integrator: a few reader threads overlap file reading and
//! PNG decoding (which dominate on slow disks) with ray casting, and the frames are
//! handed over strictly in sequence order, so the map is the same as with a plain loop.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{mpsc, Mutex};

use semcell_core::{LabelImage, RgbdFrame};

use crate::exit::ResultExt;
use crate::frame_args::FrameSource;

/// One loaded frame and its label image (when a label folder was given).
pub struct Loaded {
    /// The frame.
    pub frame: RgbdFrame,
    /// Its labels, `<dir>/<frame name>.png`.
    pub labels: Option<LabelImage>,
}

fn load(source: &FrameSource, labels_dir: Option<&Path>, i: usize) -> anyhow::Result<Loaded> {
    let frame = source.frame(i)?;
    let labels = match labels_dir {
        Some(dir) => {
            Some(semcell_io::read_labels(dir.join(format!("{}.png", frame.name))).bad_input()?)
        }
        None => None,
    };
    Ok(Loaded { frame, labels })
}

/// Calls `f` on every frame of `source` in order, loading up to `window` frames ahead
/// on `threads` reader threads. Stops at the first error (of a load, in sequence
/// order, or of `f`).
pub fn for_each_frame(
    source: &FrameSource,
    labels_dir: Option<&Path>,
    threads: usize,
    window: usize,
    mut f: impl FnMut(Loaded) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let n = source.len();
    let next = AtomicUsize::new(0);
    // Tokens bound how far ahead the readers may run: one per frame in flight.
    let (token_tx, token_rx) = mpsc::sync_channel::<()>(window.max(1));
    for _ in 0..window.max(1) {
        let _ = token_tx.send(());
    }
    let token_rx = Mutex::new(token_rx);
    let (tx, rx) = mpsc::channel::<(usize, anyhow::Result<Loaded>)>();
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            let (tx, next, token_rx) = (tx.clone(), &next, &token_rx);
            scope.spawn(move || loop {
                let token = token_rx.lock().map(|rx| rx.recv());
                if !matches!(token, Ok(Ok(()))) {
                    break;
                }
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= n || tx.send((i, load(source, labels_dir, i))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        let mut pending = BTreeMap::new();
        let mut want = 0;
        let result = (|| {
            for (i, loaded) in rx.iter() {
                pending.insert(i, loaded);
                while let Some(loaded) = pending.remove(&want) {
                    f(loaded?)?;
                    want += 1;
                    let _ = token_tx.send(());
                }
                if want == n {
                    break;
                }
            }
            Ok(())
        })();
        // Readers blocked on a token see the channel close and stop.
        drop(token_tx);
        drop(rx);
        result
    })
}
