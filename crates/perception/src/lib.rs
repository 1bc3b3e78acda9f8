//! semcell-perception: two-stage perception with real ONNX models (being written).

pub mod plane;
