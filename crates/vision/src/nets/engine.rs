//! A small channels-last CPU runtime for the four networks' layers.
//!
//! The networks are MobileNet-style: 1×1 convolutions (a matrix product over the pixels), depthwise 3×3 and 5×5
//! convolutions, ReLU6, PReLU, residual adds, 2× pooling and resizing. burn's generic NCHW kernels spent most of
//! their time in depthwise convolutions, element-wise clamps and layout copies; here activations stay
//! channels-last (`H × W × C`), so a depthwise tap and every element-wise op run over contiguous channels, and a
//! 1×1 convolution is one `gemm` call. The layers' weights come from burn's modules, loaded from the shipped
//! burnpack files; `native.rs` holds each network's graph, generated from burn's ONNX import.
//!
//! [`Act`] offers the tensor methods the generated graphs call (`clamp`, `add`, `pad`, `permute`, …) with burn's
//! meaning, on logical NCHW shapes.

use std::sync::Arc;

use burn::module::Param;
use burn::nn::conv::Conv2d;
use burn::nn::interpolate::{Interpolate2d, InterpolateMode};
use burn::nn::pool::MaxPool2d;
use burn::nn::{PRelu, PaddingConfig2d};
use burn::tensor::ops::PadMode;
use burn::tensor::Tensor;

use crate::{Error, Result};

/// An activation: a logical shape (NCHW for 4-D maps) and its values.
#[derive(Clone, Debug)]
pub(crate) struct Act {
    shape: Vec<usize>,
    /// A 4-D map `[1, C, H, W]` stored `H × W × C`; otherwise row-major in `shape`.
    channels_last: bool,
    data: Arc<Vec<f32>>,
}

impl Act {
    /// A `[1, h, w, c]` input, row-major (what the networks take before their first transpose).
    pub fn nhwc(data: Vec<f32>, h: usize, w: usize, c: usize) -> Self {
        assert_eq!(data.len(), h * w * c);
        Act {
            shape: vec![1, h, w, c],
            channels_last: false,
            data: Arc::new(data),
        }
    }

    fn map(c: usize, h: usize, w: usize, data: Vec<f32>) -> Self {
        debug_assert_eq!(data.len(), c * h * w);
        Act {
            shape: vec![1, c, h, w],
            channels_last: true,
            data: Arc::new(data),
        }
    }

    /// `(C, H, W)` of a map.
    fn chw(&self) -> (usize, usize, usize) {
        assert!(
            self.shape.len() == 4 && self.shape[0] == 1,
            "not a map: {:?}",
            self.shape
        );
        (self.shape[1], self.shape[2], self.shape[3])
    }

    /// The same map stored channels-last.
    fn into_channels_last(self) -> Self {
        if self.channels_last {
            return self;
        }
        let (c, h, w) = self.chw();
        let src = &self.data;
        let mut out = vec![0.0; src.len()];
        for ch in 0..c {
            for p in 0..h * w {
                out[p * c + ch] = src[ch * h * w + p];
            }
        }
        Act::map(c, h, w, out)
    }

    /// The same tensor stored row-major in its logical shape.
    fn into_row_major(self) -> Self {
        if !self.channels_last {
            return self;
        }
        let (c, h, w) = self.chw();
        if c == 1 || h * w == 1 {
            return Act {
                channels_last: false,
                ..self
            };
        }
        let src = &self.data;
        let mut out = vec![0.0; src.len()];
        for p in 0..h * w {
            for ch in 0..c {
                out[ch * h * w + p] = src[p * c + ch];
            }
        }
        Act {
            shape: self.shape,
            channels_last: false,
            data: Arc::new(out),
        }
    }

    /// The values, row-major in the logical shape.
    pub fn into_vec(self) -> Vec<f32> {
        let t = self.into_row_major();
        Arc::try_unwrap(t.data).unwrap_or_else(|d| (*d).clone())
    }

    fn values_mut(&mut self) -> &mut Vec<f32> {
        Arc::make_mut(&mut self.data)
    }

    /// The logical shape.
    pub fn dims<const N: usize>(&self) -> [usize; N] {
        self.shape.as_slice().try_into().expect("rank")
    }

