//! The compressed `counts` string of COCO RLE (pycocotools `rleToString` /
//! `rleFrString`): each count, from the fourth on as a difference to the count two
//! before, in a LEB128-like code of 5 data bits per character, characters 48..=111.

use super::{CocoError, Rle};

impl Rle {
    /// The compressed `counts` string (pycocotools `encode(...)['counts']`).
    pub fn to_compressed(&self) -> String {
        let mut s = String::with_capacity(self.counts.len() * 2);
        for (i, &c) in self.counts.iter().enumerate() {
            let mut x = c as i64;
            if i > 2 {
                x -= self.counts[i - 2] as i64;
            }
            loop {
                let mut ch = (x & 0x1f) as u8;
                x >>= 5;
                let more = if ch & 0x10 != 0 { x != -1 } else { x != 0 };
                if more {
                    ch |= 0x20;
                }
                s.push((ch + 48) as char);
                if !more {
                    break;
                }
            }
        }
        s
    }

    /// Parses a compressed `counts` string for a `height x width` mask. Characters
    /// outside `0`..=`o` and counts that leave `0..2^32` are errors (pycocotools would
    /// silently produce garbage).
    pub fn from_compressed(s: &str, height: u32, width: u32) -> Result<Rle, CocoError> {
        let bytes = s.as_bytes();
        let mut counts: Vec<u32> = Vec::with_capacity(bytes.len());
        let mut p = 0;
        while p < bytes.len() {
            let (mut x, mut k) = (0i64, 0u32);
            loop {
                let Some(&b) = bytes.get(p) else {
                    return Err(CocoError::InvalidRle {
                        reason: format!("counts string ends inside a number at byte {p}"),
                    });
                };
                if !(48..=111).contains(&b) {
                    return Err(CocoError::InvalidRle {
                        reason: format!(
                            "counts string has byte {b:#04x} at {p} (allowed: '0'..='o')"
                        ),
                    });
                }
                if k >= 12 {
                    return Err(CocoError::InvalidRle {
                        reason: format!("counts string has an over-long number at byte {p}"),
                    });
                }
                let c = (b - 48) as i64;
                x |= (c & 0x1f) << (5 * k);
                p += 1;
                k += 1;
                if c & 0x20 == 0 {
                    if c & 0x10 != 0 {
                        x |= -1i64 << (5 * k);
                    }
                    break;
                }
            }
            let m = counts.len();
            if m > 2 {
                x += counts[m - 2] as i64;
            }
            let count = u32::try_from(x).map_err(|_| CocoError::InvalidRle {
                reason: format!("count {} is {x}, outside 0..2^32", m + 1),
            })?;
            counts.push(count);
        }
        Ok(Rle {
            height,
            width,
            counts,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn string_roundtrip_and_known_encoding() {
        // pycocotools: encode of a 4x4 Fortran mask with pixels 5..=8 and 13 set gives
        // counts [5, 4, 4, 1, 2] -> b'544MN' (from the fourth count on, the difference
        // to the count two before: 1 - 4 = -3 -> 'M' (0x1d + 48), 2 - 4 = -2 -> 'N').
        let rle = Rle {
            height: 4,
            width: 4,
            counts: vec![5, 4, 4, 1, 2],
        };
        let s = rle.to_compressed();
        assert_eq!(s, "544MN");
        assert_eq!(Rle::from_compressed(&s, 4, 4).unwrap(), rle);
        let big = Rle {
            height: 480,
            width: 640,
            counts: vec![0, 307_199, 1, 100_000, 3],
        };
        assert_eq!(
            Rle::from_compressed(&big.to_compressed(), 480, 640).unwrap(),
            big
        );
    }

    #[test]
    fn bad_strings_are_errors() {
        assert!(Rle::from_compressed("5 4", 4, 4).is_err());
        // '`' (0x60 - 48 = 0x30) has the continuation bit set and then the string ends.
        assert!(Rle::from_compressed("5`", 4, 4).is_err());
        // A negative first count.
        assert!(Rle::from_compressed("O", 4, 4).is_err());
    }
}
