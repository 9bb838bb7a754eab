//! The metrics against scikit-image / piq / sewar values for fixed image pairs (`tests/fixtures/`, data range 255).

use std::path::Path;

use manikin_texgan::metrics::{mse, psnr, ssim, vifp, vifp_luma, Planes};

fn load(name: &str) -> Planes {
    let img = manikin_io::image::read_rgba8(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures")
            .join(name),
    )
    .unwrap();
    let p = Planes::rgb(&img);
    if name.contains("gray") {
        Planes {
            planes: vec![p.planes[0].clone()],
            ..p
        }
    } else {
        p
    }
}

#[test]
fn metrics_match_the_reference_implementations() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/metric_reference_values.json"),
    )
    .unwrap();
    let values: serde_json::Value = serde_json::from_str(&text).unwrap();
    let cases = [
        ("rgb", "metric_ref_gradient.png", "metric_noisy_sigma10.png"),
        (
            "gray",
            "metric_ref_gradient_gray.png",
            "metric_noisy_sigma10_gray.png",
        ),
        (
            "texture_rgb",
            "metric_ref_texture.png",
            "metric_texture_noisy_sigma10.png",
        ),
        (
            "texture_gray",
            "metric_ref_texture_gray.png",
            "metric_texture_noisy_sigma10_gray.png",
        ),
    ];
    for (key, reference, noisy) in cases {
        let (r, n) = (load(reference), load(noisy));
        let v = &values[key];
        let want = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{key}.{k}"));
        let close = |got: f64, k: &str, tol: f64| {
            let w = want(k);
            println!(
                "{key} {k}: {got:.12} (reference {w:.12}, |Δ| {:.1e})",
                (got - w).abs()
            );
            assert!(
                (got - w).abs() <= tol * w.abs().max(1.0),
                "{key} {k}: {got} vs {w}"
            );
        };
        close(mse(&r, &n).unwrap(), "mse_skimage", 1e-12);
        close(psnr(&r, &n).unwrap(), "psnr_skimage_dr255", 1e-12);
        close(ssim(&r, &n).unwrap(), "ssim_skimage_wang2004", 1e-6);
        close(vifp(&r, &n).unwrap(), "vifp_sewar_sigma_nsq2", 1e-6);
        if !key.contains("gray") {
            close(vifp_luma(&r, &n).unwrap(), "vifp_sewar_on_float_luma", 1e-6);
        }
        assert!((vifp(&r, &r).unwrap() - 1.0).abs() < 1e-9 && psnr(&r, &r).unwrap().is_infinite());
    }
}

#[test]
fn mismatched_or_tiny_images_give_none() {
    let a = Planes {
        width: 8,
        height: 8,
        planes: vec![vec![0.0; 64]],
    };
    let b = Planes {
        width: 4,
        height: 16,
        planes: vec![vec![0.0; 64]],
    };
    assert!(mse(&a, &b).is_none() && ssim(&a, &a).is_none() && vifp(&a, &a).is_none());
}