    /// burn's `permute`: the two layout changes around a channels-last map cost nothing.
    pub fn permute<const N: usize>(self, axes: [usize; N]) -> Self {
        if N == 4 && axes[..] == [0, 3, 1, 2] && !self.channels_last && self.shape[0] == 1 {
            let (h, w, c) = (self.shape[1], self.shape[2], self.shape[3]);
            return Act {
                shape: vec![1, c, h, w],
                channels_last: true,
                data: self.data,
            };
        }
        if N == 4 && axes[..] == [0, 2, 3, 1] && self.channels_last {
            let (c, h, w) = self.chw();
            return Act {
                shape: vec![1, h, w, c],
                channels_last: false,
                data: self.data,
            };
        }
        let t = self.into_row_major();
        let shape: Vec<usize> = axes.iter().map(|&a| t.shape[a]).collect();
        let strides = row_major_strides(&t.shape);
        let mut out = Vec::with_capacity(t.data.len());
        let mut index = vec![0usize; N];
        for _ in 0..t.data.len() {
            let at: usize = (0..N).map(|d| index[d] * strides[axes[d]]).sum();
            out.push(t.data[at]);
            for d in (0..N).rev() {
                index[d] += 1;
                if index[d] < shape[d] {
                    break;
                }
                index[d] = 0;
            }
        }
        Act {
            shape,
            channels_last: false,
            data: Arc::new(out),
        }
    }

    /// burn's `reshape` (row-major).
    pub fn reshape<const N: usize>(self, dims: [usize; N]) -> Self {
        let t = self.into_row_major();
        assert_eq!(dims.iter().product::<usize>(), t.data.len(), "reshape");
        Act {
            shape: dims.to_vec(),
            ..t
        }
    }

    /// burn's `squeeze_dims`: drops the given size-1 axes.
    pub fn squeeze_dims<const N: usize>(self, axes: &[usize]) -> Self {
        let t = self.into_row_major();
        let shape: Vec<usize> = (0..t.shape.len())
            .filter(|d| !axes.contains(d))
            .map(|d| t.shape[d])
            .collect();
        assert_eq!(shape.len(), N, "squeeze_dims");
        Act { shape, ..t }
    }

    /// A 1-D bias used as a row: broadcasting in [`Act::add`] covers it.
    pub fn unsqueeze(self) -> Self {
        self
    }

    /// burn's `clamp` (ReLU6 in these networks), in place.
    pub fn clamp(mut self, lo: f64, hi: f64) -> Self {
        let (lo, hi) = (lo as f32, hi as f32);
        for v in self.values_mut().iter_mut() {
            *v = v.max(lo).min(hi);
        }
        self
    }

    /// The logistic function.
    pub fn sigmoid(mut self) -> Self {
        for v in self.values_mut().iter_mut() {
            *v = 1.0 / (1.0 + (-*v).exp());
        }
        self
    }

    /// Element-wise sum; a 1-D operand is added to every row.
    #[allow(clippy::should_implement_trait)]
    pub fn add(self, other: Act) -> Self {
        let (mut a, b) = if self.shape == other.shape && self.channels_last != other.channels_last {
            (self.into_row_major(), other.into_row_major())
        } else {
            (self, other)
        };
        let row = b.data.len();
        assert!(
            a.shape == b.shape || (b.shape.len() == 1 && a.shape.last() == Some(&row)),
            "add: {:?} and {:?}",
            a.shape,
            b.shape
        );
        let bv = Arc::clone(&b.data);
        for chunk in a.values_mut().chunks_mut(row) {
            for (x, y) in chunk.iter_mut().zip(bv.iter()) {
                *x += y;
            }
        }
        a
    }

    /// burn's `pad` of a map's channels, height and width with a constant.
    pub fn pad(self, pads: [(usize, usize); 4], mode: PadMode) -> Self {
        let PadMode::Constant(value) = mode else {
            panic!("pad: only constant padding is used");
        };
        assert!(pads[0] == (0, 0), "pad: not the batch");
        let x = self.into_channels_last();
        let (c, h, w) = x.chw();
        let ((front, back), (top, bottom), (left, right)) = (pads[1], pads[2], pads[3]);
        let (oc, oh, ow) = (c + front + back, h + top + bottom, w + left + right);
        let mut out = vec![value; oh * ow * oc];
        for y in 0..h {
            for xx in 0..w {
                let dst = ((y + top) * ow + left + xx) * oc + front;
                out[dst..dst + c].copy_from_slice(&x.data[(y * w + xx) * c..(y * w + xx + 1) * c]);
            }
        }
        Act::map(oc, oh, ow, out)
    }

