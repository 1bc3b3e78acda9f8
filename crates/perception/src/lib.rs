//! semcell-perception: Two-stage perception: ONNX detectors and segmenters (tract, ONNX Runtime), decoders, NMS, per-box segmentation, depth-based segmentation.
