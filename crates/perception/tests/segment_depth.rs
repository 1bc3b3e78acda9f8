//! Depth-based box segmentation on synthetic scenes with exact truth (a box on a floor
//! in front of a wall, rendered by `semcell_synth`'s ray caster) and on a real TUM frame.

use semcell_core::glam::DVec3;
use semcell_core::{BBox, DepthImage, Image, Intrinsics, Mask};
use semcell_perception::segment::depth::{segment_box, DepthSegConfig, DepthView};
use semcell_synth::{look_at, Material, ObjectKind, Primitive, RenderSettings};

const W: u32 = 640;
const H: u32 = 480;

fn kinect() -> Intrinsics {
    Intrinsics::new(525.0, 525.0, 319.5, 239.5, W, H)
}

/// `depth` (raw units, `scale` of them per metre) seen through `k`.
fn view_of<'a>(depth: &'a DepthImage, scale: f64, k: &'a Intrinsics) -> DepthView<'a> {
    DepthView {
        depth,
        depth_scale: scale,
        intrinsics: k,
    }
}

/// An axis-aligned box `[lo, hi]` in world coordinates.
struct Cuboid {
    lo: DVec3,
    hi: DVec3,
}

/// A scene in a world frame with z up: floor z = 0, optional wall y = `wall_y`, boxes.
struct Scene {
    wall_y: Option<f64>,
    floor: bool,
    boxes: Vec<Cuboid>,
}

/// Half the width of the slabs that stand in for the floor and wall planes: wider than
/// any ray reaches within [`MAX_DEPTH_M`] of the cameras here (1.26 x 65.5 m at the
/// image corners).
const PLANE_HALF_M: f64 = 1000.0;
/// Farther hits are "no measurement": where millimetres no longer fit in 16 bits.
const MAX_DEPTH_M: f64 = 65.5345;

impl Scene {
    /// The scene for the ray caster, in first-hit priority order on ties: floor (the
    /// top face of a slab), wall (the front face of a slab), then the boxes. Returns
    /// it with the instance id of box 0.
    fn to_synth(&self) -> (semcell_synth::Scene, u16) {
        let material = Material::plain([0.5, 0.5, 0.5]);
        let l = PLANE_HALF_M;
        let mut parts = Vec::new();
        if self.floor {
            let floor =
                Primitive::aligned_box(DVec3::new(-l, -l, -1.0), DVec3::new(l, l, 0.0), material);
            parts.push(("floor", ObjectKind::Structure, floor));
        }
        if let Some(y) = self.wall_y {
            let wall =
                Primitive::aligned_box(DVec3::new(-l, y, -l), DVec3::new(l, y + 1.0, l), material);
            parts.push(("wall", ObjectKind::Structure, wall));
        }
        let first_box = parts.len() as u16 + 1;
        for b in &self.boxes {
            parts.push((
                "box",
                ObjectKind::Static,
                Primitive::aligned_box(b.lo, b.hi, material),
            ));
        }
        let mut scene = semcell_synth::Scene::default();
        for (name, kind, primitive) in parts {
            scene.push_solid(name, kind, primitive);
        }
        (scene, first_box)
    }
}

/// Renders mm depth and the truth mask of box 0 (pixels whose first hit is box 0) by
/// ray casting (`semcell_synth::render`: one ray per pixel centre, as
/// `Intrinsics::unproject`; `z_camera = t` for these rays).
fn render(scene: &Scene, eye: DVec3, target: DVec3) -> (DepthImage, Mask) {
    let (synth, box_id) = scene.to_synth();
    let pose = look_at(eye, target).expect("not looking straight up or down");
    let out = semcell_synth::render(
        &synth,
        &kinect(),
        &pose,
        &RenderSettings::flat(1000.0, MAX_DEPTH_M),
    );
    let truth = out.instance_labels.map(|id| id == box_id);
    (out.depth, truth)
}

/// The tight box of a mask's pixels.
fn mask_box(m: &Mask) -> BBox {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for y in 0..m.height() {
        for x in 0..m.width() {
            if m.get(x, y) {
                (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x + 1), y1.max(y + 1));
            }
        }
    }
    BBox::new(x0 as f32, y0 as f32, x1 as f32, y1 as f32)
}

