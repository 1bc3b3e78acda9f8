//! ONNX models read back for editing (`semcell_onnx::edit`, what `semcell train
//! detector` does with its base model, and the segmenter's two-lane split):
//! `read_model`, then cutting the graph at each of its first nodes' outputs, pruning to
//! the graph's first output and reading every float initializer must return values or
//! errors, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_onnx::edit::{initializer_f32, prune_to, read_model, split_at};

fuzz_target!(|data: &[u8]| {
    let Ok(model) = read_model(data) else {
        return;
    };
    let cuts: Vec<String> = model
        .graph
        .iter()
        .flat_map(|g| g.node.iter().take(8).flat_map(|n| n.output.iter().cloned()))
        .collect();
    for cut in &cuts {
        let _ = split_at(&model, cut);
    }
    let Some(mut graph) = model.graph else {
        return;
    };
    for t in &graph.initializer {
        if let Some(name) = &t.name {
            let _ = initializer_f32(&graph, name);
        }
    }
    let keep: Vec<String> = graph.output.iter().filter_map(|o| o.name.clone()).take(1).collect();
    let refs: Vec<&str> = keep.iter().map(String::as_str).collect();
    let _ = prune_to(&mut graph, &refs);
});
