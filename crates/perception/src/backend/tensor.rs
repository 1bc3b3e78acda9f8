//! The tensors that go in and out of a backend: dense, row-major `f32`.

use crate::PerceptionError;

/// A dense row-major `f32` tensor.
#[derive(Debug, Clone, PartialEq)]
pub struct Tensor {
    shape: Vec<usize>,
    data: Vec<f32>,
}

impl Tensor {
    /// A tensor from its shape and row-major data; the lengths must agree.
    pub fn new(shape: Vec<usize>, data: Vec<f32>) -> Result<Self, PerceptionError> {
        let n: usize = shape.iter().product();
        if n != data.len() {
            return Err(PerceptionError::InvalidInput(format!(
                "tensor of shape {shape:?} needs {n} values, got {}",
                data.len()
            )));
        }
        Ok(Self { shape, data })
    }

    /// Like [`Tensor::new`] for callers that computed the lengths themselves.
    /// Panics when they disagree (a broken invariant, not bad input).
    pub(crate) fn from_parts(shape: Vec<usize>, data: Vec<f32>) -> Self {
        assert_eq!(
            shape.iter().product::<usize>(),
            data.len(),
            "tensor {shape:?}"
        );
        Self { shape, data }
    }

    /// The shape.
    pub fn shape(&self) -> &[usize] {
        &self.shape
    }

    /// The values, row-major.
    pub fn data(&self) -> &[f32] {
        &self.data
    }

    /// The shape without leading 1s (`[1, 84, 8400]` -> `[84, 8400]`), at least rank 1.
    pub fn squeezed_shape(&self) -> &[usize] {
        let lead = self.shape.iter().take_while(|&&d| d == 1).count();
        let lead = lead.min(self.shape.len().saturating_sub(1));
        &self.shape[lead..]
    }

    /// Consumes the tensor, returning its shape and values.
    pub fn into_parts(self) -> (Vec<usize>, Vec<f32>) {
        (self.shape, self.data)
    }
}

/// Name and shape of a model input or output; `None` marks a dimension the model
/// leaves open.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TensorInfo {
    /// Tensor name in the ONNX graph.
    pub name: String,
    /// Dimensions; `None` = symbolic or unknown.
    pub shape: Vec<Option<usize>>,
}

impl TensorInfo {
    /// The shape when every dimension is known.
    pub fn fixed_shape(&self) -> Option<Vec<usize>> {
        self.shape.iter().copied().collect()
    }
}

/// The outputs of one run, in the model's order.
#[derive(Debug, Clone, Default)]
pub struct Outputs {
    tensors: Vec<(String, Tensor)>,
}

impl Outputs {
    /// Wraps named tensors.
    pub fn new(tensors: Vec<(String, Tensor)>) -> Self {
        Self { tensors }
    }

    /// The output called `name`.
    pub fn get(&self, name: &str) -> Option<&Tensor> {
        self.tensors.iter().find(|(n, _)| n == name).map(|(_, t)| t)
    }

    /// The `i`-th output.
    pub fn at(&self, i: usize) -> Option<&Tensor> {
        self.tensors.get(i).map(|(_, t)| t)
    }

    /// `name`, or the first output when `name` is empty.
    pub fn get_or_first(&self, name: &str) -> Option<&Tensor> {
        if name.is_empty() {
            self.at(0)
        } else {
            self.get(name)
        }
    }

    /// Takes out `name`, or the first output when `name` is empty (no copy).
    pub fn take_or_first(&mut self, name: &str) -> Option<Tensor> {
        let i = if name.is_empty() {
            (!self.tensors.is_empty()).then_some(0)
        } else {
            self.tensors.iter().position(|(n, _)| n == name)
        }?;
        Some(self.tensors.swap_remove(i).1)
    }

    /// `(name, tensor)` pairs in the model's order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &Tensor)> {
        self.tensors.iter().map(|(n, t)| (n.as_str(), t))
    }

    /// Number of outputs.
    pub fn len(&self) -> usize {
        self.tensors.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.tensors.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_and_lookup() {
        let t = Tensor::new(vec![1, 2, 3], vec![0.0; 6]).unwrap();
        assert_eq!(t.squeezed_shape(), &[2, 3]);
        assert!(Tensor::new(vec![2, 2], vec![0.0; 3]).is_err());
        let one = Tensor::new(vec![1, 1], vec![5.0]).unwrap();
        assert_eq!(one.squeezed_shape(), &[1]);
        let out = Outputs::new(vec![("a".into(), t), ("b".into(), one)]);
        assert_eq!(out.get("b").unwrap().data(), &[5.0]);
        assert_eq!(out.get_or_first("").unwrap().shape(), &[1, 2, 3]);
        assert!(out.get("c").is_none());
    }
}