fn box_on_floor_scene(wall: bool) -> Scene {
    Scene {
        wall_y: wall.then_some(1.9),
        floor: true,
        boxes: vec![Cuboid {
            lo: DVec3::new(-0.15, 1.4, 0.0),
            hi: DVec3::new(0.15, 1.6, 0.25),
        }],
    }
}

#[test]
fn box_on_a_floor_in_front_of_a_wall() {
    // Camera 1 m above the floor, 1.5 m from the box, looking down at it.
    let scene = box_on_floor_scene(true);
    let (depth, truth) = render(&scene, DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.5, 0.1));
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let bbox = mask_box(&truth);
    // The default removes the support only (the wall lies beyond a 30 cm depth gap);
    // with two planes the wall goes as well. Both give the box.
    for max_planes in [1, 2] {
        let config = DepthSegConfig {
            max_planes,
            ..Default::default()
        };
        let seg = segment_box(&view, &bbox, &config).expect("a segment");
        let iou = seg.mask.iou(&truth);
        eprintln!("{max_planes} plane(s): depth segmentation IoU with truth: {iou:.4}");
        // Tolerance: the only pixels that can be lost are those of the box's faces
        // within the 1 cm plane band above the floor (1 cm of a 25 cm face, 4 % of the
        // front face, less of the whole silhouette); mm depth quantisation is 10x below
        // the band. So IoU >= 0.95 leaves room for that band and nothing else.
        assert!(
            iou >= 0.95,
            "IoU {iou:.4} (mask {}, truth {})",
            seg.mask.count(),
            truth.count()
        );
        // The floor was removed as support, oriented towards the camera (which sits
        // on its positive side, 1 m above it: 1 cm for the RANSAC band).
        let floor = seg.removed_planes.first().expect("support plane");
        assert!(
            (floor.signed_distance(DVec3::ZERO) - 1.0).abs() < 0.01,
            "{floor:?}"
        );
        // No floor or wall pixel is kept: the floor is exact (1 mm quantisation, 10x
        // below the band), so every one of its pixels is an inlier, and the wall is
        // either removed too or a region of its own beyond the depth gap.
        let false_positives = seg
            .mask
            .pixels()
            .iter()
            .zip(truth.pixels())
            .filter(|(&m, &t)| m && !t)
            .count();
        assert_eq!(false_positives, 0);
        assert_eq!(
            seg.removed_planes.len(),
            max_planes,
            "{:?}",
            seg.removed_planes
        );
        if let Some(wall) = seg.removed_planes.get(1) {
            // The wall y = 1.9 faces the camera, which looks along world y tilted down
            // by atan(0.9 / 1.5) = 31 degrees: its normal is mostly the camera's z axis
            // (|n_z| = cos 31 = 0.86; 0.7 tells it from the floor's 0.51).
            assert!(wall.normal.z.abs() > 0.7, "{wall:?}");
        }
    }
}

#[test]
fn box_without_wall_and_seen_from_the_side() {
    let scene = box_on_floor_scene(false);
    let (depth, truth) = render(&scene, DVec3::new(0.9, 0.3, 0.8), DVec3::new(0.0, 1.5, 0.1));
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let seg = segment_box(&view, &mask_box(&truth), &DepthSegConfig::default()).unwrap();
    let iou = seg.mask.iou(&truth);
    eprintln!("depth segmentation IoU with truth: {iou:.4}");
    // Same bound as above: only the 1 cm band above the floor may be lost.
    assert!(iou >= 0.95, "IoU {iou:.4}");
}

/// The regression below on exact ground truth: a box twice as wide as the object,
/// extended over the bare floor on one side, so its centre third is floor only.
#[test]
fn wide_box_centred_on_the_floor_beside_the_object() {
    let scene = box_on_floor_scene(true);
    let (depth, truth) = render(&scene, DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.5, 0.1));
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let tight = mask_box(&truth);
    for (side, wide) in [
        (
            "right",
            BBox::new(tight.x0, tight.y0, tight.x1 + tight.width(), tight.y1),
        ),
        (
            "left",
            BBox::new(tight.x0 - tight.width(), tight.y0, tight.x1, tight.y1),
        ),
    ] {
        let seg = segment_box(&view, &wide, &DepthSegConfig::default()).expect(side);
        let iou = seg.mask.iou(&truth);
        eprintln!("box widened to the {side}: IoU with truth {iou:.4}");
        // The same 1 cm band as for the tight box is all that may be lost.
        assert!(
            iou >= 0.95,
            "{side}: IoU {iou:.4} (mask {})",
            seg.mask.count()
        );
    }
}