    /// burn's `mean_dim` over a map's height (2) or width (3), keeping the axis.
    pub fn mean_dim(self, axis: usize) -> Self {
        let x = self.into_channels_last();
        let (c, h, w) = x.chw();
        let (oh, ow) = if axis == 2 { (1, w) } else { (h, 1) };
        assert!(axis == 2 || axis == 3, "mean_dim over a map's H or W");
        let mut out = vec![0.0; oh * ow * c];
        for y in 0..h {
            for xx in 0..w {
                let o = if axis == 2 { xx } else { y } * c;
                for ch in 0..c {
                    out[o + ch] += x.data[(y * w + xx) * c + ch];
                }
            }
        }
        let n = if axis == 2 { h } else { w } as f32;
        out.iter_mut().for_each(|v| *v /= n);
        Act::map(c, oh, ow, out)
    }

    /// The transpose of a matrix.
    pub fn transpose(self) -> Self {
        self.permute([1, 0])
    }

    /// The product of two matrices.
    pub fn matmul(self, other: Act) -> Self {
        let (a, b) = (self.into_row_major(), other.into_row_major());
        let ([m, k], [k2, n]) = (a.dims::<2>(), b.dims::<2>());
        assert_eq!(k, k2, "matmul");
        let mut out = vec![0.0; m * n];
        gemm_into(&mut out, &a.data, &b.data, m, k, n);
        Act {
            shape: vec![m, n],
            channels_last: false,
            data: Arc::new(out),
        }
    }

    /// burn's `Tensor::cat` of row-major tensors.
    pub fn cat(parts: Vec<Act>, axis: usize) -> Self {
        let parts: Vec<Act> = parts.into_iter().map(Act::into_row_major).collect();
        let first = &parts[0].shape;
        let outer: usize = first[..axis].iter().product();
        let mut shape = first.clone();
        shape[axis] = parts.iter().map(|p| p.shape[axis]).sum();
        let mut out = Vec::with_capacity(shape.iter().product());
        for o in 0..outer {
            for p in &parts {
                let inner = p.data.len() / outer;
                out.extend_from_slice(&p.data[o * inner..(o + 1) * inner]);
            }
        }
        Act {
            shape,
            channels_last: false,
            data: Arc::new(out),
        }
    }

    /// ONNX `DepthToSpace` in its default (DCR) order: channel `(i · b + j) · C' + c` of a pixel moves to
    /// channel `c` of sub-pixel `(i, j)`.
    pub fn depth_to_space(self, block: usize) -> Self {
        let x = self.into_channels_last();
        let (c, h, w) = x.chw();
        let co = c / (block * block);
        let (oh, ow) = (h * block, w * block);
        let mut out = vec![0.0; oh * ow * co];
        for y in 0..h {
            for xx in 0..w {
                let src = &x.data[(y * w + xx) * c..(y * w + xx + 1) * c];
                for i in 0..block {
                    for j in 0..block {
                        let dst = ((y * block + i) * ow + xx * block + j) * co;
                        let from = (i * block + j) * co;
                        out[dst..dst + co].copy_from_slice(&src[from..from + co]);
                    }
                }
            }
        }
        Act::map(co, oh, ow, out)
    }
}

impl std::ops::Add for Act {
    type Output = Act;
    fn add(self, other: Act) -> Act {
        Act::add(self, other)
    }
}

fn row_major_strides(shape: &[usize]) -> Vec<usize> {
    let mut strides = vec![1; shape.len()];
    for d in (0..shape.len().saturating_sub(1)).rev() {
        strides[d] = strides[d + 1] * shape[d + 1];
    }
    strides
}

/// The values of a burn tensor.
fn tensor_values<const D: usize>(t: Tensor<D>, what: &str) -> Result<Vec<f32>> {
    t.into_data()
        .convert::<f32>()
        .try_into_vec::<f32>()
        .map_err(|e| Error::Weights {
            network: "vision",
            message: format!("{what}: {e:?}"),
        })
}

fn unsupported(what: String) -> Error {
    Error::Weights {
        network: "vision",
        message: format!("unsupported layer: {what}"),
    }
}

/// A constant of the graph (a fully connected layer's matrix or bias).
pub(crate) fn constant<const D: usize>(p: &Param<Tensor<D>>) -> Result<Act> {
    let t = p.val();
    let shape = t.dims().to_vec();
    Ok(Act {
        shape,
        channels_last: false,
        data: Arc::new(tensor_values(t, "constant")?),
    })
}

