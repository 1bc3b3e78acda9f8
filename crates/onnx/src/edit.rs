//! Editing an existing ONNX graph: read a model's bytes, keep only the nodes that some
//! chosen tensors need (so inner tensors can become the graph's outputs), and continue
//! it with a [`GraphBuilder`](crate::GraphBuilder) (`GraphBuilder::from_graph`).
//!
//! The messages of [`crate::proto`] are a subset of onnx.proto: fields it leaves out
//! are dropped when a model is read. [`read_model`] refuses models that would lose
//! tensor data that way (a tensor without `raw_data`), so an edited graph computes what
//! the original did.

use std::collections::HashSet;

use prost::Message;

use crate::proto::{GraphProto, ModelProto, TensorProto};

/// Why a model cannot be edited.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EditError {
    /// The bytes are not an ONNX `ModelProto`.
    #[error("not an ONNX model: {0}")]
    Decode(#[from] prost::DecodeError),
    /// The model has no graph.
    #[error("the model has no graph")]
    NoGraph,
    /// A constant tensor keeps its values in a field this subset does not read.
    #[error("tensor {name:?} has no raw_data (typed data fields are not supported)")]
    TypedData {
        /// The tensor's name.
        name: String,
    },
    /// A tensor that should be kept is produced by no node and is no input or
    /// initializer.
    #[error("no node, input or initializer gives tensor {0:?}")]
    Unknown(String),
}

/// Decodes `bytes` as a model whose every constant tensor holds `raw_data`.
pub fn read_model(bytes: &[u8]) -> Result<ModelProto, EditError> {
    let model = ModelProto::decode(bytes)?;
    let graph = model.graph.as_ref().ok_or(EditError::NoGraph)?;
    let constants = graph.initializer.iter().chain(
        graph
            .node
            .iter()
            .flat_map(|n| n.attribute.iter().filter_map(|a| a.t.as_ref())),
    );
    for t in constants {
        if t.raw_data.is_none() && !t.dims.contains(&0) {
            return Err(EditError::TypedData {
                name: t.name.clone().unwrap_or_default(),
            });
        }
    }
    Ok(model)
}

/// Keeps the nodes that `keep` (tensor names) need, in their order, and the
/// initializers they read; the graph's outputs are cleared (declare new ones).
pub fn prune_to(graph: &mut GraphProto, keep: &[&str]) -> Result<(), EditError> {
    let mut needed: HashSet<String> = keep.iter().map(|s| s.to_string()).collect();
    let mut kept = vec![false; graph.node.len()];
    for (i, node) in graph.node.iter().enumerate().rev() {
        if node.output.iter().any(|o| needed.contains(o)) {
            kept[i] = true;
            needed.extend(node.input.iter().filter(|s| !s.is_empty()).cloned());
        }
    }
    let produced: HashSet<&String> = graph
        .node
        .iter()
        .zip(&kept)
        .filter(|(_, k)| **k)
        .flat_map(|(n, _)| n.output.iter())
        .chain(graph.input.iter().filter_map(|v| v.name.as_ref()))
        .chain(graph.initializer.iter().filter_map(|t| t.name.as_ref()))
        .collect();
    if let Some(missing) = keep.iter().find(|k| !produced.contains(&k.to_string())) {
        return Err(EditError::Unknown(missing.to_string()));
    }
    let mut i = 0;
    graph.node.retain(|_| {
        i += 1;
        kept[i - 1]
    });
    graph
        .initializer
        .retain(|t: &TensorProto| t.name.as_ref().is_some_and(|n| needed.contains(n)));
    graph
        .value_info
        .retain(|v| v.name.as_ref().is_some_and(|n| needed.contains(n)));
    graph.output.clear();
    Ok(())
}

/// The `f32` values of a float initializer called `name`, with its dims.
pub fn initializer_f32(graph: &GraphProto, name: &str) -> Option<(Vec<i64>, Vec<f32>)> {
    let t = graph
        .initializer
        .iter()
        .find(|t| t.name.as_deref() == Some(name))?;
    if t.data_type != Some(crate::proto::DATA_TYPE_FLOAT) {
        return None;
    }
    let raw = t.raw_data.as_ref()?;
    let values = raw
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect();
    Some((t.dims.clone(), values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::GraphBuilder;

    fn chain() -> GraphProto {
        // x -> Relu -> a -> Neg -> b ; a -> Exp -> c (output); w is read by Mul only.
        let mut g = GraphBuilder::new("g");
        g.input("x", &[1]);
        let w = g.initializer_f32("w", &[1], &[2.0]);
        g.node("Relu", &["x"], &["a"], vec![]);
        g.node("Mul", &["a", &w], &["b"], vec![]);
        g.node("Exp", &["a"], &["c"], vec![]);
        g.output("c", &[1]);
        g.into_graph()
    }

    #[test]
    fn pruning_keeps_what_the_new_outputs_need() {
        let mut g = chain();
        prune_to(&mut g, &["a"]).unwrap();
        let ops: Vec<_> = g.node.iter().map(|n| n.op_type.clone().unwrap()).collect();
        assert_eq!(ops, ["Relu"]);
        assert!(g.initializer.is_empty() && g.output.is_empty());
        let mut g = chain();
        prune_to(&mut g, &["b"]).unwrap();
        assert_eq!(g.node.len(), 2);
        assert_eq!(g.initializer.len(), 1);
        assert!(matches!(prune_to(&mut chain(), &["zz"]), Err(EditError::Unknown(n)) if n == "zz"));
    }

    #[test]
    fn models_round_trip_and_typed_tensors_are_refused() {
        let model = GraphBuilder::from_graph(chain()).finish("t");
        let back = read_model(&model.to_bytes()).unwrap();
        assert_eq!(back, model.0);
        let mut g = chain();
        g.initializer[0].raw_data = None;
        let bytes = GraphBuilder::from_graph(g).finish("t").to_bytes();
        assert!(matches!(read_model(&bytes), Err(EditError::TypedData { name }) if name == "w"));
        let (dims, v) = initializer_f32(&chain(), "w").unwrap();
        assert_eq!((dims, v), (vec![1], vec![2.0]));
    }
}
