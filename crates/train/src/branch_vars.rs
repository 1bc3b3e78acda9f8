//! The trained parameters of one branch block of a YOLOX head (`branch_graph`): the
//! depthwise 3x3 convolution (Eq. D.1, `dwconv`) and the 1x1 convolution as a product,
//! each with its bias and SiLU (`x sigmoid(x)`), on channel-last features.

use candle_core::{Device, Tensor, Var};

use crate::bias_silu::bias_silu;
use crate::branch_graph::{Block, Depthwise3};
use crate::dwconv::depthwise3;
use crate::head::{conv_of, matrix};
use crate::Result;

/// The parameters of one branch block.
pub struct BlockVars {
    /// Depthwise weight `[9, C]` (tap-major, Eq. D.1).
    pub dw_w: Var,
    /// `[C]`.
    pub dw_b: Var,
    /// 1x1 weight `[C_in, C_out]`.
    pub pw_w: Var,
    /// `[C_out]`.
    pub pw_b: Var,
}

impl BlockVars {
    /// The block's pretrained weights as parameters.
    pub fn new(b: &Block, device: &Device) -> Result<Self> {
        let c = b.dw.channels;
        // ONNX's [C][9] to the op's tap-major [9, C].
        let taps = Tensor::from_vec(b.dw.weight.clone(), (c, 9), device)?
            .t()?
            .contiguous()?;
        let (pw_w, pw_b) = matrix(&b.pw, device)?;
        Ok(Self {
            dw_w: Var::from_tensor(&taps)?,
            dw_b: Var::from_tensor(&Tensor::from_vec(b.dw.bias.clone(), c, device)?)?,
            pw_w,
            pw_b,
        })
    }

    /// `SiLU(pw(SiLU(dw(x))))` on `x` `[B, gh, gw, C]`.
    pub fn forward(&self, x: &Tensor) -> Result<Tensor> {
        let (b, h, w, c) = x.dims4()?;
        let y = bias_silu(
            &depthwise3(x, self.dw_w.as_tensor())?,
            self.dw_b.as_tensor(),
        )?;
        let y = bias_silu(
            &y.reshape((b * h * w, c))?.matmul(self.pw_w.as_tensor())?,
            self.pw_b.as_tensor(),
        )?;
        Ok(y.reshape((b, h, w, c))?)
    }

    /// The block as the export writes it (ONNX weight layouts).
    pub fn block(&self) -> Result<Block> {
        let c = self.dw_b.as_tensor().dim(0)?;
        let weight: Vec<f32> = self
            .dw_w
            .as_tensor()
            .t()?
            .contiguous()?
            .flatten_all()?
            .to_vec1()?;
        Ok(Block {
            dw: Depthwise3 {
                channels: c,
                weight,
                bias: self.dw_b.as_tensor().to_vec1()?,
            },
            pw: conv_of(&self.pw_w, &self.pw_b)?,
        })
    }
}
