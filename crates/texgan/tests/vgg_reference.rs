//! The VGG19 loader against PyTorch: a tiny VGG19-shaped checkpoint (widths / 16, random weights, written by
//! `scripts/reference/vgg19_tiny.py`) gives the features torch computed for the same input.
#![cfg(feature = "gan")]

use manikin_texgan::burn::tensor::{Device, Tensor, TensorData};
use manikin_texgan::vgg::Vgg19;

#[test]
fn tiny_vgg19_checkpoint_gives_torchs_features() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let device = Device::flex();
    let vgg = Vgg19::load_scaled(&dir.join("vgg19_tiny.pth"), 16, &device).expect("loads");
    let reference: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("vgg19_tiny_features.json")).unwrap(),
    )
    .unwrap();
    // The same input in [0, 1], given to us in [−1, 1].
    let x: Vec<f32> = (0..3 * 32 * 32)
        .map(|i| ((i as f32 / (3 * 32 * 32 - 1) as f32) * 7.0).sin() * 0.5 + 0.5)
        .collect();
    let input = Tensor::<4>::from_data(TensorData::new(x, [1, 3, 32, 32]), &device) * 2.0 - 1.0;
    let ours = vgg.features(input);
    for (name, got) in ["relu1_2", "relu2_2", "relu3_4", "relu4_4"]
        .iter()
        .zip(ours)
    {
        let want = &reference["features"][name];
        let shape: Vec<usize> = want["shape"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        assert_eq!(got.dims().to_vec(), shape, "{name} shape");
        let got = got.into_data().try_to_vec::<f32>().unwrap();
        let scale = want["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap().abs())
            .fold(0.0, f64::max);
        let worst = got
            .iter()
            .zip(want["values"].as_array().unwrap())
            .map(|(a, b)| (f64::from(*a) - b.as_f64().unwrap()).abs())
            .fold(0.0, f64::max);
        println!("{name}: largest difference {worst:.2e} (largest value {scale:.2e})");
        assert!(
            worst <= 1e-5 * scale.max(1.0),
            "{name}: differs by {worst} (scale {scale})"
        );
    }
}

#[test]
fn a_file_that_is_not_vgg19_is_an_error() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let device = Device::flex();
    // The tiny checkpoint read as the full-width network: shapes do not fit.
    assert!(Vgg19::load(&dir.join("vgg19_tiny.pth"), &device).is_err());
    assert!(Vgg19::load(&dir.join("missing.pth"), &device).is_err());
}

#[test]
fn a_training_step_can_use_the_vgg_loss() {
    use manikin_texgan::gan::{to_tensor, with_seed, TrainConfig, Trainer};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let device = Device::flex().autodiff();
    let vgg = Vgg19::load_scaled(&dir.join("vgg19_tiny.pth"), 16, &device).unwrap();
    let mut t = with_seed(&device, 3, || {
        Trainer::new(
            5,
            4,
            TrainConfig {
                vgg: Some(vgg),
                ..TrainConfig::default()
            },
            &device,
        )
    });
    let img = |k: u32| {
        manikin_texgan::dataset::masked(
            &manikin_io::RgbaImage::from_fn(32, 32, |x, y| {
                manikin_io::Rgba([(x * 8) as u8, (y * 8) as u8, (k * 90) as u8, 255])
            }),
            &manikin_io::RgbaImage::from_pixel(32, 32, manikin_io::Rgba([255; 4])),
        )
    };
    let (front, back) = (img(1), img(2));
    let mask = manikin_io::RgbaImage::from_pixel(32, 32, manikin_io::Rgba([255; 4]));
    let l = t.step(
        to_tensor(&[&front], false, &device),
        to_tensor(&[&mask], true, &device),
        to_tensor(&[&back], false, &device),
        1.0,
    );
    assert!(l.fm.is_finite() && l.fm > 0.0, "VGG term {}", l.fm);
}