#[test]
fn depth_gap_separates_a_floating_box_from_the_wall_behind() {
    // No support at all: a box 0.8 m in front of a wall, no plane removal. Only the
    // depth-gap rule separates them; the box's silhouette is recovered exactly except
    // where the box's own faces are too oblique for the step rule (none here).
    let scene = Scene {
        wall_y: Some(2.5),
        floor: false,
        boxes: vec![Cuboid {
            lo: DVec3::new(-0.2, 1.5, 0.8),
            hi: DVec3::new(0.2, 1.7, 1.2),
        }],
    };
    let (depth, truth) = render(&scene, DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.6, 1.0));
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let config = DepthSegConfig {
        max_planes: 0,
        ..Default::default()
    };
    let seg = segment_box(&view, &mask_box(&truth), &config).unwrap();
    // Exact: every box pixel is 4-connected to the others with sub-cm steps, and the
    // wall is 0.8 m behind; so the masks are equal.
    assert_eq!(seg.mask, truth);
}

#[test]
fn holes_without_depth_inside_the_object_are_filled() {
    let scene = box_on_floor_scene(true);
    let (mut depth, truth) = render(&scene, DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.5, 0.1));
    let [cx, cy] = mask_box(&truth).center();
    // Knock out a 5x5 hole of depth in the middle of the box.
    for y in cy as u32 - 2..=cy as u32 + 2 {
        for x in cx as u32 - 2..=cx as u32 + 2 {
            depth.set(x, y, 0);
        }
    }
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let filled = segment_box(&view, &mask_box(&truth), &DepthSegConfig::default()).unwrap();
    assert!(filled.mask.get(cx as u32, cy as u32));
    let config = DepthSegConfig {
        fill_holes: false,
        ..Default::default()
    };
    let open = segment_box(&view, &mask_box(&truth), &config).unwrap();
    assert!(!open.mask.get(cx as u32, cy as u32));
    assert_eq!(filled.mask.count(), open.mask.count() + 25);
}

/// Registered depth (a depth camera's image warped to the colour camera, as apc_shelf's
/// RealSense-like frames: 63 % of their pixels have no depth) leaves single missing
/// pixels all over a surface. The box scene with 60 % of its pixels knocked out at
/// random (a fixed hash): with the gaps bridged (Eq. B.2, the default `max_gap_px`) the
/// box comes out whole; with direct neighbours only it falls apart into specks.
#[test]
fn scattered_missing_depth_is_bridged() {
    let scene = box_on_floor_scene(true);
    let (mut depth, truth) = render(&scene, DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.5, 0.1));
    let mut missing = 0usize;
    for y in 0..H {
        for x in 0..W {
            // A splitmix-style hash of the pixel: knocked out when below 0.6.
            let mut h = (y as u64) << 32 | x as u64;
            h = (h ^ (h >> 30)).wrapping_mul(0xbf58476d1ce4e5b9);
            h = (h ^ (h >> 27)).wrapping_mul(0x94d049bb133111eb);
            h ^= h >> 31;
            if ((h >> 11) as f64) < 0.6 * (1u64 << 53) as f64 {
                depth.set(x, y, 0);
                missing += 1;
            }
        }
    }
    assert!(missing > (W * H) as usize / 2);
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let bbox = mask_box(&truth);
    let bridged = segment_box(&view, &bbox, &DepthSegConfig::default()).unwrap();
    let direct = DepthSegConfig {
        max_gap_px: 0,
        ..Default::default()
    };
    let specks = segment_box(&view, &bbox, &direct).unwrap();
    let (iou, iou_direct) = (bridged.mask.iou(&truth), specks.mask.iou(&truth));
    eprintln!(
        "scattered missing depth: IoU {iou:.3} bridged, {iou_direct:.3} direct neighbours only"
    );
    assert!(iou > 0.9, "bridged IoU {iou}");
    assert!(iou_direct < 0.1, "direct IoU {iou_direct}");
}

