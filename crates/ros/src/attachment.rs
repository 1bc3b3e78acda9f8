//! The attachment rmw_zenoh puts on every sample, query and reply, and entity GIDs.
//!
//! Layout (ros2/rmw_zenoh `docs/design.md`, "Publishers" / "Service Clients" / "Service
//! Servers"; written by `AttachmentData::serialize_to_zbytes` in
//! `rmw_zenoh_cpp/src/detail/attachment_helpers.cpp` with zenoh-ext's serializer):
//!
//! | bytes | field |
//! |---|---|
//! | 0..8 | sequence number, `int64` little endian (publishers count from 1) |
//! | 8..16 | source timestamp, ns since the UNIX epoch, `int64` little endian |
//! | 16 | length of the GID, always 16 (zenoh-ext's LEB128 sequence length) |
//! | 17..33 | the GID, 16 bytes |
//!
//! A reply carries the request's sequence number and client GID with its own timestamp.
//!
//! The GID of an entity is the XXH3-128 hash of its liveliness token key, its low 64 bits
//! then its high 64 bits, each little endian (`Entity::Entity` in `liveliness_utils.cpp`,
//! `simplified_XXH3_128bits` then two `memcpy`s on a little-endian host).

use std::time::{SystemTime, UNIX_EPOCH};

/// Bytes of an entity GID (`RMW_GID_STORAGE_SIZE`).
pub const GID_LEN: usize = 16;

/// Bytes of an encoded attachment.
pub const ATTACHMENT_LEN: usize = 8 + 8 + 1 + GID_LEN;

/// One sample's, query's or reply's attachment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Attachment {
    /// Sequence number (a publisher's counter; a client's request number).
    pub sequence_number: i64,
    /// When it was sent, ns since the UNIX epoch.
    pub source_timestamp_ns: i64,
    /// The publisher's or client's GID.
    pub gid: [u8; GID_LEN],
}

/// An attachment that is not rmw_zenoh's.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "attachment of {len} bytes is not rmw_zenoh's ({ATTACHMENT_LEN} bytes, GID length 16): {why}"
)]
pub struct AttachmentError {
    /// Its length.
    pub len: usize,
    /// What is wrong.
    pub why: &'static str,
}

impl Attachment {
    /// The 33 bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(ATTACHMENT_LEN);
        out.extend_from_slice(&self.sequence_number.to_le_bytes());
        out.extend_from_slice(&self.source_timestamp_ns.to_le_bytes());
        out.push(GID_LEN as u8);
        out.extend_from_slice(&self.gid);
        out
    }

    /// Reads the 33 bytes back.
    pub fn decode(bytes: &[u8]) -> Result<Self, AttachmentError> {
        let bad = |why| AttachmentError {
            len: bytes.len(),
            why,
        };
        if bytes.len() != ATTACHMENT_LEN {
            return Err(bad("wrong length"));
        }
        if bytes[16] as usize != GID_LEN {
            return Err(bad("GID length byte is not 16"));
        }
        let i64_at = |at: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&bytes[at..at + 8]);
            i64::from_le_bytes(b)
        };
        let mut gid = [0u8; GID_LEN];
        gid.copy_from_slice(&bytes[17..]);
        Ok(Self {
            sequence_number: i64_at(0),
            source_timestamp_ns: i64_at(8),
            gid,
        })
    }
}

/// Now, ns since the UNIX epoch (`get_system_time_in_ns`).
pub fn now_ns() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as i64)
}

/// The GID of the entity whose liveliness token key is `token_key`.
pub fn gid_of(token_key: &str) -> [u8; GID_LEN] {
    twox_hash::XxHash3_128::oneshot(token_key.as_bytes()).to_le_bytes()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_seq_time_len_gid() {
        let a = Attachment {
            sequence_number: 0x0102_0304_0506_0708,
            source_timestamp_ns: -2,
            gid: std::array::from_fn(|i| i as u8 + 0xa0),
        };
        let bytes = a.encode();
        assert_eq!(bytes.len(), 33);
        assert_eq!(&bytes[..8], &[8, 7, 6, 5, 4, 3, 2, 1]);
        assert_eq!(
            &bytes[8..16],
            &[0xfe, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff]
        );
        assert_eq!(bytes[16], 16);
        assert_eq!(bytes[17], 0xa0);
        assert_eq!(Attachment::decode(&bytes), Ok(a));
        assert!(Attachment::decode(&bytes[..32]).is_err());
        let mut wrong = bytes.clone();
        wrong[16] = 15;
        assert!(Attachment::decode(&wrong).is_err());
    }

    #[test]
    fn gid_is_xxh3_128_low_then_high() {
        // XXH3-128 digests by PyPI `xxhash` (the reference xxHash library's binding):
        // `xxhash.xxh3_128_intdigest(key)`, stored low 64 bits first, little endian.
        for (key, digest) in [
            ("", 0x99aa06d3014798d86001c324468d497f_u128),
            ("a", 0xa96faf705af16834e6c632b61e964e1f),
            (
                "@ros2_lv/2/aac3178e146ba6f1fc6e6a4085e77f21/0/0/NN/%/%/listener",
                0x12597823c81ad1028785cbda99798749,
            ),
        ] {
            let gid = gid_of(key);
            assert_eq!(u128::from_le_bytes(gid), digest, "{key:?}");
            assert_eq!(gid[..8], (digest as u64).to_le_bytes(), "low half first");
        }
    }
}
