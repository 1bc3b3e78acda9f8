//! A small graph builder over [`crate::proto`]: float inputs and outputs with fixed
//! shapes, initializers, nodes with attributes, and the finished [`ModelProto`] or its
//! bytes.

use prost::Message;

use crate::proto::{
    attribute_type, AttributeProto, Dimension, GraphProto, ModelProto, NodeProto,
    OperatorSetIdProto, TensorProto, TensorShapeProto, TypeProto, TypeProtoTensor, ValueInfoProto,
    DATA_TYPE_FLOAT, DATA_TYPE_INT64,
};

/// The ONNX operator set written: opset 13 (Resize, Slice with tensor inputs).
pub const OPSET: i64 = 13;
/// IR version 7, the one that goes with opset 13 (onnx `docs/Versioning.md`).
pub const IR_VERSION: i64 = 7;

/// Builds one ONNX graph, node by node, in topological order.
///
/// ```
/// use semcell_onnx::{Attr, GraphBuilder};
/// let mut g = GraphBuilder::new("tiny");
/// g.input("x", &[1, 2]);
/// let w = g.initializer_f32("w", &[1, 2], &[2.0, 3.0]);
/// g.node("Mul", &["x", &w], &["y"], vec![]);
/// g.node("LeakyRelu", &["y"], &["z"], vec![Attr::float("alpha", 0.1)]);
/// g.output("z", &[1, 2]);
/// let bytes = g.finish("test").to_bytes();
/// let model = semcell_onnx::proto::ModelProto::decode(&bytes[..]).unwrap();
/// assert_eq!(model.graph.unwrap().node.len(), 2);
/// # use prost::Message;
/// ```
#[derive(Debug, Clone, Default)]
pub struct GraphBuilder {
    graph: GraphProto,
}

/// Helpers that make [`AttributeProto`]s of each kind.
pub struct Attr;

impl Attr {
    /// An `INT` attribute.
    pub fn int(name: &str, v: i64) -> AttributeProto {
        AttributeProto {
            name: Some(name.into()),
            i: Some(v),
            r#type: Some(attribute_type::INT),
            ..Default::default()
        }
    }
    /// An `INTS` attribute.
    pub fn ints(name: &str, v: &[i64]) -> AttributeProto {
        AttributeProto {
            name: Some(name.into()),
            ints: v.to_vec(),
            r#type: Some(attribute_type::INTS),
            ..Default::default()
        }
    }
    /// A `FLOAT` attribute.
    pub fn float(name: &str, v: f32) -> AttributeProto {
        AttributeProto {
            name: Some(name.into()),
            f: Some(v),
            r#type: Some(attribute_type::FLOAT),
            ..Default::default()
        }
    }
    /// A `STRING` attribute.
    pub fn string(name: &str, v: &str) -> AttributeProto {
        AttributeProto {
            name: Some(name.into()),
            s: Some(v.as_bytes().to_vec()),
            r#type: Some(attribute_type::STRING),
            ..Default::default()
        }
    }
}

/// A float tensor value of a fixed shape (a graph input or output declaration).
pub fn value_info(name: &str, shape: &[i64]) -> ValueInfoProto {
    ValueInfoProto {
        name: Some(name.into()),
        r#type: Some(TypeProto {
            tensor_type: Some(TypeProtoTensor {
                elem_type: Some(DATA_TYPE_FLOAT),
                shape: Some(TensorShapeProto {
                    dim: shape
                        .iter()
                        .map(|&d| Dimension {
                            dim_value: Some(d),
                            dim_param: None,
                        })
                        .collect(),
                }),
            }),
        }),
    }
}

impl GraphBuilder {
    /// An empty graph called `name`.
    pub fn new(name: &str) -> Self {
        Self {
            graph: GraphProto {
                name: Some(name.into()),
                ..Default::default()
            },
        }
    }

    /// Continues an existing graph (nodes are appended after its own).
    pub fn from_graph(graph: GraphProto) -> Self {
        Self { graph }
    }

    /// The graph built so far.
    pub fn into_graph(self) -> GraphProto {
        self.graph
    }

    /// Declares a float graph input of a fixed shape.
    pub fn input(&mut self, name: &str, shape: &[i64]) {
        self.graph.input.push(value_info(name, shape));
    }

    /// Declares a float graph output of a fixed shape.
    pub fn output(&mut self, name: &str, shape: &[i64]) {
        self.graph.output.push(value_info(name, shape));
    }

    /// Adds a float initializer (row-major `data`, `dims` its shape); returns its name.
    pub fn initializer_f32(&mut self, name: &str, dims: &[i64], data: &[f32]) -> String {
        let raw = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        self.push_initializer(name, dims, DATA_TYPE_FLOAT, raw)
    }

    /// Adds an int64 initializer; returns its name.
    pub fn initializer_i64(&mut self, name: &str, dims: &[i64], data: &[i64]) -> String {
        let raw = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        self.push_initializer(name, dims, DATA_TYPE_INT64, raw)
    }

    fn push_initializer(&mut self, name: &str, dims: &[i64], ty: i32, raw: Vec<u8>) -> String {
        self.graph.initializer.push(TensorProto {
            dims: dims.to_vec(),
            data_type: Some(ty),
            name: Some(name.into()),
            raw_data: Some(raw),
            ..TensorProto::default()
        });
        name.to_string()
    }

    /// Appends a node of the default domain; the node is named after its first output.
    pub fn node(
        &mut self,
        op_type: &str,
        inputs: &[&str],
        outputs: &[&str],
        attributes: Vec<AttributeProto>,
    ) {
        self.graph.node.push(NodeProto {
            input: inputs.iter().map(|s| s.to_string()).collect(),
            output: outputs.iter().map(|s| s.to_string()).collect(),
            name: outputs.first().map(|s| s.to_string()),
            op_type: Some(op_type.into()),
            attribute: attributes,
            domain: None,
        });
    }

    /// Number of nodes so far.
    pub fn node_count(&self) -> usize {
        self.graph.node.len()
    }

    /// The model: this graph, opset [`OPSET`], IR [`IR_VERSION`], `producer` named.
    pub fn finish(self, producer: &str) -> Model {
        Model(ModelProto {
            ir_version: Some(IR_VERSION),
            producer_name: Some(producer.into()),
            producer_version: Some(env!("CARGO_PKG_VERSION").into()),
            doc_string: None,
            graph: Some(self.graph),
            opset_import: vec![OperatorSetIdProto {
                domain: Some(String::new()),
                version: Some(OPSET),
            }],
        })
    }
}

/// A finished model.
#[derive(Debug, Clone, PartialEq)]
pub struct Model(pub ModelProto);

impl Model {
    /// The protobuf bytes of the `.onnx` file.
    pub fn to_bytes(&self) -> Vec<u8> {
        self.0.encode_to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_zero_is_written() {
        // proto2 `optional`: i = 0 must still be on the wire (tag 3, varint 0).
        let bytes = Attr::int("axis", 0).encode_to_vec();
        let decoded = AttributeProto::decode(&bytes[..]).unwrap();
        assert_eq!(decoded.i, Some(0));
        assert!(bytes.windows(2).any(|w| w == [0x18, 0x00]), "{bytes:?}");
    }

    #[test]
    fn field_numbers_match_onnx_proto() {
        // ModelProto.ir_version = 1 (varint): key 0x08; graph = 7: key 0x3a;
        // opset_import = 8: key 0x42.
        let model = GraphBuilder::new("g").finish("p").to_bytes();
        assert_eq!(&model[..2], &[0x08, IR_VERSION as u8]);
        assert!(model.contains(&0x3a) && model.contains(&0x42));
    }
}
