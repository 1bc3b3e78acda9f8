//! The fused map's own file: exact and versioned, so a saved map loads back bit for
//! bit (every log-odds and log-evidence as its `f32` bits) and a file of another
//! version, or a damaged one, is refused with one line naming it.
//!
//! Layout (little-endian): the magic line [`MAP_MAGIC`], `u32` version, `f64`
//! resolution, the five `f64` probabilities of the [`crate::octree::OccupancyConfig`],
//! `u64` node count, then every node depth first (children in index order) as `f32`
//! log-odds, `u8` entry count `n`, `n` times (`u16` class, `f32` log-evidence), `f32`
//! "other", `u8` child bits (as OctoMap's `.ot` stream); last, the FNV-1a 64 hash of
//! everything before it.

use std::path::{Path, PathBuf};

use super::{ClassEvidence, FusedOctree, FusedPayload, TOP_K};
use crate::octree::{OccupancyConfig, Octree, TREE_DEPTH};

/// First bytes of a fused map file.
pub const MAP_MAGIC: &[u8] = b"semcell fused map\n";
/// The version this build writes and reads. Version 2: "no object" is an entry of its
/// own ([`super::LABEL_BACKGROUND`], Eq. F.4b); version 1 kept it in "other", so its
/// evidence means something else and is refused, not reinterpreted.
pub const MAP_FORMAT_VERSION: u32 = 2;

/// Errors saving or loading a fused map.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FusionError {
    /// Reading or writing failed.
    #[error("fused map {path:?}: {message}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error, formatted.
        message: String,
    },
    /// The file is not a fused map.
    #[error("fused map {path:?}: not a semcell fused map (bad magic)")]
    Magic {
        /// The file.
        path: PathBuf,
    },
    /// The file is of another format version.
    #[error("fused map {path:?}: format version {found}, this build reads version {supported}")]
    Version {
        /// The file.
        path: PathBuf,
        /// Version in the file.
        found: u32,
        /// Version supported.
        supported: u32,
    },
    /// The content is damaged (hash mismatch, truncated, inconsistent).
    #[error("fused map {path:?}: corrupt: {message}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
}

/// FNV-1a, 64 bits.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// The file's bytes for `tree`.
pub fn encode(tree: &FusedOctree) -> Vec<u8> {
    let mut out = Vec::with_capacity(64 + tree.size() * 12);
    out.extend_from_slice(MAP_MAGIC);
    out.extend_from_slice(&MAP_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&tree.resolution().to_le_bytes());
    let c = tree.config();
    for p in [
        c.prob_hit,
        c.prob_miss,
        c.clamping_min,
        c.clamping_max,
        c.occupancy_threshold,
    ] {
        out.extend_from_slice(&p.to_le_bytes());
    }
    out.extend_from_slice(&(tree.size() as u64).to_le_bytes());
    if !tree.is_empty() {
        let mut stack = vec![tree.root];
        while let Some(node) = stack.pop() {
            let p = tree.payload(node);
            out.extend_from_slice(&p.log_odds.to_le_bytes());
            let entries: Vec<(u16, f32)> = p.evidence.entries().collect();
            out.push(entries.len() as u8);
            for (class, l) in entries {
                out.extend_from_slice(&class.to_le_bytes());
                out.extend_from_slice(&l.to_le_bytes());
            }
            out.extend_from_slice(&p.evidence.other().to_le_bytes());
            let kids = tree.children(node);
            let bits = (0..8).fold(0u8, |b, i| b | (u8::from(kids[i] != u32::MAX) << i));
            out.push(bits);
            stack.extend(kids.iter().rev().filter(|&&c| c != u32::MAX));
        }
    }
    let hash = fnv1a(&out);
    out.extend_from_slice(&hash.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
    path: &'a Path,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], FusionError> {
        let end = self.pos + n;
        let s = self
            .bytes
            .get(self.pos..end)
            .ok_or_else(|| FusionError::Corrupt {
                path: self.path.to_path_buf(),
                message: format!("truncated at byte {}", self.pos),
            })?;
        self.pos = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, FusionError> {
        Ok(self.take(1)?[0])
    }
    fn u16(&mut self) -> Result<u16, FusionError> {
        Ok(u16::from_le_bytes(
            self.take(2)?.try_into().unwrap_or_default(),
        ))
    }
    fn u32(&mut self) -> Result<u32, FusionError> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().unwrap_or_default(),
        ))
    }
    fn f32(&mut self) -> Result<f32, FusionError> {
        Ok(f32::from_bits(self.u32()?))
    }
    fn u64(&mut self) -> Result<u64, FusionError> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().unwrap_or_default(),
        ))
    }
    fn f64(&mut self) -> Result<f64, FusionError> {
        Ok(f64::from_bits(self.u64()?))
    }
}

