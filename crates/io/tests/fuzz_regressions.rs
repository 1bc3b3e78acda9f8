//! Inputs the fuzz targets (`fuzz/`, `.ci/fuzz`) found crashing a reader, each named
//! after the bug; every one must now be an error naming the file and the problem.

use std::path::Path;

use semcell_io::{decode_pcd, decode_ply};

/// Fuzz target `ply`: a second `vertex` element with other properties than the first
/// (here colours) gave a cloud with more positions than colours, which the writers and
/// `PointCloud::check` refuse.
#[test]
fn ply_second_vertex_element_is_an_error_not_an_inconsistent_cloud() {
    let mut bytes = b"ply\nformat binary_little_endian 1.0\nelement vertex 1\n\
        property float x\nproperty float y\nproperty float z\n\
        element vertex 1\nproperty float x\nproperty float y\nproperty float z\n\
        property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
        .to_vec();
    bytes.extend_from_slice(&[0; 12]);
    bytes.extend_from_slice(&[0; 15]);
    let err = decode_ply(&bytes, Path::new("two.ply"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("two.ply") && err.contains("a second vertex element"),
        "{err}"
    );
}

/// Fuzz target `pcd`: a `COUNT` so large that its bytes overflow `usize`
/// (`SIZE 8` x `COUNT 8198552921648689596`) panicked in the header's offset sum.
#[test]
fn pcd_count_overflowing_the_record_size_is_an_error() {
    let bytes = b"VERSION .7\nFIELDS x y z rgba\nSIZE 8 8 8 4\nTYPE F F F U\n\
        COUNT 8198552921648689596 1 1 1\nWIDTH 2\nHEIGHT 1\nDATA ascii\n325\n";
    let err = decode_pcd(bytes, Path::new("count.pcd"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("count.pcd") && err.contains("COUNT 8198552921648689596 is too large"),
        "{err}"
    );
}

/// Found with the one above: `WIDTH x HEIGHT` was multiplied unchecked, even when
/// `POINTS` is given.
#[test]
fn pcd_width_times_height_overflow_is_an_error() {
    let header = |points: &str| {
        format!(
            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT 4294967296\n\
             {points}DATA ascii\n1 2 3\n"
        )
    };
    let err = decode_pcd(header("").as_bytes(), Path::new("wh.pcd"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("wh.pcd") && err.contains("is too large"),
        "{err}"
    );
    // With POINTS the size comes from it, and the one point reads.
    let cloud = decode_pcd(header("POINTS 1\n").as_bytes(), Path::new("wh.pcd")).unwrap();
    assert_eq!(cloud.len(), 1);
}

/// Found reading the PLY reader for the fuzz target `ply` (a hang the target's 10 s
/// timeout reports): an element without properties and a count of 10^18 was a loop of
/// 10^18 empty steps before the vertices.
#[test]
fn ply_element_without_properties_and_a_huge_count_does_not_hang() {
    let bytes = b"ply\nformat ascii 1.0\nelement junk 1000000000000000000\n\
        element vertex 1\nproperty float x\nproperty float y\nproperty float z\n\
        end_header\n1 2 3\n";
    let started = std::time::Instant::now();
    let cloud = decode_ply(bytes, Path::new("junk.ply")).unwrap();
    assert_eq!(cloud.len(), 1);
    // Generous: the read is microseconds; the bug took years.
    assert!(started.elapsed().as_secs() < 5);
}

/// Found with the fuzz target `dataset_tum`'s memory cap: 8000 equal timestamps in
/// `rgb.txt` and in `depth.txt` (64 KB) made the association sort 64 million candidate
/// pairs, an 800 MB allocation. Such listings are now refused by name.
#[test]
fn tum_listings_of_repeated_timestamps_are_refused_not_quadratic() {
    let dir = tempfile::tempdir().unwrap();
    let lines = |name: &str| format!("1.0 {name}/1.png\n").repeat(2000);
    std::fs::write(dir.path().join("rgb.txt"), lines("rgb")).unwrap();
    std::fs::write(dir.path().join("depth.txt"), lines("depth")).unwrap();
    let err = semcell_io::Dataset::open(dir.path())
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("4000000 timestamp pairs closer than 0.02 s"),
        "{err}"
    );
}

/// Fuzz target `coco_instances` (allocation cap): a triangle with a vertex at
/// x = 2e7 on a 10 x 10 image passed the boundary cap of 2^28 upsampled points, and
/// rasterising it allocated 1.6 GB for a 120-byte file. The cap is now 2^24.
#[test]
fn coco_polygon_with_a_huge_perimeter_is_an_error_not_a_huge_allocation() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("instances.json");
    std::fs::write(
        &path,
        r#"{"images": [{"id": 1, "width": 10, "height": 10}], "annotations": [{"id": 1,
            "image_id": 1, "category_id": 1, "segmentation": [[0, 0, 20000000, 0, 0, 1]]}]}"#,
    )
    .unwrap();
    let ds = semcell_io::coco::read_dataset(&path).unwrap();
    let seg = ds.annotations[0].segmentation.as_ref().unwrap();
    let err = seg.to_rle(10, 10).unwrap_err().to_string();
    assert!(err.contains("upsampled points is too long"), "{err}");
    // A polygon as large as the image still rasterises.
    let full =
        semcell_io::coco::Rle::from_polygon(&[0.0, 0.0, 9.0, 0.0, 9.0, 9.0, 0.0, 9.0], 10, 10)
            .unwrap();
    assert!(full.area() > 50);
}

