//! `--frames A..B` values.

/// A frame range `A..B`, `A..=B` or `A..` (end open: to the last frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameRange {
    /// First frame.
    pub start: usize,
    /// One past the last frame, `None` for "to the end".
    pub end: Option<usize>,
}

impl std::str::FromStr for FrameRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || format!("{s:?} is not a frame range (A..B, A..=B or A..)");
        let (a, b) = s.split_once("..").ok_or_else(bad)?;
        let start = if a.is_empty() {
            0
        } else {
            a.parse().map_err(|_| bad())?
        };
        let end = match b.strip_prefix('=') {
            Some(b) => Some(b.parse::<usize>().map_err(|_| bad())? + 1),
            None if b.is_empty() => None,
            None => Some(b.parse().map_err(|_| bad())?),
        };
        if end.is_some_and(|e| e <= start) {
            return Err(format!("frame range {s:?} is empty"));
        }
        Ok(Self { start, end })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_ranges_parse() {
        let r = |s: &str| s.parse::<FrameRange>();
        assert_eq!(
            r("2..5"),
            Ok(FrameRange {
                start: 2,
                end: Some(5)
            })
        );
        assert_eq!(
            r("2..=5"),
            Ok(FrameRange {
                start: 2,
                end: Some(6)
            })
        );
        assert_eq!(
            r("3.."),
            Ok(FrameRange {
                start: 3,
                end: None
            })
        );
        assert_eq!(
            r("..4"),
            Ok(FrameRange {
                start: 0,
                end: Some(4)
            })
        );
        assert!(r("5..5").unwrap_err().contains("empty"));
        assert!(r("a..b").unwrap_err().contains("not a frame range"));
        assert!(r("7").is_err());
    }
}