/// Parses a fused map file's bytes (`path` for messages).
pub fn decode(bytes: &[u8], path: &Path) -> Result<FusedOctree, FusionError> {
    let corrupt = |message: String| FusionError::Corrupt {
        path: path.to_path_buf(),
        message,
    };
    if !bytes.starts_with(MAP_MAGIC) {
        return Err(FusionError::Magic {
            path: path.to_path_buf(),
        });
    }
    let mut r = Reader {
        bytes,
        pos: MAP_MAGIC.len(),
        path,
    };
    let version = r.u32()?;
    if version != MAP_FORMAT_VERSION {
        return Err(FusionError::Version {
            path: path.to_path_buf(),
            found: version,
            supported: MAP_FORMAT_VERSION,
        });
    }
    if bytes.len() < r.pos + 8 {
        return Err(corrupt("truncated header".into()));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body) != u64::from_le_bytes(tail.try_into().unwrap_or_default()) {
        return Err(corrupt(
            "content hash mismatch (damaged or truncated)".into(),
        ));
    }
    r.bytes = body;
    let resolution = r.f64()?;
    let config = OccupancyConfig {
        prob_hit: r.f64()?,
        prob_miss: r.f64()?,
        clamping_min: r.f64()?,
        clamping_max: r.f64()?,
        occupancy_threshold: r.f64()?,
    };
    let size = r.u64()? as usize;
    let mut tree: FusedOctree =
        Octree::with_config(resolution, config).map_err(|e| corrupt(e.to_string()))?;
    if size > 0 {
        let (root, _) = tree.ensure_root();
        let mut stack = vec![(root, 0u8)];
        while let Some((node, depth)) = stack.pop() {
            let log_odds = r.f32()?;
            let n = r.u8()? as usize;
            if n > TOP_K {
                return Err(corrupt(format!("a node has {n} classes, at most {TOP_K}")));
            }
            let mut entries = Vec::with_capacity(n);
            for _ in 0..n {
                entries.push((r.u16()?, r.f32()?));
            }
            let other = r.f32()?;
            let evidence = ClassEvidence::from_parts(&entries, other).unwrap_or_default();
            *tree.payload_mut(node) = FusedPayload { log_odds, evidence };
            let bits = r.u8()?;
            if bits != 0 && depth >= TREE_DEPTH {
                return Err(corrupt("a node below depth 16 has children".into()));
            }
            let kids: Vec<u32> = (0..8)
                .filter(|i| bits & (1 << i) != 0)
                .map(|i| tree.create_child(node, i))
                .collect();
            stack.extend(kids.into_iter().rev().map(|c| (c, depth + 1)));
        }
    }
    if tree.size() != size {
        return Err(corrupt(format!(
            "header says {size} nodes, the stream holds {}",
            tree.size()
        )));
    }
    if r.pos != body.len() {
        return Err(corrupt(format!(
            "{} bytes after the last node",
            body.len() - r.pos
        )));
    }
    Ok(tree)
}

/// Writes `tree` to `path` atomically (temporary name, then rename).
pub fn save(tree: &FusedOctree, path: impl AsRef<Path>) -> Result<(), FusionError> {
    let path = path.as_ref();
    let bytes = encode(tree);
    semcell_io::atomic_write(path, |w| std::io::Write::write_all(w, &bytes)).map_err(|e| {
        FusionError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    })
}

/// Reads a map written by [`save`].
pub fn load(path: impl AsRef<Path>) -> Result<FusedOctree, FusionError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| FusionError::Io {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    decode(&bytes, path)
}