/// Fuzz target `coco_results` (10 s timeout): a results entry whose RLE runs add up to
/// 30 pixels but whose `size` says 6 x 6 made the mask IoU with its own box loop
/// forever (one run list used up, the other not: steps of 0 pixels). `Rle::merge` had
/// the same loop.
#[test]
fn coco_rle_iou_with_runs_not_adding_up_to_the_size_terminates() {
    use semcell_io::coco::{iou::rle_iou_one, Rle, Segmentation};
    let seg: Segmentation =
        serde_json::from_str(r#"{"size": [6, 6], "counts": "5141O19"}"#).unwrap();
    let short = seg.to_rle(0, 0).unwrap();
    assert_eq!(short.counts.iter().sum::<u32>(), 30);
    let boxed = Rle::from_bbox([0.0, 0.0, 2.0, 2.0], 6, 6).unwrap();
    let iou = rle_iou_one(&short, &boxed, false);
    assert!((0.0..=1.0).contains(&iou), "{iou}");
    let merged = Rle::merge(&[short, boxed], false);
    assert_eq!((merged.height, merged.width), (6, 6));
    // Equal totals are unchanged: the IoU of a mask with itself is 1.
    let full = Rle::from_bbox([0.0, 0.0, 3.0, 3.0], 6, 6).unwrap();
    assert_eq!(rle_iou_one(&full, &full, false), 1.0);
}

/// Added with `Rle::to_mask` to the fuzz targets `coco_instances` and `coco_results`:
/// runs adding up to a 65 536 x 65 536 RLE (a 50-byte annotation) made the decoder
/// allocate the whole 4.3-gigapixel mask. Such masks are now refused.
#[test]
fn coco_rle_claiming_gigapixels_is_refused_not_allocated() {
    use semcell_io::coco::{Rle, Segmentation};
    let max = u32::MAX;
    let json = format!(r#"{{"size": [65536, 65536], "counts": [0, {max}, 1]}}"#);
    let seg: Segmentation = serde_json::from_str(&json).unwrap();
    let rle = seg.to_rle(0, 0).unwrap();
    let err = rle.to_mask().unwrap_err().to_string();
    assert!(err.contains("65536x65536"), "{err}");
    // The largest size still decodes.
    let side = 1u32 << 14;
    let big = Rle::from_bbox([0.0, 0.0, 2.0, 2.0], side, side).unwrap();
    assert_eq!(big.to_mask().unwrap().count(), 4);
}

/// Fuzz target `rosbag_mcap`: a Schema record whose name length claims 1.6 GB made the
/// MCAP parser reserve that much before finding the record too short.
#[test]
fn mcap_length_field_past_the_record_is_an_error_not_a_huge_allocation() {
    fn record(opcode: u8, body: &[u8]) -> Vec<u8> {
        let mut r = vec![opcode];
        r.extend_from_slice(&(body.len() as u64).to_le_bytes());
        r.extend_from_slice(body);
        r
    }
    let string = |s: &str| [&(s.len() as u32).to_le_bytes()[..], s.as_bytes()].concat();
    let mut bytes = b"\x89MCAP0\r\n".to_vec();
    bytes.extend(record(0x01, &[string("ros2"), string("fuzz")].concat()));
    let mut schema = 1u16.to_le_bytes().to_vec();
    schema.extend_from_slice(&1_601_399_072u32.to_le_bytes());
    schema.extend_from_slice(b"sensor_msgs/msg/Image");
    bytes.extend(record(0x03, &schema));
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.mcap");
    std::fs::write(&path, &bytes).unwrap();
    let options = semcell_io::rosbag::BagOptions::default();
    let err = semcell_io::rosbag::BagFrames::open(&path, &options)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("long.mcap") && err.contains("record 0x03 has a length field past its end"),
        "{err}"
    );
}
