//! Darknet `.cfg` + `.weights` (`semcell models import-darknet`): the input up to its
//! first NUL byte is the cfg text, the rest the weights' floats (after a valid 0.2
//! header, so that the layers' reads are reached); both go through
//! `semcell_onnx::darknet::import`, which must return an error, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;
use semcell_onnx::darknet::{import, ImportConfig};
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    let split = data.iter().position(|&b| b == 0).unwrap_or(data.len());
    let Ok(cfg) = std::str::from_utf8(&data[..split]) else {
        return;
    };
    let mut weights: Vec<u8> = [0i32, 2, 0].iter().flat_map(|v| v.to_le_bytes()).collect();
    weights.extend(0u64.to_le_bytes());
    weights.extend_from_slice(data.get(split + 1..).unwrap_or(&[]));
    // Keep the graph small: a fuzzed [net] may ask for a huge input, which is legal.
    let config = ImportConfig {
        input_size: Some((32, 32)),
        ..ImportConfig::default()
    };
    let _ = import(cfg, Path::new("fuzz.cfg"), &weights, Path::new("fuzz.weights"), &config);
});
