//! Malformed payloads: random and mutated bytes decoded as every message type are errors
//! (or some valid message), never a panic, and allocations stay bounded by the payload.

mod common;

use semcell_msgs::types::*;
use semcell_msgs::{CdrError, Message};

/// xorshift64*: a seeded generator so every run tries the same inputs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

macro_rules! per_type {
    ($($t:ty),*) => {
        /// Decodes `payload` as every type; returns how many decoded without error.
        fn decode_all(payload: &[u8]) -> usize {
            let mut ok = 0;
            $( ok += usize::from(<$t>::from_cdr(payload).is_ok()); )*
            ok
        }
        /// The encoding of every type's default value.
        fn default_payloads() -> Vec<Vec<u8>> {
            vec![$( <$t>::default().to_cdr() ),*]
        }
        /// Every truncation of each type's default encoding is an error of that type.
        fn truncations_fail() {
            $(
                let full = <$t>::default().to_cdr();
                for cut in 0..full.len() {
                    let r = <$t>::from_cdr(&full[..cut]);
                    assert!(r.is_err(), "{} decoded from {cut} of {} bytes", <$t as Message>::TYPE_NAME, full.len());
                }
                assert_eq!(<$t>::from_cdr(&full).as_ref(), Ok(&<$t>::default()));
            )*
        }
    };
}
all_rust_types!(per_type);

fn seeds() -> Vec<Vec<u8>> {
    let mut seeds = default_payloads();
    let header = std_msgs::Header {
        stamp: builtin_interfaces::Time { sec: 5, nanosec: 6 },
        frame_id: "camera".into(),
    };
    let image = sensor_msgs::Image {
        header: header.clone(),
        height: 2,
        width: 3,
        encoding: "rgb8".into(),
        step: 9,
        data: vec![7; 18],
        ..Default::default()
    };
    seeds.push(image.to_cdr());
    let t = geometry_msgs::TransformStamped {
        header: header.clone(),
        child_frame_id: "tool".into(),
        ..Default::default()
    };
    seeds.push(
        tf2_msgs::TFMessage {
            transforms: vec![t.clone(), t],
        }
        .to_cdr(),
    );
    let marker = visualization_msgs::Marker {
        header,
        text: "x".into(),
        points: vec![Default::default(); 3],
        ..Default::default()
    };
    seeds.push(
        visualization_msgs::MarkerArray {
            markers: vec![marker.clone(), marker],
        }
        .to_cdr(),
    );
    seeds
}

#[test]
fn truncated_payloads_are_errors() {
    truncations_fail();
}

#[test]
fn mutated_and_random_payloads_never_panic() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let seeds = seeds();
    let mut decoded = 0;
    let mut tried = 0;
    for round in 0..4000 {
        let mut p = seeds[rng.below(seeds.len())].clone();
        match round % 4 {
            // Flip a few bytes.
            0 => (0..1 + rng.below(4)).for_each(|_| {
                let i = rng.below(p.len());
                p[i] ^= 1 << rng.below(8);
            }),
            // A huge or random length at a 4-aligned body offset.
            1 if p.len() >= 8 => {
                let at = 4 + 4 * rng.below((p.len() - 4) / 4);
                let v = if rng.below(2) == 0 {
                    u32::MAX - rng.below(16) as u32
                } else {
                    rng.next() as u32
                };
                let end = (at + 4).min(p.len());
                p[at..end].copy_from_slice(&v.to_le_bytes()[..end - at]);
            }
            // Cut or extend.
            2 => {
                let n = rng.below(p.len() + 8);
                p.resize(n, rng.next() as u8);
            }
            // Random bytes behind a valid header.
            _ => {
                p = vec![0, 1, 0, 0];
                p.extend((0..rng.below(256)).map(|_| rng.next() as u8));
            }
        }
        decoded += decode_all(&p);
        tried += 1;
    }
    // The mutations are not all harmless: most decodes fail (a fuzzer that only produced
    // valid messages would prove nothing), and some still succeed (flipped payload bytes).
    let types = default_payloads().len();
    assert!(
        decoded > 0 && decoded < tried * types / 2,
        "{decoded} of {} decodes succeeded",
        tried * types
    );
}

#[test]
fn a_huge_sequence_length_is_refused_before_allocating() {
    // PointCloud2 whose `fields` count claims 2^32-1 entries in a 40-byte payload.
    let mut p = sensor_msgs::PointCloud2::default().to_cdr();
    let at = 4 + 8 + 4 + 4 + 4 + 4; // stamp, frame_id length, "\0" + pad, height, width
    p[at..at + 4].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(matches!(
        sensor_msgs::PointCloud2::from_cdr(&p),
        Err(CdrError::Length {
            count: 4_294_967_295,
            ..
        })
    ));
}
