//! Image reading: accepted conversions, refused formats, and frame-level checks.

use image::{ImageBuffer, Luma, Rgb, Rgba};
use semcell_core::{Image, Intrinsics};
use semcell_io::{
    read_color, read_depth, read_labels, read_rgbd_frame, write_depth_png, IntrinsicsSource,
    IoError,
};

#[test]
fn colour_conversions_and_refusals() {
    let dir = tempfile::tempdir().unwrap();
    let rgba = dir.path().join("rgba.png");
    ImageBuffer::from_fn(3, 2, |x, y| Rgba([x as u8, y as u8, 9, 128]))
        .save(&rgba)
        .unwrap();
    let c = read_color(&rgba).unwrap();
    assert_eq!(
        (c.size(), c.get(2, 1)),
        ((3, 2), [2, 1, 9]),
        "alpha dropped"
    );

    let grey = dir.path().join("grey.png");
    ImageBuffer::from_fn(3, 2, |x, _| Luma([x as u8 * 50]))
        .save(&grey)
        .unwrap();
    assert_eq!(read_color(&grey).unwrap().get(2, 0), [100, 100, 100]);

    let jpg = dir.path().join("c.jpg");
    ImageBuffer::from_fn(16, 16, |_, _| Rgb([200u8, 100, 50]))
        .save(&jpg)
        .unwrap();
    let c = read_color(&jpg).unwrap();
    // Tolerance 3 per channel: JPEG is lossy even on a flat colour.
    let px = c.get(8, 8);
    assert!(
        px.iter()
            .zip([200u8, 100, 50])
            .all(|(a, b)| a.abs_diff(b) <= 3),
        "{px:?}"
    );

    let rgb16 = dir.path().join("rgb16.png");
    ImageBuffer::from_fn(2, 2, |_, _| Rgb([1000u16, 2000, 3000]))
        .save(&rgb16)
        .unwrap();
    let err = read_color(&rgb16).unwrap_err();
    assert!(matches!(err, IoError::PixelFormat { .. }), "{err}");
    assert!(
        err.to_string()
            .contains("rgb16.png: colour must be 8-bit RGB, RGBA or grey, got 16-bit RGB"),
        "{err}"
    );
}

#[test]
fn depth_is_raw_16_bit_only() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().join("d.png");
    let depth = Image::from_vec(4, 1, vec![0u16, 1, 5000, u16::MAX]).unwrap();
    write_depth_png(&d, &depth).unwrap();
    assert_eq!(
        read_depth(&d).unwrap(),
        depth,
        "16-bit PNG round trip is exact"
    );
    assert_eq!(read_labels(&d).unwrap().pixels(), depth.pixels());

    let d8 = dir.path().join("d8.png");
    ImageBuffer::from_fn(4, 1, |x, _| Luma([x as u8]))
        .save(&d8)
        .unwrap();
    let err = read_depth(&d8).unwrap_err();
    assert!(matches!(err, IoError::DepthFormat { .. }), "{err}");
    assert!(
        err.to_string()
            .ends_with("d8.png: depth must be 16-bit single-channel (PNG or PGM), got 8-bit grey"),
        "{err}"
    );
    // An 8-bit label image is fine (ids below 256).
    assert_eq!(read_labels(&d8).unwrap().pixels(), &[0, 1, 2, 3]);

    let missing = dir.path().join("missing.png");
    let err = read_depth(&missing).unwrap_err();
    assert!(
        matches!(err, IoError::Os { .. }) && err.to_string().contains("missing.png"),
        "{err}"
    );
}

#[test]
fn frame_sizes_must_agree() {
    let dir = tempfile::tempdir().unwrap();
    let color = dir.path().join("c.png");
    ImageBuffer::from_fn(4, 3, |_, _| Rgb([1u8, 2, 3]))
        .save(&color)
        .unwrap();
    let depth = dir.path().join("d.png");
    write_depth_png(&depth, &Image::filled(4, 2, 1000u16)).unwrap();
    let k = IntrinsicsSource::parse_arg("100,100,2,1");
    let err = read_rgbd_frame(&color, &depth, &k, 1000.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("d.png: depth is 4x2, but colour") && err.contains("c.png is 4x3"),
        "{err}"
    );

    write_depth_png(&depth, &Image::filled(4, 3, 1000u16)).unwrap();
    let wrong = IntrinsicsSource::Known(Intrinsics::new(100.0, 100.0, 2.0, 1.0, 640, 480));
    let err = read_rgbd_frame(&color, &depth, &wrong, 1000.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("depth is 4x3, but the intrinsics") && err.contains("640x480"),
        "{err}"
    );

    let err = read_rgbd_frame(&color, &depth, &k, 0.0)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("depth scale must be a positive number, got 0"),
        "{err}"
    );
    let f = read_rgbd_frame(&color, &depth, &k, 1000.0).unwrap();
    assert_eq!((f.name.as_str(), f.depth_m(3, 2)), ("c", Some(1.0)));
}