/// The constant's value (burn's `Param::val`).
impl Act {
    pub fn val(&self) -> Act {
        self.clone()
    }
}

#[derive(Debug)]
enum ConvKind {
    /// One weight per tap and channel, `[kh][kw][C]`.
    Depthwise,
    /// `[kh][kw][Cin] × Cout`, row-major: the matrix an image patch row multiplies.
    Dense,
}

/// A 2-D convolution with bias, depthwise or dense.
#[derive(Debug)]
pub(crate) struct Conv {
    kind: ConvKind,
    kernel: [usize; 2],
    stride: [usize; 2],
    /// top, left, bottom, right
    padding: [usize; 4],
    cin: usize,
    cout: usize,
    weight: Vec<f32>,
    bias: Vec<f32>,
}

impl Conv {
    pub fn from_burn(conv: &Conv2d) -> Result<Self> {
        let [cout, cin_per_group, kh, kw] = conv.weight.val().dims();
        let cin = cin_per_group * conv.groups;
        if conv.dilation != [1, 1] {
            return Err(unsupported(format!("dilation {:?}", conv.dilation)));
        }
        let padding = match conv.padding {
            PaddingConfig2d::Valid => [0; 4],
            PaddingConfig2d::Explicit(t, l, b, r) => [t, l, b, r],
            PaddingConfig2d::Same => return Err(unsupported("same padding".into())),
        };
        let w = tensor_values(conv.weight.val(), "convolution weight")?;
        let bias = match &conv.bias {
            Some(b) => tensor_values(b.val(), "convolution bias")?,
            None => vec![0.0; cout],
        };
        let (kind, weight) = if conv.groups == 1 {
            let mut m = vec![0.0; kh * kw * cin * cout];
            for o in 0..cout {
                for i in 0..cin {
                    for y in 0..kh {
                        for x in 0..kw {
                            m[((y * kw + x) * cin + i) * cout + o] =
                                w[((o * cin + i) * kh + y) * kw + x];
                        }
                    }
                }
            }
            (ConvKind::Dense, m)
        } else if conv.groups == cin && cin == cout {
            let mut m = vec![0.0; kh * kw * cout];
            for o in 0..cout {
                for y in 0..kh {
                    for x in 0..kw {
                        m[(y * kw + x) * cout + o] = w[(o * kh + y) * kw + x];
                    }
                }
            }
            (ConvKind::Depthwise, m)
        } else {
            return Err(unsupported(format!(
                "{} groups of {cin} channels",
                conv.groups
            )));
        };
        Ok(Conv {
            kind,
            kernel: [kh, kw],
            stride: conv.stride,
            padding,
            cin,
            cout,
            weight,
            bias,
        })
    }

    pub fn forward(&self, x: Act) -> Act {
        let x = x.into_channels_last();
        let (c, h, w) = x.chw();
        assert_eq!(c, self.cin, "convolution input channels");
        let [kh, kw] = self.kernel;
        let [sy, sx] = self.stride;
        let [pt, pl, pb, pr] = self.padding;
        let oh = (h + pt + pb - kh) / sy + 1;
        let ow = (w + pl + pr - kw) / sx + 1;
        let mut out = Vec::with_capacity(oh * ow * self.cout);
        for _ in 0..oh * ow {
            out.extend_from_slice(&self.bias);
        }
        let geometry = Geometry {
            h,
            w,
            oh,
            ow,
            kernel: self.kernel,
            stride: self.stride,
            top: pt,
            left: pl,
        };
        match self.kind {
            ConvKind::Depthwise => depthwise(&mut out, &x.data, &self.weight, c, &geometry),
            ConvKind::Dense
                if kh == 1 && kw == 1 && sy == 1 && sx == 1 && pt + pl + pb + pr == 0 =>
            {
                gemm_into(&mut out, &x.data, &self.weight, oh * ow, c, self.cout)
            }
            ConvKind::Dense => {
                let patches = im2col(&x.data, c, &geometry);
                gemm_into(
                    &mut out,
                    &patches,
                    &self.weight,
                    oh * ow,
                    kh * kw * c,
                    self.cout,
                )
            }
        }
        Act::map(self.cout, oh, ow, out)
    }
}

/// Where a convolution's or pooling's window falls.
struct Geometry {
    h: usize,
    w: usize,
    oh: usize,
    ow: usize,
    kernel: [usize; 2],
    stride: [usize; 2],
    top: usize,
    left: usize,
}

