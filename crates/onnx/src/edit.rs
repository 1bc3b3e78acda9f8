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

use crate::proto::{
    GraphProto, ModelProto, TensorProto, TypeProto, TypeProtoTensor, ValueInfoProto,
    DATA_TYPE_FLOAT,
};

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
    #[error("tensor {name:?} holds no data in raw_data or a typed field read here")]
    TypedData {
        /// The tensor's name.
        name: String,
    },
    /// An attribute of a type this subset does not read (a subgraph, strings, tensors).
    #[error("attribute {name:?} has type {ty}, which is not read here")]
    AttributeType {
        /// The attribute's name.
        name: String,
        /// Its `AttributeProto.AttributeType`.
        ty: i32,
    },
    /// A cut that more tensors than the one named would cross ([`split_at`]).
    #[error("cutting at {cut:?} is not a clean cut: the second part also needs {other:?}")]
    Crossing {
        /// The tensor the graph was to be cut at.
        cut: String,
        /// Another tensor of the first part (or a graph input) the second part reads.
        other: String,
    },
    /// A tensor that should be kept is produced by no node and is no input or
    /// initializer.
    #[error("no node, input or initializer gives tensor {0:?}")]
    Unknown(String),
}

/// Decodes `bytes` as a model that this subset keeps whole: every constant tensor holds
/// its values in `raw_data` or a typed field read here, and every attribute is of a type
/// read here (no subgraphs, no lists of strings or tensors).
pub fn read_model(bytes: &[u8]) -> Result<ModelProto, EditError> {
    let model = ModelProto::decode(bytes)?;
    let graph = model.graph.as_ref().ok_or(EditError::NoGraph)?;
    for a in graph.node.iter().flat_map(|n| &n.attribute) {
        use crate::proto::attribute_type::*;
        if let Some(ty) = a
            .r#type
            .filter(|t| ![FLOAT, INT, STRING, TENSOR, FLOATS, INTS].contains(t))
        {
            return Err(EditError::AttributeType {
                name: a.name.clone().unwrap_or_default(),
                ty,
            });
        }
    }
    let constants = graph.initializer.iter().chain(
        graph
            .node
            .iter()
            .flat_map(|n| n.attribute.iter().filter_map(|a| a.t.as_ref())),
    );
    for t in constants {
        let has_data = t.raw_data.is_some()
            || !t.float_data.is_empty()
            || !t.int32_data.is_empty()
            || !t.int64_data.is_empty();
        if !has_data && !t.dims.contains(&0) {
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

/// Cuts `model` in two at tensor `cut`, to run it as two runs one after the other: the
/// head computes `cut` from the graph's inputs (its only output), the tail the graph's
/// outputs from `cut` (its only input). The cut is clean when the tail reads nothing of
/// the head but `cut`, no other inner tensor and no graph input; else
/// [`EditError::Crossing`] names the first other tensor. Both parts keep the model's IR
/// version and opsets; `cut` is declared as a float tensor whose shape the runtime
/// infers (or the caller fixes).
pub fn split_at(model: &ModelProto, cut: &str) -> Result<(ModelProto, ModelProto), EditError> {
    let graph = model.graph.as_ref().ok_or(EditError::NoGraph)?;
    let initializers: HashSet<&str> = graph
        .initializer
        .iter()
        .filter_map(|t| t.name.as_deref())
        .collect();
    let mut head = graph.clone();
    prune_to(&mut head, &[cut])?;
    let head_tensors: HashSet<String> = head.node.iter().flat_map(|n| n.output.clone()).collect();
    let crossing = |other: &str| EditError::Crossing {
        cut: cut.to_string(),
        other: other.to_string(),
    };
    let outputs: Vec<&str> = graph
        .output
        .iter()
        .filter_map(|v| v.name.as_deref())
        .collect();
    if let Some(o) = outputs
        .iter()
        .find(|o| head_tensors.contains(**o) || **o == cut)
    {
        return Err(crossing(o));
    }
    let mut tail = graph.clone();
    prune_to(&mut tail, &outputs)?;
    tail.node
        .retain(|n| !n.output.iter().any(|o| head_tensors.contains(o)));
    let tail_tensors: HashSet<&String> = tail.node.iter().flat_map(|n| &n.output).collect();
    for input in tail.node.iter().flat_map(|n| &n.input) {
        let inner = input.is_empty() || tail_tensors.contains(input) || input == cut;
        if !inner && !initializers.contains(input.as_str()) {
            return Err(crossing(input));
        }
    }
    let reads = |g: &GraphProto| -> HashSet<String> {
        g.node
            .iter()
            .flat_map(|n| n.input.iter().cloned())
            .collect()
    };
    let tail_reads = reads(&tail);
    tail.initializer
        .retain(|t| t.name.as_ref().is_some_and(|n| tail_reads.contains(n)));
    let head_reads = reads(&head);
    head.initializer
        .retain(|t| t.name.as_ref().is_some_and(|n| head_reads.contains(n)));
    // Inputs that are initializers (IR < 4 lists them) go with the part that reads them.
    let cut_info = graph
        .value_info
        .iter()
        .find(|v| v.name.as_deref() == Some(cut))
        .cloned()
        .unwrap_or_else(|| float_tensor(cut));
    head.input
        .retain(|v| v.name.as_ref().is_some_and(|n| head_reads.contains(n)));
    head.output = vec![cut_info.clone()];
    tail.input.retain(|v| {
        v.name
            .as_ref()
            .is_some_and(|n| tail_reads.contains(n) && initializers.contains(n.as_str()))
    });
    tail.input.insert(0, cut_info);
    tail.output = graph.output.clone();
    let part = |g: GraphProto| ModelProto {
        graph: Some(g),
        ..model.clone()
    };
    Ok((part(head), part(tail)))
}

/// A float tensor of unknown shape called `name`.
pub fn float_tensor(name: &str) -> ValueInfoProto {
    ValueInfoProto {
        name: Some(name.to_string()),
        r#type: Some(TypeProto {
            tensor_type: Some(TypeProtoTensor {
                elem_type: Some(DATA_TYPE_FLOAT),
                shape: None,
            }),
        }),
    }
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
    fn a_clean_cut_gives_two_parts_and_a_crossing_one_is_refused() {
        // x -> Relu -> a -> Mul(w) -> b -> Exp -> c (output): cut at a or b.
        let mut g = GraphBuilder::new("g");
        g.input("x", &[1]);
        let w = g.initializer_f32("w", &[1], &[2.0]);
        g.node("Relu", &["x"], &["a"], vec![]);
        g.node("Mul", &["a", &w], &["b"], vec![]);
        g.node("Exp", &["b"], &["c"], vec![]);
        g.output("c", &[1]);
        let model = g.clone().finish("t").0;
        let ops = |m: &ModelProto| -> Vec<String> {
            let g = m.graph.as_ref().unwrap();
            g.node.iter().map(|n| n.op_type.clone().unwrap()).collect()
        };
        let names = |v: &[ValueInfoProto]| -> Vec<String> {
            v.iter().map(|v| v.name.clone().unwrap()).collect()
        };
        let (head, tail) = split_at(&model, "a").unwrap();
        assert_eq!(
            (ops(&head), ops(&tail)),
            (
                vec!["Relu".to_string()],
                vec!["Mul".to_string(), "Exp".into()]
            )
        );
        let (hg, tg) = (head.graph.unwrap(), tail.graph.unwrap());
        assert_eq!(
            (names(&hg.input), names(&hg.output)),
            (vec!["x".to_string()], vec!["a".to_string()])
        );
        assert_eq!(
            (names(&tg.input), names(&tg.output)),
            (vec!["a".to_string()], vec!["c".to_string()])
        );
        assert!(hg.initializer.is_empty() && tg.initializer.len() == 1);
        let (head, tail) = split_at(&model, "b").unwrap();
        assert_eq!(ops(&head), ["Relu", "Mul"]);
        assert_eq!(head.graph.unwrap().initializer.len(), 1);
        assert_eq!(ops(&tail), ["Exp"]);
        // A skip connection: d = a + b reads a past the cut at b.
        let mut g = GraphBuilder::new("g");
        g.input("x", &[1]);
        g.node("Relu", &["x"], &["a"], vec![]);
        g.node("Exp", &["a"], &["b"], vec![]);
        g.node("Add", &["a", "b"], &["d"], vec![]);
        g.output("d", &[1]);
        let model = g.finish("t").0;
        assert!(
            matches!(split_at(&model, "b"), Err(EditError::Crossing { other, .. }) if other == "a")
        );
        assert!(split_at(&model, "a").is_ok());
        assert!(matches!(split_at(&model, "zz"), Err(EditError::Unknown(n)) if n == "zz"));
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
