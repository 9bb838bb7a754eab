// Generated from ONNX "pose_landmark_full.onnx" by burn-onnx
extern crate alloc;
use burn::nn::conv::Conv2d;
use burn::nn::conv::Conv2dConfig;
use burn::nn::pool::MaxPool2d;
use burn::nn::pool::MaxPool2dConfig;
use burn::nn::PaddingConfig2d;
use burn::prelude::*;

#[derive(Module, Debug)]
pub struct Submodule1 {
    conv2d1: Conv2d,
    conv2d2: Conv2d,
    conv2d3: Conv2d,
    conv2d4: Conv2d,
    conv2d5: Conv2d,
    conv2d6: Conv2d,
    conv2d7: Conv2d,
    conv2d8: Conv2d,
    conv2d9: Conv2d,
    conv2d10: Conv2d,
    conv2d11: Conv2d,
    conv2d12: Conv2d,
    conv2d13: Conv2d,
    conv2d14: Conv2d,
    conv2d15: Conv2d,
    conv2d16: Conv2d,
    conv2d17: Conv2d,
    conv2d18: Conv2d,
    conv2d19: Conv2d,
    conv2d20: Conv2d,
    conv2d21: Conv2d,
    conv2d22: Conv2d,
    conv2d23: Conv2d,
    conv2d24: Conv2d,
    conv2d25: Conv2d,
    conv2d26: Conv2d,
    conv2d27: Conv2d,
    conv2d28: Conv2d,
    conv2d29: Conv2d,
    conv2d30: Conv2d,
    conv2d31: Conv2d,
    conv2d32: Conv2d,
    conv2d33: Conv2d,
    conv2d34: Conv2d,
    conv2d35: Conv2d,
    conv2d36: Conv2d,
    conv2d37: Conv2d,
    conv2d38: Conv2d,
    conv2d39: Conv2d,
    conv2d40: Conv2d,
    conv2d41: Conv2d,
    conv2d42: Conv2d,
    conv2d43: Conv2d,
    conv2d44: Conv2d,
    conv2d45: Conv2d,
    conv2d46: Conv2d,
    conv2d47: Conv2d,
    conv2d48: Conv2d,
    conv2d49: Conv2d,
    conv2d50: Conv2d,
    conv2d51: Conv2d,
    conv2d52: Conv2d,
    conv2d53: Conv2d,
    conv2d54: Conv2d,
    conv2d55: Conv2d,
    conv2d56: Conv2d,
    conv2d57: Conv2d,
    resize1: burn::nn::interpolate::Interpolate2d,
    resize2: burn::nn::interpolate::Interpolate2d,
    resize3: burn::nn::interpolate::Interpolate2d,
    #[module(skip)]
    device: Device,
}
impl Submodule1 {
    #[allow(unused_variables)]
    pub fn new(device: &Device) -> Self {
        let conv2d1 = Conv2dConfig::new([3, 24], [3, 3])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d2 = Conv2dConfig::new([24, 24], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(24)
            .with_bias(true)
            .init(device);
        let conv2d3 = Conv2dConfig::new([24, 16], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d4 = Conv2dConfig::new([16, 64], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d5 = Conv2dConfig::new([16, 16], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(16)
            .with_bias(true)
            .init(device);
        let conv2d6 = Conv2dConfig::new([16, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d7 = Conv2dConfig::new([64, 64], [3, 3])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(64)
            .with_bias(true)
            .init(device);
        let conv2d8 = Conv2dConfig::new([64, 24], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d9 = Conv2dConfig::new([24, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d10 = Conv2dConfig::new([144, 144], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(144)
            .with_bias(true)
            .init(device);
        let conv2d11 = Conv2dConfig::new([144, 24], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d12 = Conv2dConfig::new([24, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d13 = Conv2dConfig::new([24, 24], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(24)
            .with_bias(true)
            .init(device);
        let conv2d14 = Conv2dConfig::new([24, 48], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d15 = Conv2dConfig::new([144, 144], [5, 5])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(144)
            .with_bias(true)
            .init(device);
        let conv2d16 = Conv2dConfig::new([144, 32], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d17 = Conv2dConfig::new([32, 192], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d18 = Conv2dConfig::new([192, 192], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(192)
            .with_bias(true)
            .init(device);
        let conv2d19 = Conv2dConfig::new([192, 32], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d20 = Conv2dConfig::new([32, 192], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d21 = Conv2dConfig::new([32, 32], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(32)
            .with_bias(true)
            .init(device);
        let conv2d22 = Conv2dConfig::new([32, 48], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d23 = Conv2dConfig::new([192, 192], [3, 3])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(192)
            .with_bias(true)
            .init(device);
        let conv2d24 = Conv2dConfig::new([192, 64], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d25 = Conv2dConfig::new([64, 384], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d26 = Conv2dConfig::new([384, 384], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(384)
            .with_bias(true)
            .init(device);
        let conv2d27 = Conv2dConfig::new([384, 64], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d28 = Conv2dConfig::new([64, 384], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d29 = Conv2dConfig::new([384, 384], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(384)
            .with_bias(true)
            .init(device);
        let conv2d30 = Conv2dConfig::new([384, 64], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d31 = Conv2dConfig::new([64, 384], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d32 = Conv2dConfig::new([384, 384], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(384)
            .with_bias(true)
            .init(device);
        let conv2d33 = Conv2dConfig::new([384, 88], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d34 = Conv2dConfig::new([88, 528], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d35 = Conv2dConfig::new([528, 528], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(528)
            .with_bias(true)
            .init(device);
        let conv2d36 = Conv2dConfig::new([528, 88], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d37 = Conv2dConfig::new([88, 528], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d38 = Conv2dConfig::new([528, 528], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(528)
            .with_bias(true)
            .init(device);
        let conv2d39 = Conv2dConfig::new([528, 88], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d40 = Conv2dConfig::new([88, 528], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d41 = Conv2dConfig::new([88, 88], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(88)
            .with_bias(true)
            .init(device);
        let conv2d42 = Conv2dConfig::new([88, 48], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d43 = Conv2dConfig::new([528, 528], [5, 5])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(528)
            .with_bias(true)
            .init(device);
        let conv2d44 = Conv2dConfig::new([528, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d45 = Conv2dConfig::new([144, 864], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d46 = Conv2dConfig::new([864, 864], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d47 = Conv2dConfig::new([864, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d48 = Conv2dConfig::new([144, 864], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d49 = Conv2dConfig::new([864, 864], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d50 = Conv2dConfig::new([864, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d51 = Conv2dConfig::new([144, 864], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d52 = Conv2dConfig::new([864, 864], [5, 5])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(2, 2, 2, 2))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d53 = Conv2dConfig::new([864, 144], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d54 = Conv2dConfig::new([144, 864], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d55 = Conv2dConfig::new([864, 864], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d56 = Conv2dConfig::new([864, 864], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d57 = Conv2dConfig::new([864, 48], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let resize1 = burn::nn::interpolate::Interpolate2dConfig::new()
            .with_output_size(Some([16, 16]))
            .with_scale_factor(None)
            .with_mode(burn::nn::interpolate::InterpolateMode::Linear)
            .with_align_corners(false)
            .init();
        let resize2 = burn::nn::interpolate::Interpolate2dConfig::new()
            .with_output_size(Some([32, 32]))
            .with_scale_factor(None)
            .with_mode(burn::nn::interpolate::InterpolateMode::Linear)
            .with_align_corners(false)
            .init();
        let resize3 = burn::nn::interpolate::Interpolate2dConfig::new()
            .with_output_size(Some([64, 64]))
            .with_scale_factor(None)
            .with_mode(burn::nn::interpolate::InterpolateMode::Linear)
            .with_align_corners(false)
            .init();
        Self {
            conv2d1,
            conv2d2,
            conv2d3,
            conv2d4,
            conv2d5,
            conv2d6,
            conv2d7,
            conv2d8,
            conv2d9,
            conv2d10,
            conv2d11,
            conv2d12,
            conv2d13,
            conv2d14,
            conv2d15,
            conv2d16,
            conv2d17,
            conv2d18,
            conv2d19,
            conv2d20,
            conv2d21,
            conv2d22,
            conv2d23,
            conv2d24,
            conv2d25,
            conv2d26,
            conv2d27,
            conv2d28,
            conv2d29,
            conv2d30,
            conv2d31,
            conv2d32,
            conv2d33,
            conv2d34,
            conv2d35,
            conv2d36,
            conv2d37,
            conv2d38,
            conv2d39,
            conv2d40,
            conv2d41,
            conv2d42,
            conv2d43,
            conv2d44,
            conv2d45,
            conv2d46,
            conv2d47,
            conv2d48,
            conv2d49,
            conv2d50,
            conv2d51,
            conv2d52,
            conv2d53,
            conv2d54,
            conv2d55,
            conv2d56,
            conv2d57,
            resize1,
            resize2,
            resize3,
            device: device.clone(),
        }
    }
    #[allow(clippy::let_and_return, clippy::approx_constant)]
    pub fn forward(&self, input_1: Tensor<4>) -> (Tensor<4>, Tensor<4>, Tensor<4>) {
        let transpose1_out1 = input_1.permute([0, 3, 1, 2]);
        let pad1_out1 = transpose1_out1.pad(
            [
                (0usize, 0usize),
                (0usize, 0usize),
                (1usize, 1usize),
                (1usize, 1usize),
            ],
            burn::tensor::ops::PadMode::Constant(0f32),
        );
        let conv2d1_out1 = self.conv2d1.forward(pad1_out1);
        let clip1_out1 = conv2d1_out1.clamp(0f64, 6f64);
        let conv2d2_out1 = self.conv2d2.forward(clip1_out1);
        let clip2_out1 = conv2d2_out1.clamp(0f64, 6f64);
        let conv2d3_out1 = self.conv2d3.forward(clip2_out1);
        let conv2d4_out1 = self.conv2d4.forward(conv2d3_out1.clone());
        let clip3_out1 = conv2d4_out1.clamp(0f64, 6f64);
        let conv2d5_out1 = self.conv2d5.forward(conv2d3_out1);
        let clip4_out1 = conv2d5_out1.clamp(0f64, 6f64);
        let conv2d6_out1 = self.conv2d6.forward(clip4_out1);
        let clip5_out1 = conv2d6_out1.clamp(0f64, 6f64);
        let pad2_out1 = clip3_out1.pad(
            [
                (0usize, 0usize),
                (0usize, 0usize),
                (1usize, 1usize),
                (1usize, 1usize),
            ],
            burn::tensor::ops::PadMode::Constant(0f32),
        );
        let conv2d7_out1 = self.conv2d7.forward(pad2_out1);
        let clip6_out1 = conv2d7_out1.clamp(0f64, 6f64);
        let conv2d8_out1 = self.conv2d8.forward(clip6_out1);
        let conv2d9_out1 = self.conv2d9.forward(conv2d8_out1.clone());
        let clip7_out1 = conv2d9_out1.clamp(0f64, 6f64);
        let conv2d10_out1 = self.conv2d10.forward(clip7_out1);
        let clip8_out1 = conv2d10_out1.clamp(0f64, 6f64);
        let conv2d11_out1 = self.conv2d11.forward(clip8_out1);
        let add1_out1 = conv2d11_out1.add(conv2d8_out1);
        let conv2d12_out1 = self.conv2d12.forward(add1_out1.clone());
        let clip9_out1 = conv2d12_out1.clamp(0f64, 6f64);
        let conv2d13_out1 = self.conv2d13.forward(add1_out1);
        let clip10_out1 = conv2d13_out1.clamp(0f64, 6f64);
        let conv2d14_out1 = self.conv2d14.forward(clip10_out1);
        let clip11_out1 = conv2d14_out1.clamp(0f64, 6f64);
        let pad3_out1 = clip9_out1.pad(
            [
                (0usize, 0usize),
                (0usize, 0usize),
                (2usize, 2usize),
                (2usize, 2usize),
            ],
            burn::tensor::ops::PadMode::Constant(0f32),
        );
        let conv2d15_out1 = self.conv2d15.forward(pad3_out1);
        let clip12_out1 = conv2d15_out1.clamp(0f64, 6f64);
        let conv2d16_out1 = self.conv2d16.forward(clip12_out1);
        let conv2d17_out1 = self.conv2d17.forward(conv2d16_out1.clone());
        let clip13_out1 = conv2d17_out1.clamp(0f64, 6f64);
        let conv2d18_out1 = self.conv2d18.forward(clip13_out1);
        let clip14_out1 = conv2d18_out1.clamp(0f64, 6f64);
        let conv2d19_out1 = self.conv2d19.forward(clip14_out1);
        let add2_out1 = conv2d19_out1.add(conv2d16_out1);
        let conv2d20_out1 = self.conv2d20.forward(add2_out1.clone());
        let clip15_out1 = conv2d20_out1.clamp(0f64, 6f64);
        let conv2d21_out1 = self.conv2d21.forward(add2_out1);
        let clip16_out1 = conv2d21_out1.clamp(0f64, 6f64);
        let conv2d22_out1 = self.conv2d22.forward(clip16_out1);
        let clip17_out1 = conv2d22_out1.clamp(0f64, 6f64);
        let pad4_out1 = clip15_out1.pad(
            [
                (0usize, 0usize),
                (0usize, 0usize),
                (1usize, 1usize),
                (1usize, 1usize),
            ],
            burn::tensor::ops::PadMode::Constant(0f32),
        );
        let conv2d23_out1 = self.conv2d23.forward(pad4_out1);
        let clip18_out1 = conv2d23_out1.clamp(0f64, 6f64);
        let conv2d24_out1 = self.conv2d24.forward(clip18_out1);
        let conv2d25_out1 = self.conv2d25.forward(conv2d24_out1.clone());
        let clip19_out1 = conv2d25_out1.clamp(0f64, 6f64);
        let conv2d26_out1 = self.conv2d26.forward(clip19_out1);
        let clip20_out1 = conv2d26_out1.clamp(0f64, 6f64);
        let conv2d27_out1 = self.conv2d27.forward(clip20_out1);
        let add3_out1 = conv2d27_out1.add(conv2d24_out1);
        let conv2d28_out1 = self.conv2d28.forward(add3_out1.clone());
        let clip21_out1 = conv2d28_out1.clamp(0f64, 6f64);
        let conv2d29_out1 = self.conv2d29.forward(clip21_out1);
        let clip22_out1 = conv2d29_out1.clamp(0f64, 6f64);
        let conv2d30_out1 = self.conv2d30.forward(clip22_out1);
        let add4_out1 = conv2d30_out1.add(add3_out1);
        let conv2d31_out1 = self.conv2d31.forward(add4_out1);
        let clip23_out1 = conv2d31_out1.clamp(0f64, 6f64);
        let conv2d32_out1 = self.conv2d32.forward(clip23_out1);
        let clip24_out1 = conv2d32_out1.clamp(0f64, 6f64);
        let conv2d33_out1 = self.conv2d33.forward(clip24_out1);
        let conv2d34_out1 = self.conv2d34.forward(conv2d33_out1.clone());
        let clip25_out1 = conv2d34_out1.clamp(0f64, 6f64);
        let conv2d35_out1 = self.conv2d35.forward(clip25_out1);
        let clip26_out1 = conv2d35_out1.clamp(0f64, 6f64);
        let conv2d36_out1 = self.conv2d36.forward(clip26_out1);
        let add5_out1 = conv2d36_out1.add(conv2d33_out1);
        let conv2d37_out1 = self.conv2d37.forward(add5_out1.clone());
        let clip27_out1 = conv2d37_out1.clamp(0f64, 6f64);
        let conv2d38_out1 = self.conv2d38.forward(clip27_out1);
        let clip28_out1 = conv2d38_out1.clamp(0f64, 6f64);
        let conv2d39_out1 = self.conv2d39.forward(clip28_out1);
        let add6_out1 = conv2d39_out1.add(add5_out1);
        let conv2d40_out1 = self.conv2d40.forward(add6_out1.clone());
        let clip29_out1 = conv2d40_out1.clamp(0f64, 6f64);
        let conv2d41_out1 = self.conv2d41.forward(add6_out1);
        let clip30_out1 = conv2d41_out1.clamp(0f64, 6f64);
        let conv2d42_out1 = self.conv2d42.forward(clip30_out1);
        let clip31_out1 = conv2d42_out1.clamp(0f64, 6f64);
        let pad5_out1 = clip29_out1.pad(
            [
                (0usize, 0usize),
                (0usize, 0usize),
                (2usize, 2usize),
                (2usize, 2usize),
            ],
            burn::tensor::ops::PadMode::Constant(0f32),
        );
        let conv2d43_out1 = self.conv2d43.forward(pad5_out1);
        let clip32_out1 = conv2d43_out1.clamp(0f64, 6f64);
        let conv2d44_out1 = self.conv2d44.forward(clip32_out1);
        let conv2d45_out1 = self.conv2d45.forward(conv2d44_out1.clone());
        let clip33_out1 = conv2d45_out1.clamp(0f64, 6f64);
        let conv2d46_out1 = self.conv2d46.forward(clip33_out1);
        let clip34_out1 = conv2d46_out1.clamp(0f64, 6f64);
        let conv2d47_out1 = self.conv2d47.forward(clip34_out1);
        let add7_out1 = conv2d47_out1.add(conv2d44_out1);
        let conv2d48_out1 = self.conv2d48.forward(add7_out1.clone());
        let clip35_out1 = conv2d48_out1.clamp(0f64, 6f64);
        let conv2d49_out1 = self.conv2d49.forward(clip35_out1);
        let clip36_out1 = conv2d49_out1.clamp(0f64, 6f64);
        let conv2d50_out1 = self.conv2d50.forward(clip36_out1);
        let add8_out1 = conv2d50_out1.add(add7_out1);
        let conv2d51_out1 = self.conv2d51.forward(add8_out1.clone());
        let clip37_out1 = conv2d51_out1.clamp(0f64, 6f64);
        let conv2d52_out1 = self.conv2d52.forward(clip37_out1);
        let clip38_out1 = conv2d52_out1.clamp(0f64, 6f64);
        let conv2d53_out1 = self.conv2d53.forward(clip38_out1);
        let add9_out1 = conv2d53_out1.add(add8_out1);
        let conv2d54_out1 = self.conv2d54.forward(add9_out1);
        let clip39_out1 = conv2d54_out1.clamp(0f64, 6f64);
        let conv2d55_out1 = self.conv2d55.forward(clip39_out1);
        let clip40_out1 = conv2d55_out1.clamp(0f64, 6f64);
        let conv2d56_out1 = self.conv2d56.forward(clip40_out1.clone());
        let clip41_out1 = conv2d56_out1.clamp(0f64, 6f64);
        let conv2d57_out1 = self.conv2d57.forward(clip41_out1);
        let clip42_out1 = conv2d57_out1.clamp(0f64, 6f64);
        let resize1_out1 = self.resize1.forward(clip42_out1);
        let add10_out1 = resize1_out1.add(clip31_out1);
        let resize2_out1 = self.resize2.forward(add10_out1);
        let add11_out1 = resize2_out1.add(clip17_out1);
        let resize3_out1 = self.resize3.forward(add11_out1);
        let add12_out1 = resize3_out1.add(clip11_out1);
        (add12_out1, clip5_out1, clip40_out1)
    }
}
#[derive(Module, Debug)]
pub struct Submodule2 {
    conv2d58: Conv2d,
    conv2d59: Conv2d,
    resize4: burn::nn::interpolate::Interpolate2d,
    conv2d60: Conv2d,
    conv2d61: Conv2d,
    conv2d62: Conv2d,
    conv2d63: Conv2d,
    resize5: burn::nn::interpolate::Interpolate2d,
    conv2d64: Conv2d,
    conv2d65: Conv2d,
    conv2d66: Conv2d,
    conv2d67: Conv2d,
    conv2d68: Conv2d,
    conv2d69: Conv2d,
    conv2d70: Conv2d,
    conv2d71: Conv2d,
    conv2d72: Conv2d,
    conv2d73: Conv2d,
    maxpool2d1: MaxPool2d,
    conv2d74: Conv2d,
    conv2d75: Conv2d,
    conv2d76: Conv2d,
    conv2d77: Conv2d,
    conv2d78: Conv2d,
    conv2d79: Conv2d,
    conv2d80: Conv2d,
    conv2d81: Conv2d,
    conv2d82: Conv2d,
    conv2d83: Conv2d,
    maxpool2d2: MaxPool2d,
    conv2d84: Conv2d,
    conv2d85: Conv2d,
    conv2d86: Conv2d,
    conv2d87: Conv2d,
    conv2d88: Conv2d,
    conv2d89: Conv2d,
    conv2d90: Conv2d,
    conv2d91: Conv2d,
    conv2d92: Conv2d,
    conv2d93: Conv2d,
    conv2d94: Conv2d,
    conv2d95: Conv2d,
    conv2d96: Conv2d,
    #[module(skip)]
    device: Device,
}
impl Submodule2 {
    #[allow(unused_variables)]
    pub fn new(device: &Device) -> Self {
        let conv2d58 = Conv2dConfig::new([48, 48], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(48)
            .with_bias(true)
            .init(device);
        let conv2d59 = Conv2dConfig::new([48, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let resize4 = burn::nn::interpolate::Interpolate2dConfig::new()
            .with_output_size(Some([128, 128]))
            .with_scale_factor(None)
            .with_mode(burn::nn::interpolate::InterpolateMode::Linear)
            .with_align_corners(false)
            .init();
        let conv2d60 = Conv2dConfig::new([8, 8], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(8)
            .with_bias(true)
            .init(device);
        let conv2d61 = Conv2dConfig::new([8, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d62 = Conv2dConfig::new([8, 8], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(8)
            .with_bias(true)
            .init(device);
        let conv2d63 = Conv2dConfig::new([8, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let resize5 = burn::nn::interpolate::Interpolate2dConfig::new()
            .with_output_size(Some([256, 256]))
            .with_scale_factor(None)
            .with_mode(burn::nn::interpolate::InterpolateMode::Linear)
            .with_align_corners(false)
            .init();
        let conv2d64 = Conv2dConfig::new([8, 8], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(8)
            .with_bias(true)
            .init(device);
        let conv2d65 = Conv2dConfig::new([8, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d66 = Conv2dConfig::new([8, 8], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(8)
            .with_bias(true)
            .init(device);
        let conv2d67 = Conv2dConfig::new([8, 8], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d68 = Conv2dConfig::new([8, 1], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d69 = Conv2dConfig::new([48, 39], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d70 = Conv2dConfig::new([864, 864], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(864)
            .with_bias(true)
            .init(device);
        let conv2d71 = Conv2dConfig::new([864, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d72 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Explicit(0, 0, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d73 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let maxpool2d1 = MaxPool2dConfig::new([2, 2])
            .with_strides([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_ceil_mode(false)
            .init();
        let conv2d74 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d75 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d76 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d77 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d78 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d79 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d80 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d81 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d82 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([2, 2])
            .with_padding(PaddingConfig2d::Explicit(0, 0, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d83 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let maxpool2d2 = MaxPool2dConfig::new([2, 2])
            .with_strides([2, 2])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_ceil_mode(false)
            .init();
        let conv2d84 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d85 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d86 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d87 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d88 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d89 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d90 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d91 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d92 = Conv2dConfig::new([288, 288], [3, 3])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Explicit(1, 1, 1, 1))
            .with_dilation([1, 1])
            .with_groups(288)
            .with_bias(true)
            .init(device);
        let conv2d93 = Conv2dConfig::new([288, 288], [1, 1])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d94 = Conv2dConfig::new([288, 195], [2, 2])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d95 = Conv2dConfig::new([288, 117], [2, 2])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        let conv2d96 = Conv2dConfig::new([288, 1], [2, 2])
            .with_stride([1, 1])
            .with_padding(PaddingConfig2d::Valid)
            .with_dilation([1, 1])
            .with_groups(1)
            .with_bias(true)
            .init(device);
        Self {
            conv2d58,
            conv2d59,
            resize4,
            conv2d60,
            conv2d61,
            conv2d62,
            conv2d63,
            resize5,
            conv2d64,
            conv2d65,
            conv2d66,
            conv2d67,
            conv2d68,
            conv2d69,
            conv2d70,
            conv2d71,
            conv2d72,
            conv2d73,
            maxpool2d1,
            conv2d74,
            conv2d75,
            conv2d76,
            conv2d77,
            conv2d78,
            conv2d79,
            conv2d80,
            conv2d81,
            conv2d82,
            conv2d83,
            maxpool2d2,
            conv2d84,
            conv2d85,
            conv2d86,
            conv2d87,
            conv2d88,
            conv2d89,
            conv2d90,
            conv2d91,
            conv2d92,
            conv2d93,
            conv2d94,
            conv2d95,
            conv2d96,
            device: device.clone(),
        }
    }
    #[allow(clippy::let_and_return, clippy::approx_constant)]
    pub fn forward(
        &self,
        add12_out1: Tensor<4>,
        clip5_out1: Tensor<4>,
        clip40_out1: Tensor<4>,
    ) -> (Tensor<2>, Tensor<2>, Tensor<4>, Tensor<4>, Tensor<2>) {
        let conv2d58_out1 = self.conv2d58.forward(add12_out1.clone());
        let clip43_out1 = conv2d58_out1.clamp(0f64, 6f64);
        let conv2d59_out1 = self.conv2d59.forward(clip43_out1);
        let clip44_out1 = conv2d59_out1.clamp(0f64, 6f64);
        let resize4_out1 = self.resize4.forward(clip44_out1);
        let add13_out1 = resize4_out1.add(clip5_out1);
        let conv2d60_out1 = self.conv2d60.forward(add13_out1.clone());
        let clip45_out1 = conv2d60_out1.clamp(0f64, 6f64);
        let conv2d61_out1 = self.conv2d61.forward(clip45_out1);
        let add14_out1 = add13_out1.add(conv2d61_out1);
        let clip46_out1 = add14_out1.clamp(0f64, 6f64);
        let conv2d62_out1 = self.conv2d62.forward(clip46_out1.clone());
        let clip47_out1 = conv2d62_out1.clamp(0f64, 6f64);
        let conv2d63_out1 = self.conv2d63.forward(clip47_out1);
        let add15_out1 = clip46_out1.add(conv2d63_out1);
        let clip48_out1 = add15_out1.clamp(0f64, 6f64);
        let resize5_out1 = self.resize5.forward(clip48_out1);
        let conv2d64_out1 = self.conv2d64.forward(resize5_out1.clone());
        let clip49_out1 = conv2d64_out1.clamp(0f64, 6f64);
        let conv2d65_out1 = self.conv2d65.forward(clip49_out1);
        let add16_out1 = resize5_out1.add(conv2d65_out1);
        let clip50_out1 = add16_out1.clamp(0f64, 6f64);
        let conv2d66_out1 = self.conv2d66.forward(clip50_out1.clone());
        let clip51_out1 = conv2d66_out1.clamp(0f64, 6f64);
        let conv2d67_out1 = self.conv2d67.forward(clip51_out1);
        let add17_out1 = clip50_out1.add(conv2d67_out1);
        let clip52_out1 = add17_out1.clamp(0f64, 6f64);
        let conv2d68_out1 = self.conv2d68.forward(clip52_out1);
        let conv2d69_out1 = self.conv2d69.forward(add12_out1);
        let conv2d70_out1 = self.conv2d70.forward(clip40_out1);
        let clip53_out1 = conv2d70_out1.clamp(0f64, 6f64);
        let conv2d71_out1 = self.conv2d71.forward(clip53_out1);
        let clip54_out1 = conv2d71_out1.clamp(0f64, 6f64);
        let conv2d72_out1 = self.conv2d72.forward(clip54_out1.clone());
        let clip55_out1 = conv2d72_out1.clamp(0f64, 6f64);
        let conv2d73_out1 = self.conv2d73.forward(clip55_out1);
        let maxpool2d1_out1 = self.maxpool2d1.forward(clip54_out1);
        let add18_out1 = maxpool2d1_out1.add(conv2d73_out1);
        let clip56_out1 = add18_out1.clamp(0f64, 6f64);
        let conv2d74_out1 = self.conv2d74.forward(clip56_out1.clone());
        let clip57_out1 = conv2d74_out1.clamp(0f64, 6f64);
        let conv2d75_out1 = self.conv2d75.forward(clip57_out1);
        let add19_out1 = clip56_out1.add(conv2d75_out1);
        let clip58_out1 = add19_out1.clamp(0f64, 6f64);
        let conv2d76_out1 = self.conv2d76.forward(clip58_out1.clone());
        let clip59_out1 = conv2d76_out1.clamp(0f64, 6f64);
        let conv2d77_out1 = self.conv2d77.forward(clip59_out1);
        let add20_out1 = clip58_out1.add(conv2d77_out1);
        let clip60_out1 = add20_out1.clamp(0f64, 6f64);
        let conv2d78_out1 = self.conv2d78.forward(clip60_out1.clone());
        let clip61_out1 = conv2d78_out1.clamp(0f64, 6f64);
        let conv2d79_out1 = self.conv2d79.forward(clip61_out1);
        let add21_out1 = clip60_out1.add(conv2d79_out1);
        let clip62_out1 = add21_out1.clamp(0f64, 6f64);
        let conv2d80_out1 = self.conv2d80.forward(clip62_out1.clone());
        let clip63_out1 = conv2d80_out1.clamp(0f64, 6f64);
        let conv2d81_out1 = self.conv2d81.forward(clip63_out1);
        let add22_out1 = clip62_out1.add(conv2d81_out1);
        let clip64_out1 = add22_out1.clamp(0f64, 6f64);
        let conv2d82_out1 = self.conv2d82.forward(clip64_out1.clone());
        let clip65_out1 = conv2d82_out1.clamp(0f64, 6f64);
        let conv2d83_out1 = self.conv2d83.forward(clip65_out1);
        let maxpool2d2_out1 = self.maxpool2d2.forward(clip64_out1);
        let add23_out1 = maxpool2d2_out1.add(conv2d83_out1);
        let clip66_out1 = add23_out1.clamp(0f64, 6f64);
        let conv2d84_out1 = self.conv2d84.forward(clip66_out1.clone());
        let clip67_out1 = conv2d84_out1.clamp(0f64, 6f64);
        let conv2d85_out1 = self.conv2d85.forward(clip67_out1);
        let add24_out1 = clip66_out1.add(conv2d85_out1);
        let clip68_out1 = add24_out1.clamp(0f64, 6f64);
        let conv2d86_out1 = self.conv2d86.forward(clip68_out1.clone());
        let clip69_out1 = conv2d86_out1.clamp(0f64, 6f64);
        let conv2d87_out1 = self.conv2d87.forward(clip69_out1);
        let add25_out1 = clip68_out1.add(conv2d87_out1);
        let clip70_out1 = add25_out1.clamp(0f64, 6f64);
        let conv2d88_out1 = self.conv2d88.forward(clip70_out1.clone());
        let clip71_out1 = conv2d88_out1.clamp(0f64, 6f64);
        let conv2d89_out1 = self.conv2d89.forward(clip71_out1);
        let add26_out1 = clip70_out1.add(conv2d89_out1);
        let clip72_out1 = add26_out1.clamp(0f64, 6f64);
        let conv2d90_out1 = self.conv2d90.forward(clip72_out1.clone());
        let clip73_out1 = conv2d90_out1.clamp(0f64, 6f64);
        let conv2d91_out1 = self.conv2d91.forward(clip73_out1);
        let add27_out1 = clip72_out1.add(conv2d91_out1);
        let clip74_out1 = add27_out1.clamp(0f64, 6f64);
        let conv2d92_out1 = self.conv2d92.forward(clip74_out1.clone());
        let clip75_out1 = conv2d92_out1.clamp(0f64, 6f64);
        let conv2d93_out1 = self.conv2d93.forward(clip75_out1);
        let add28_out1 = clip74_out1.add(conv2d93_out1);
        let clip76_out1 = add28_out1.clamp(0f64, 6f64);
        let conv2d94_out1 = self.conv2d94.forward(clip76_out1.clone());
        let transpose2_out1 = conv2d94_out1.permute([0, 2, 3, 1]);
        let reshape1_out1 = transpose2_out1.reshape([1, 195]);
        let conv2d95_out1 = self.conv2d95.forward(clip76_out1.clone());
        let transpose3_out1 = conv2d95_out1.permute([0, 2, 3, 1]);
        let reshape2_out1 = transpose3_out1.reshape([1, 117]);
        let conv2d96_out1 = self.conv2d96.forward(clip76_out1);
        let sigmoid1_out1 = burn::tensor::activation::sigmoid(conv2d96_out1);
        let transpose4_out1 = sigmoid1_out1.permute([0, 2, 3, 1]);
        let reshape3_out1 = transpose4_out1.reshape([1, 1]);
        (
            reshape1_out1,
            reshape3_out1,
            conv2d68_out1,
            conv2d69_out1,
            reshape2_out1,
        )
    }
}

#[derive(Module, Debug)]
pub struct Model {
    submodule1: Submodule1,
    submodule2: Submodule2,
    #[module(skip)]
    device: Device,
}

impl Model {
    #[allow(unused_variables)]
    pub fn new(device: &Device) -> Self {
        let submodule1 = Submodule1::new(device);
        let submodule2 = Submodule2::new(device);
        Self {
            submodule1,
            submodule2,
            device: device.clone(),
        }
    }

    #[allow(clippy::let_and_return, clippy::approx_constant)]
    pub fn forward(
        &self,
        input_1: Tensor<4>,
    ) -> (Tensor<2>, Tensor<2>, Tensor<4>, Tensor<4>, Tensor<2>) {
        let (add12_out1, clip5_out1, clip40_out1) = self.submodule1.forward(input_1);
        let (reshape1_out1, reshape3_out1, conv2d68_out1, conv2d69_out1, reshape2_out1) =
            self.submodule2.forward(add12_out1, clip5_out1, clip40_out1);
        (
            reshape1_out1,
            reshape3_out1,
            conv2d68_out1,
            conv2d69_out1,
            reshape2_out1,
        )
    }
}
