//! Hand-worked CDR layouts and malformed payloads.

use super::*;

#[test]
fn alignment_counts_from_after_the_header() {
    // (u8 1, f64 2.0): the f64 starts at body offset 8, so 7 padding bytes.
    let mut w = CdrWriter::new();
    1u8.encode(&mut w);
    2.0f64.encode(&mut w);
    let b = w.finish();
    assert_eq!(b.len(), 4 + 8 + 8);
    assert_eq!(&b[4..12], &[1, 0, 0, 0, 0, 0, 0, 0]);
    assert_eq!(&b[12..], &2.0f64.to_le_bytes());
}

#[test]
fn big_endian_payloads_decode() {
    let payload = [0, 0, 0, 0, 0, 0, 0, 3, b'a', b'b', 0];
    assert_eq!(from_cdr::<String>(&payload).unwrap(), "ab");
}

#[test]
fn huge_lengths_are_errors_not_allocations() {
    let payload = [0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff];
    assert!(matches!(
        from_cdr::<Vec<f64>>(&payload),
        Err(CdrError::Length { .. })
    ));
    assert!(matches!(
        from_cdr::<String>(&payload),
        Err(CdrError::Length { .. })
    ));
}

#[test]
fn bad_strings_and_bools_are_errors() {
    let no_nul = [0, 1, 0, 0, 2, 0, 0, 0, b'a', b'b'];
    assert!(matches!(
        from_cdr::<String>(&no_nul),
        Err(CdrError::String { .. })
    ));
    assert_eq!(
        from_cdr::<bool>(&[0, 1, 0, 0, 2]),
        Err(CdrError::Bool {
            offset: 0,
            value: 2
        })
    );
    assert_eq!(from_cdr::<u8>(&[0, 1]), Err(CdrError::NoHeader { len: 2 }));
    assert!(matches!(
        from_cdr::<u8>(&[0, 7, 0, 0, 1]),
        Err(CdrError::Encapsulation { kind: 7 })
    ));
}