impl Geometry {
    /// The input pixel under tap `(ky, kx)` of output pixel `(oy, ox)`, if inside the image.
    #[inline(always)]
    fn tap(&self, oy: usize, ox: usize, ky: usize, kx: usize) -> Option<usize> {
        let y = (oy * self.stride[0] + ky).checked_sub(self.top)?;
        let x = (ox * self.stride[1] + kx).checked_sub(self.left)?;
        (y < self.h && x < self.w).then_some(y * self.w + x)
    }
}

/// Rows of image patches, `(ky, kx, c)` per row, zero outside the image.
fn im2col(x: &[f32], c: usize, g: &Geometry) -> Vec<f32> {
    let [kh, kw] = g.kernel;
    let row = kh * kw * c;
    let mut out = vec![0.0; g.oh * g.ow * row];
    for oy in 0..g.oh {
        for ox in 0..g.ow {
            let base = (oy * g.ow + ox) * row;
            for ky in 0..kh {
                for kx in 0..kw {
                    if let Some(p) = g.tap(oy, ox, ky, kx) {
                        let dst = base + (ky * kw + kx) * c;
                        out[dst..dst + c].copy_from_slice(&x[p * c..(p + 1) * c]);
                    }
                }
            }
        }
    }
    out
}

/// `out += a · b` for row-major `a` (m × k), `b` (k × n) and `out` (m × n); rows split over threads.
fn gemm_into(out: &mut [f32], a: &[f32], b: &[f32], m: usize, k: usize, n: usize) {
    use rayon::prelude::*;
    assert!(out.len() == m * n && a.len() == m * k && b.len() == k * n);
    let threads = rayon::current_num_threads();
    // Below this much work a split costs more than it saves.
    let rows = if threads > 1 && m * k * n > 1 << 18 {
        m.div_ceil(threads)
    } else {
        m
    };
    out.par_chunks_mut(rows * n)
        .zip(a.par_chunks(rows * k))
        .for_each(|(out, a)| {
            let m = out.len() / n;
            // SAFETY: the pointers and strides describe the three slices exactly (checked above per chunk).
            unsafe {
                gemm::gemm(
                    m,
                    n,
                    k,
                    out.as_mut_ptr(),
                    1,
                    n as isize,
                    true,
                    a.as_ptr(),
                    1,
                    k as isize,
                    b.as_ptr(),
                    1,
                    n as isize,
                    1.0,
                    1.0,
                    false,
                    false,
                    false,
                    gemm::Parallelism::None,
                )
            }
        });
}

/// A depthwise convolution accumulated onto `out` (bias already there), output rows split over threads.
fn depthwise(out: &mut [f32], x: &[f32], weight: &[f32], c: usize, g: &Geometry) {
    use rayon::prelude::*;
    let row = g.ow * c;
    let threads = rayon::current_num_threads();
    let rows = if threads > 1 && g.oh * row > 1 << 14 {
        g.oh.div_ceil(threads)
    } else {
        g.oh
    };
    out.par_chunks_mut(rows * row)
        .enumerate()
        .for_each(|(chunk, out)| {
            let first = chunk * rows;
            depthwise_rows(out, first, x, weight, c, g)
        });
}