#[test]
fn empty_depth_gives_no_segment() {
    let depth = Image::filled(W, H, 0u16);
    let k = kinect();
    let view = view_of(&depth, 1000.0, &k);
    let b = BBox::new(100.0, 100.0, 200.0, 200.0);
    assert!(segment_box(&view, &b, &DepthSegConfig::default()).is_none());
}

/// TUM fr1/desk frame 0: colour and its associated depth (TUM scale 5000, Kinect
/// intrinsics as [`kinect`]); `None` (skipped, or failed in CI) without the shared data.
fn tum_frame_0(test: &str) -> Option<(semcell_core::RgbImage, DepthImage)> {
    let dir = semcell_testkit::require("data/rgbd/tum_fr1_desk", test)?;
    let color = semcell_io::read_color(dir.join("rgb/1305031453.359684.png")).unwrap();
    let depth = semcell_io::read_depth(dir.join("depth/1305031453.374112.png")).unwrap();
    Some((color, depth))
}

/// TUM fr1/desk frame 0 with YOLOX-nano's boxes for the keyboard, mouse and monitor
/// (from `semcell segment --model yolox-nano`, fixed here so detection does not enter).
/// No truth exists for this frame; the bounds below come from looking at the overlay
/// this test writes (target/tmp/segment_depth_tum.png): each mask follows its object
/// and leaves out the desk; the monitor's top rows have no depth in the frame.
#[test]
fn real_tum_frame_keyboard_mouse_monitor() {
    let test = "real_tum_frame_keyboard_mouse_monitor";
    let Some((color, depth)) = tum_frame_0(test) else {
        return;
    };
    let k = kinect();
    let view = view_of(&depth, 5000.0, &k);
    // (label, box, fill fraction range, largest depth span in metres). Fill bounds: the
    // object covers much of its box but not its corners (the desk shows there). Depth
    // spans: a keyboard seen obliquely ~0.25 m, a mouse under 0.1 m, the monitor and
    // its frame ~0.3 m; a mask leaking onto the floor (>= 1.4 m away) or the wall would
    // exceed them.
    let boxes = [
        (
            "keyboard",
            BBox::new(0.2, 299.6, 136.7, 477.0),
            0.4..0.9,
            0.35,
        ),
        ("mouse", BBox::new(52.3, 270.0, 122.7, 303.4), 0.3..0.9, 0.1),
        ("tv", BBox::new(0.0, 5.9, 248.5, 226.8), 0.5..0.9, 0.4),
    ];
    let mut objects = Vec::new();
    for (i, (label, b, fill_range, max_span_m)) in boxes.iter().enumerate() {
        let seg = segment_box(&view, b, &DepthSegConfig::default()).expect(label);
        let fill = seg.mask.count() as f32 / b.area();
        let zs: Vec<f32> = (0..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| seg.mask.get(x, y) && depth.get(x, y) > 0)
            .map(|(x, y)| depth.get(x, y) as f32 / 5000.0)
            .collect();
        let (zmin, zmax) = zs
            .iter()
            .fold((f32::MAX, 0.0f32), |a, &z| (a.0.min(z), a.1.max(z)));
        eprintln!(
            "{label}: fill {fill:.2}, z {zmin:.3}..{zmax:.3} m, {} planes removed",
            seg.removed_planes.len()
        );
        assert!(fill_range.contains(&fill), "{label}: fill {fill:.2}");
        assert!(
            zmax - zmin < *max_span_m,
            "{label}: depth {zmin:.3}..{zmax:.3} m"
        );
        // The desk under each object was found and removed as support.
        assert!(!seg.removed_planes.is_empty(), "{label}");
        objects.push(semcell_core::SegmentedObject::new(
            semcell_core::Detection {
                class_index: i,
                label: label.to_string(),
                score: 1.0,
                bbox: *b,
            },
            seg.mask,
        ));
    }
    let overlay = semcell_perception::draw::draw_objects(&color, &objects, &Default::default());
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("segment_depth_tum.png");
    semcell_io::write_color_png(&path, &overlay).unwrap();
    eprintln!("overlay: {}", path.display());
}

