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
        let mut taps = vec![0.0f32; 9 * c];
        for ch in 0..c {
            for k in 0..9 {
                taps[k * c + ch] = b.dw.weight[ch * 9 + k];
            }
        }
        let (pw_w, pw_b) = matrix(&b.pw, device)?;
        Ok(Self {
            dw_w: Var::from_tensor(&Tensor::from_vec(taps, (9, c), device)?)?,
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
        let taps: Vec<f32> = self.dw_w.as_tensor().flatten_all()?.to_vec1()?;
        let c = self.dw_b.as_tensor().dim(0)?;
        let mut weight = vec![0.0f32; 9 * c];
        for ch in 0..c {
            for k in 0..9 {
                weight[ch * 9 + k] = taps[k * c + ch];
            }
        }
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