fn depthwise_rows(
    out: &mut [f32],
    first: usize,
    x: &[f32],
    weight: &[f32],
    c: usize,
    g: &Geometry,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU has the feature the function is compiled for.
            return unsafe { depthwise_avx512(out, first, x, weight, c, g) };
        }
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            // SAFETY: as above.
            return unsafe { depthwise_avx2(out, first, x, weight, c, g) };
        }
    }
    depthwise_generic::<false>(out, first, x, weight, c, g)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn depthwise_avx512(
    out: &mut [f32],
    first: usize,
    x: &[f32],
    w: &[f32],
    c: usize,
    g: &Geometry,
) {
    depthwise_generic::<true>(out, first, x, w, c, g)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn depthwise_avx2(
    out: &mut [f32],
    first: usize,
    x: &[f32],
    w: &[f32],
    c: usize,
    g: &Geometry,
) {
    depthwise_generic::<true>(out, first, x, w, c, g)
}

/// The taps of one output pixel that fall inside the image: `(ky, kx)` ranges and the input pixel of tap (0, 0)
/// (which may lie outside; only in-range taps are read).
struct Taps {
    ky: std::ops::Range<usize>,
    kx: std::ops::Range<usize>,
    /// Input row and column of tap (0, 0), shifted by the padding so that they stay unsigned.
    y0: usize,
    x0: usize,
}

/// The plain loop, in channel blocks that the compiler keeps in vector registers for whichever instruction set
/// calls it (`FMA`: fused multiply-adds, only where the hardware has them).
#[inline(always)]
fn depthwise_generic<const FMA: bool>(
    out: &mut [f32],
    first: usize,
    x: &[f32],
    weight: &[f32],
    c: usize,
    g: &Geometry,
) {
    let [kh, kw] = g.kernel;
    for (r, out_row) in out.chunks_mut(g.ow * c).enumerate() {
        let y0 = (first + r) * g.stride[0];
        let ky = g.top.saturating_sub(y0)..kh.min((g.h + g.top).saturating_sub(y0));
        for ox in 0..g.ow {
            let x0 = ox * g.stride[1];
            let taps = Taps {
                ky: ky.clone(),
                kx: g.left.saturating_sub(x0)..kw.min((g.w + g.left).saturating_sub(x0)),
                y0,
                x0,
            };
            let acc = &mut out_row[ox * c..(ox + 1) * c];
            let mut ch = 0;
            while ch + 16 <= c {
                depthwise_block::<16, FMA>(acc, ch, x, weight, c, g, &taps);
                ch += 16;
            }
            while ch + 8 <= c {
                depthwise_block::<8, FMA>(acc, ch, x, weight, c, g, &taps);
                ch += 8;
            }
            while ch < c {
                depthwise_block::<1, FMA>(acc, ch, x, weight, c, g, &taps);
                ch += 1;
            }
        }
    }
}

/// `L` channels from `ch` of one output pixel: the accumulator stays in registers over all taps.
#[inline(always)]
fn depthwise_block<const L: usize, const FMA: bool>(
    acc: &mut [f32],
    ch: usize,
    x: &[f32],
    weight: &[f32],
    c: usize,
    g: &Geometry,
    taps: &Taps,
) {
    let kw = g.kernel[1];
    assert!(x.len() == g.h * g.w * c && weight.len() == g.kernel[0] * kw * c && ch + L <= c);
    let mut a: [f32; L] = acc[ch..ch + L].try_into().expect("block");
    for ky in taps.ky.clone() {
        let iy = taps.y0 + ky - g.top;
        for kx in taps.kx.clone() {
            let ix = taps.x0 + kx - g.left;
            debug_assert!(iy < g.h && ix < g.w);
            let (s, t) = ((iy * g.w + ix) * c + ch, (ky * kw + kx) * c + ch);
            for (i, a) in a.iter_mut().enumerate() {
                // SAFETY: the tap ranges keep `iy < h`, `ix < w` and `ky < kh`, `kx < kw` (Taps), and
                // `ch + L <= c`, so both indices are inside the slices whose lengths are asserted above.
                let (s, t) = unsafe { (*x.get_unchecked(s + i), *weight.get_unchecked(t + i)) };
                *a = if FMA { s.mul_add(t, *a) } else { *a + s * t };
            }
        }
    }
    acc[ch..ch + L].copy_from_slice(&a);
}

/// PReLU with one slope per channel.
#[derive(Debug)]
pub(crate) struct Prelu {
    alpha: Vec<f32>,
}

impl Prelu {
    pub fn from_burn(p: &PRelu) -> Result<Self> {
        Ok(Prelu {
            alpha: tensor_values(p.alpha.val(), "PReLU slope")?,
        })
    }

    pub fn forward(&self, x: Act) -> Act {
        let mut x = x.into_channels_last();
        let (c, _, _) = x.chw();
        let alpha = if self.alpha.len() == 1 {
            vec![self.alpha[0]; c]
        } else {
            self.alpha.clone()
        };
        assert_eq!(alpha.len(), c, "PReLU channels");
        for px in x.values_mut().chunks_mut(c) {
            for (v, a) in px.iter_mut().zip(&alpha) {
                *v = if *v >= 0.0 { *v } else { *v * a };
            }
        }
        x
    }
}

/// Max pooling without padding.
#[derive(Debug)]
pub(crate) struct MaxPool {
    kernel: [usize; 2],
    stride: [usize; 2],
}

impl MaxPool {
    pub fn from_burn(p: &MaxPool2d) -> Result<Self> {
        if !matches!(p.padding, PaddingConfig2d::Valid) || p.ceil_mode || p.dilation != [1, 1] {
            return Err(unsupported("padded, dilated or ceil-mode pooling".into()));
        }
        Ok(MaxPool {
            kernel: p.kernel_size,
            stride: p.stride,
        })
    }

    pub fn forward(&self, x: Act) -> Act {
        let x = x.into_channels_last();
        let (c, h, w) = x.chw();
        let [kh, kw] = self.kernel;
        let g = Geometry {
            h,
            w,
            oh: (h - kh) / self.stride[0] + 1,
            ow: (w - kw) / self.stride[1] + 1,
            kernel: self.kernel,
            stride: self.stride,
            top: 0,
            left: 0,
        };
        let mut out = vec![f32::NEG_INFINITY; g.oh * g.ow * c];
        for oy in 0..g.oh {
            for ox in 0..g.ow {
                let acc = &mut out[(oy * g.ow + ox) * c..(oy * g.ow + ox + 1) * c];
                for ky in 0..kh {
                    for kx in 0..kw {
                        let p = g.tap(oy, ox, ky, kx).expect("inside");
                        for (a, v) in acc.iter_mut().zip(&x.data[p * c..(p + 1) * c]) {
                            *a = a.max(*v);
                        }
                    }
                }
            }
        }
        Act::map(c, g.oh, g.ow, out)
    }
}

/// Bilinear resizing to a fixed size, half-pixel centres (`align_corners = false`).
#[derive(Debug)]
pub(crate) struct Resize {
    size: [usize; 2],
}

impl Resize {
    pub fn from_burn(r: &Interpolate2d) -> Result<Self> {
        match (r.output_size, &r.mode, r.align_corners) {
            (Some(size), InterpolateMode::Linear, false) => Ok(Resize { size }),
            _ => Err(unsupported(format!("resize {:?}", r.mode))),
        }
    }

    pub fn forward(&self, x: Act) -> Act {
        let x = x.into_channels_last();
        let (c, h, w) = x.chw();
        let [oh, ow] = self.size;
        // Source index pairs and weights along one axis, as burn (and PyTorch) compute them.
        let axis = |n_in: usize, n_out: usize| -> Vec<(usize, usize, f32)> {
            let ratio = n_in as f64 / n_out as f64;
            (0..n_out)
                .map(|o| {
                    let s = (o as f64 + 0.5) * ratio - 0.5;
                    let lo = s.floor().max(0.0) as usize;
                    let hi = (lo + 1).min(n_in - 1);
                    (lo, hi, (s - lo as f64).max(0.0) as f32)
                })
                .collect()
        };
        let (ys, xs) = (axis(h, oh), axis(w, ow));
        let mut out = vec![0.0; oh * ow * c];
        let px = |y: usize, xx: usize| &x.data[(y * w + xx) * c..(y * w + xx + 1) * c];
        for (oy, &(y0, y1, fy)) in ys.iter().enumerate() {
            for (ox, &(x0, x1, fx)) in xs.iter().enumerate() {
                let dst = &mut out[(oy * ow + ox) * c..(oy * ow + ox + 1) * c];
                let (a, b, cc, d) = (px(y0, x0), px(y0, x1), px(y1, x0), px(y1, x1));
                for ch in 0..c {
                    let top = a[ch] + (b[ch] - a[ch]) * fx;
                    let bottom = cc[ch] + (d[ch] - cc[ch]) * fx;
                    dst[ch] = top + (bottom - top) * fy;
                }
            }
        }
        Act::map(c, oh, ow, out)
    }
}

#[cfg(test)]
mod tests {
    //! Each layer against burn's own on random data (burn's modules compute what the ONNX graph says).
    use super::*;
    use burn::nn::conv::Conv2dConfig;
    use burn::nn::interpolate::Interpolate2dConfig;
    use burn::nn::pool::MaxPool2dConfig;
    use burn::nn::PReluConfig;
    use burn::tensor::{Device, Distribution, TensorData};

    fn device() -> Device {
        Device::flex()
    }

    fn random(shape: [usize; 4]) -> Tensor<4> {
        Tensor::random(shape, Distribution::Uniform(-1.0, 1.0), &device())
    }

    /// The same NCHW tensor as an activation (stored channels-last, as the layers keep it).
    fn act(t: &Tensor<4>) -> Act {
        let [_, c, h, w] = t.dims();
        let v = t.clone().into_data().try_to_vec::<f32>().unwrap();
        Act {
            shape: vec![1, c, h, w],
            channels_last: false,
            data: Arc::new(v),
        }
        .into_channels_last()
    }

    fn assert_close(ours: Act, theirs: Tensor<4>, what: &str) {
        assert_eq!(ours.shape, theirs.dims().to_vec(), "{what}: shape");
        let (a, b) = (
            ours.into_vec(),
            theirs.into_data().try_to_vec::<f32>().unwrap(),
        );
        let d = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f32::max);
        assert!(d < 1e-4, "{what}: differs by {d}");
    }

    #[test]
    fn convolutions_match_burn() {
        let cases = [
            // (in, out, kernel, stride, padding, groups)
            (8, 16, 1, 1, PaddingConfig2d::Valid, 1),
            (3, 24, 3, 2, PaddingConfig2d::Explicit(0, 0, 1, 1), 1),
            (20, 20, 3, 1, PaddingConfig2d::Explicit(1, 1, 1, 1), 20),
            (27, 27, 5, 2, PaddingConfig2d::Explicit(1, 1, 2, 2), 27),
            (24, 24, 3, 2, PaddingConfig2d::Valid, 24),
            (6, 10, 3, 1, PaddingConfig2d::Explicit(2, 2, 2, 2), 1),
        ];
        for (cin, cout, k, s, padding, groups) in cases {
            let conv = Conv2dConfig::new([cin, cout], [k, k])
                .with_stride([s, s])
                .with_padding(padding.clone())
                .with_groups(groups)
                .init(&device());
            let x = random([1, cin, 11, 9]);
            let what = format!("{cin}→{cout}, {k}×{k}/{s}, {padding:?}, {groups} groups");
            assert_close(
                Conv::from_burn(&conv).unwrap().forward(act(&x)),
                conv.forward(x),
                &what,
            );
        }
    }

    #[test]
    fn pooling_resizing_prelu_and_pads_match_burn() {
        let x = random([1, 5, 8, 6]);
        let pool = MaxPool2dConfig::new([2, 2]).with_strides([2, 2]).init();
        assert_close(
            MaxPool::from_burn(&pool).unwrap().forward(act(&x)),
            pool.forward(x.clone()),
            "pool",
        );
        for size in [[16, 12], [11, 7]] {
            let resize = Interpolate2dConfig::new()
                .with_output_size(Some(size))
                .with_mode(InterpolateMode::Linear)
                .with_align_corners(false)
                .init();
            let ours = Resize::from_burn(&resize).unwrap().forward(act(&x));
            assert_close(ours, resize.forward(x.clone()), "resize");
        }
        let prelu = PReluConfig::new().with_num_parameters(5).init(&device());
        let alpha =
            Tensor::<1>::from_data(TensorData::from([0.1f32, -0.2, 0.3, 0.5, 2.0]), &device());
        let prelu = burn::nn::PRelu {
            alpha: Param::from_tensor(alpha),
            ..prelu
        };
        assert_close(
            Prelu::from_burn(&prelu).unwrap().forward(act(&x)),
            prelu.forward(x.clone()),
            "prelu",
        );
        let pads = [(0, 0), (0, 3), (1, 2), (2, 0)];
        let theirs = x.clone().pad(pads, PadMode::Constant(0.0));
        assert_close(act(&x).pad(pads, PadMode::Constant(0.0)), theirs, "pad");
    }

    #[test]
    fn depth_to_space_and_layout_changes_match_burn() {
        let x = random([1, 12, 3, 4]);
        let [b, c, h, w] = x.dims();
        let dcr = x
            .clone()
            .reshape([b, 4, c / 4, h, w])
            .swap_dims(1, 2)
            .reshape([b, c, h, w]);
        let theirs = burn::nn::PixelShuffleConfig::new(2).init().forward(dcr);
        assert_close(act(&x).depth_to_space(2), theirs, "depth to space");
        // NCHW → NHWC → [1, H·W·C] as the heads reshape their outputs.
        let flat = x.clone().permute([0, 2, 3, 1]).reshape([1, 144]);
        let ours = act(&x).permute([0, 2, 3, 1]).reshape([1, 144]).into_vec();
        assert_eq!(ours, flat.into_data().try_to_vec::<f32>().unwrap());
        let means = x.clone().mean_dim(2).mean_dim(3);
        assert_close(act(&x).mean_dim(2).mean_dim(3), means, "mean");
    }
}