/// Regression (the recon engineer's report): on TUM fr1/desk frame 0, yolov12n run on a
/// region crop boxed the keyboard twice as wide as on the full frame, and
/// `segment_box` returned a 2-pixel mask for that box (the full-frame box gave 15,111).
/// The box centre fell on the desk beside the keyboard, so the desk was taken for the
/// object's own face and kept, while a plane through the keyboard was removed as
/// support with everything behind it. Now the support is the plane that reaches beyond
/// the box with something in front of it, and the object need not cover the box
/// centre. Boxes: the reported one, one three times the keyboard's width, one
/// reaching up to the monitor's foot and another detector's; each must give the
/// keyboard of the tight box.
#[test]
fn wide_box_centred_on_the_desk_still_gives_the_keyboard() {
    let test = "wide_box_centred_on_the_desk_still_gives_the_keyboard";
    let Some((color, depth)) = tum_frame_0(test) else {
        return;
    };
    let k = kinect();
    let view = view_of(&depth, 5000.0, &k);
    let config = DepthSegConfig::default();
    // yolov12n's box on the full frame.
    let tight = BBox::new(0.2, 299.6, 136.7, 477.0);
    let keyboard = segment_box(&view, &tight, &config).unwrap().mask;
    let wide = [
        (
            "reported",
            BBox::new(0.491_457_28, 298.243_32, 271.539_92, 479.767_64),
        ),
        ("3x wide", BBox::new(0.0, 298.0, 420.0, 480.0)),
        ("tall", BBox::new(0.0, 200.0, 300.0, 480.0)),
        // YOLOX-nano's box through `semcell segment`: a plane through the keys and
        // the desk beyond them held more points than the desk and was taken as the
        // support (mask 0.09 of the box) until supports had to have nothing just
        // behind them.
        (
            "yolox-nano",
            BBox::new(0.0, 308.318_4, 131.419_2, 478.526_07),
        ),
    ];
    let mut objects = Vec::new();
    for (i, (name, b)) in wide.iter().enumerate() {
        let mask = segment_box(&view, b, &config).expect(name).mask;
        let (inter, union) = (0..H).flat_map(|y| (0..W).map(move |x| (x, y))).fold(
            (0usize, 0usize),
            |(i, u), (x, y)| {
                let (a, b) = (mask.get(x, y), keyboard.get(x, y));
                (i + (a && b) as usize, u + (a || b) as usize)
            },
        );
        let iou = inter as f64 / union as f64;
        let outside = (0..H)
            .flat_map(|y| (0..W).map(move |x| (x, y)))
            .filter(|&(x, y)| mask.get(x, y) && !tight.contains_pixel(x, y))
            .count();
        eprintln!(
            "{name}: {} px (tight box {}), IoU {iou:.3}, {outside} px outside the tight box",
            mask.count(),
            keyboard.count()
        );
        // Tolerances: the wide boxes fit the desk on more context, so its plane and
        // with it the keyboard's low front edge move by a few hundred pixels (measured
        // IoU 0.947-0.971); a paper sheet touching the keyboard's right edge joins it
        // (measured 251-307 px outside the tight box). The bug gave 2 pixels, IoU 0.
        assert!(
            iou >= 0.9,
            "{name}: IoU {iou:.3} with the tight box's keyboard"
        );
        assert!(
            outside <= 800,
            "{name}: {outside} px outside the keyboard's box"
        );
        objects.push(semcell_core::SegmentedObject::new(
            semcell_core::Detection {
                class_index: i,
                label: name.to_string(),
                score: 1.0,
                bbox: *b,
            },
            mask,
        ));
    }
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    for (i, o) in objects.iter().enumerate() {
        let overlay = semcell_perception::draw::draw_objects(
            &color,
            std::slice::from_ref(o),
            &Default::default(),
        );
        semcell_io::write_color_png(
            dir.join(format!("segment_depth_wide_box_{i}.png")),
            &overlay,
        )
        .unwrap();
    }
}
