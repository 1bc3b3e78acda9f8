//! Bad Darknet input: each mistake is a one-line error naming the file (and the line
//! for a cfg), and the shapes of a small hand-made network are Darknet's.

use std::path::Path;

use semcell_onnx::darknet::{import, parse, ImportConfig, Layer};

const CFG: &str = "\
[net]
width=64
height=64
channels=3

[convolutional]
batch_normalize=1
filters=4
size=3
stride=2
pad=1
activation=leaky

[maxpool]
size=2
stride=2

[route]
layers=-1
groups=2
group_id=1

[convolutional]
filters=18
size=1
activation=linear

[yolo]
mask=0,1,2
anchors=10,14, 23,27, 37,58
classes=1
";

/// Weights for `CFG`: conv0 4 x (bias, scale, mean, var) + 4*3*3*3, conv3 18 + 18*2.
fn weights(extra_floats: isize) -> Vec<u8> {
    let mut w: Vec<u8> = [0i32, 2, 0].iter().flat_map(|v| v.to_le_bytes()).collect();
    w.extend(0u64.to_le_bytes());
    let n = (4 * 4 + 4 * 27 + 18 + 18 * 2) as isize + extra_floats;
    for i in 0..n {
        w.extend((0.01 * i as f32 + 1.0).to_le_bytes());
    }
    w
}

fn run(cfg: &str, weights: &[u8]) -> Result<semcell_onnx::darknet::Imported, String> {
    import(
        cfg,
        Path::new("net.cfg"),
        weights,
        Path::new("net.weights"),
        &ImportConfig::default(),
    )
    .map_err(|e| e.to_string())
}

#[test]
fn shapes_follow_darknet() {
    let net = run(CFG, &weights(0)).unwrap();
    // 64 -> conv stride 2 (pad 1): 32 -> maxpool 2/2 (pad 1 split 0 + 1): 16; the route
    // takes channels 2..4; the head is [1, 18, 16, 16].
    assert_eq!(net.heads.len(), 1);
    assert_eq!(net.heads[0].grid, (16, 16));
    let g = net.model.0.graph.as_ref().unwrap();
    let out = &g.output[0];
    let dims: Vec<i64> = out
        .r#type
        .as_ref()
        .unwrap()
        .tensor_type
        .as_ref()
        .unwrap()
        .shape
        .as_ref()
        .unwrap()
        .dim
        .iter()
        .map(|d| d.dim_value.unwrap())
        .collect();
    assert_eq!(dims, [1, 18, 16, 16]);
    let ops: Vec<&str> = g
        .node
        .iter()
        .map(|n| n.op_type.as_deref().unwrap())
        .collect();
    assert_eq!(
        ops,
        ["Conv", "LeakyRelu", "MaxPool", "Slice", "Conv", "Identity"]
    );
    let pads = &g.node[2]
        .attribute
        .iter()
        .find(|a| a.name.as_deref() == Some("pads"))
        .unwrap()
        .ints;
    assert_eq!(pads, &[0, 0, 1, 1]);
    match &parse(CFG, Path::new("net.cfg")).unwrap().layers[2].0 {
        Layer::Route {
            layers,
            groups,
            group_id,
        } => assert_eq!(
            (layers.as_slice(), *groups, *group_id),
            (&[1usize][..], 2, 1)
        ),
        other => panic!("{other:?}"),
    }
}

#[test]
fn truncated_and_overlong_weights_are_named() {
    let e = run(CFG, &weights(-1)).unwrap_err();
    assert!(
        e.starts_with("net.weights: truncated: layer 3 [convolutional] weights"),
        "{e}"
    );
    let e = run(CFG, &weights(2)).unwrap_err();
    assert_eq!(
        e,
        "net.weights: wrong weight count: 8 bytes (2 floats) left after the last layer"
    );
    let e = run(CFG, &weights(0)[..10]).unwrap_err();
    assert!(e.starts_with("net.weights: truncated header"), "{e}");
}

#[test]
fn cfg_mistakes_name_file_and_line() {
    let w = weights(0);
    let cases = [
        (CFG.replace("activation=leaky", "activation=gelu"), "net.cfg:12: [convolutional] unsupported activation \"gelu\""),
        (CFG.replace("[maxpool]", "[reorg3d]"), "net.cfg:14: unsupported section [reorg3d]"),
        (CFG.replace("stride=2\npad=1", "stride=2\npad 1"), "net.cfg:11: expected key=value, got \"pad 1\""),
        (CFG.replace("filters=4", "filters=four"), "net.cfg:8: [convolutional] filters=four: not a number"),
        (CFG.replace("layers=-1", "layers=-9"), "net.cfg:19: [route] layer -9 (absolute -7) is not an earlier layer of layer 2"),
        (CFG.replace("filters=18", "filters=17"), "net.cfg:28: layer 4: [yolo] expects 3 anchors x (5 + 1 classes) = 18 channels, its input has 17"),
        (CFG.replace("[net]", "[network"), "net.cfg:1: malformed section header \"[network\""),
    ];
    for (cfg, want) in cases {
        let e = run(&cfg, &w).unwrap_err();
        assert_eq!(e, want);
        assert_eq!(e.lines().count(), 1);
    }
}
