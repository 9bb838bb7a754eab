//! `manikin fit`: SMPL-X fitted to OpenPose keypoints, or the synthetic fitting experiment.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{anyhow, bail, Result};
use manikin::io::npz::{Array, Npz};
use manikin::io::openpose::Keypoints;
use manikin::rng::SplitMix64;
use manikin::smplx::fit::{
    aligned_error, openpose_targets, Camera, FitOptions, KeypointParts, Target2, Target3,
};
use manikin::smplx::{builtin, LoadOptions, Model, Params};
use plotters::prelude::*;

/// Fit SMPL-X to OpenPose keypoints, or run the synthetic fitting experiment.
///
/// With `--openpose FILE.json`: fits the first person of an OpenPose file (BODY_25 + hands + face) and writes
/// the parameters (`OUT.npz`, the reference package's names) and the mesh (`OUT.obj`).
///
/// Without it: the synthetic experiment. Random plausible bodies of the built-in model (synthetic) are posed;
/// their 127 keypoints are the targets of a 3-D fit, and their projections (1000 × 1000 image, focal length
/// 1500 px, about 3.2 m away) the targets of 2-D fits with Gaussian pixel noise σ = 0, 0.5, 1, 2 and 4 px.
/// Reported: 3-D error of the 3-D fit; for the 2-D fits, reprojection error against the noise-free pixels and
/// PA-MPJPE. Writes `fit_keypoints.png` beside `--out` (error against noise).
#[derive(clap::Args)]
pub struct Args {
    /// OpenPose JSON keypoints to fit (the first person).
    #[arg(long, requires_all = ["width", "height"])]
    openpose: Option<PathBuf>,
    /// Width of the image the keypoints were detected on.
    #[arg(long)]
    width: Option<u32>,
    /// Height of that image.
    #[arg(long)]
    height: Option<u32>,
    /// Focal length in pixels (default: 1.2 × the longer side).
    #[arg(long)]
    focal: Option<f32>,
    /// An SMPL-X model file; default: the built-in synthetic body.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output stem: `OUT.npz` and `OUT.obj` for a fit; the experiment's plot goes into the same folder.
    #[arg(long, default_value = "out/fit")]
    out: PathBuf,
    /// Bodies in the synthetic experiment.
    #[arg(long, default_value_t = 20)]
    bodies: usize,
    /// Write the experiment's table as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<()> {
    if let Some(file) = &args.openpose {
        let (Some(w), Some(h)) = (args.width, args.height) else {
            bail!("--openpose needs --width and --height of the image")
        };
        return fit_openpose(file, w, h, args.focal, args.model.as_deref(), &args.out);
    }
    println!(
        "Fitting {} random plausible bodies of the built-in model (synthetic ground truth).\n",
        args.bodies
    );
    let rows = experiment(args.bodies.max(1))?;
    println!("| fit | noise σ (px) | 3-D error (mm) | skeleton PA (mm) | reprojection (px) | median ms | max ms |");
    println!("|---|---|---|---|---|---|---|");
    for r in &rows {
        let opt = |v: f64, scale: f64| {
            if v.is_nan() {
                "–".to_string()
            } else {
                format!("{:.3}", v * scale)
            }
        };
        println!(
            "| {} | {} | {} | {} | {} | {:.0} | {:.0} |",
            r.fit,
            r.noise_px,
            opt(r.error_3d_m, 1000.0),
            opt(r.skeleton_error_3d_m, 1000.0),
            opt(r.reprojection_px, 1.0),
            r.median_ms,
            r.max_ms
        );
    }
    println!("\n3-D error: mean keypoint distance for the 3-D fit, PA-MPJPE over the 127 keypoints for 2-D fits.");
    let png = args.out.with_file_name("fit_keypoints.png");
    crate::output::create_parent(&png)?;
    plot(&rows, &png).map_err(|e| anyhow!("{}: {e}", png.display()))?;
    println!("wrote {}", png.display());
    if let Some(path) = &args.json {
        crate::output::write_json(path, &rows)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

const NOISE: [f32; 5] = [0.0, 0.5, 1.0, 2.0, 4.0];

#[derive(serde::Serialize)]
struct Row {
    fit: String,
    noise_px: f32,
    /// 3-D fit: mean keypoint error (m); 2-D fits: PA-MPJPE over the 127 keypoints (m).
    error_3d_m: f64,
    /// 2-D fits: PA-MPJPE over the 55 skeleton joints (m).
    skeleton_error_3d_m: f64,
    /// 2-D fits: mean reprojection error against the noise-free pixels (px).
    reprojection_px: f64,
    median_ms: f64,
    max_ms: f64,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn experiment(bodies: usize) -> Result<Vec<Row>> {
    let model = builtin::model(&LoadOptions::default())?;
    let camera = Camera::for_image(1000, 1000, 1500.0);
    let truths: Vec<Params> = (0..bodies as u64)
        .map(|s| builtin::sample_params(&model, s))
        .collect();
    let outs = truths
        .iter()
        .map(|p| model.forward(p))
        .collect::<Result<Vec<_>, _>>()?;
    let mut rows = Vec::new();

    let (mut errors, mut times) = (Vec::new(), Vec::new());
    let progress = crate::output::bar((outs.len() * (1 + NOISE.len())) as u64);
    progress.set_message("3-D fits");
    for out in &outs {
        progress.inc(1);
        let targets: Vec<Target3> = out
            .joints
            .iter()
            .enumerate()
            .map(|(k, &p)| Target3 {
                keypoint: k,
                position: p,
                weight: 1.0,
            })
            .collect();
        let t0 = Instant::now();
        let fit = model.fit_3d(&targets, &FitOptions::for_3d())?;
        times.push(t0.elapsed().as_secs_f64() * 1e3);
        let got = model.forward(&fit.params)?;
        errors.push(
            got.joints
                .iter()
                .zip(&out.joints)
                .map(|(a, b)| f64::from(a.distance(*b)))
                .sum::<f64>()
                / 127.0,
        );
    }
    rows.push(Row {
        fit: "3-D keypoints".into(),
        noise_px: 0.0,
        error_3d_m: errors.iter().sum::<f64>() / errors.len() as f64,
        skeleton_error_3d_m: f64::NAN,
        reprojection_px: f64::NAN,
        max_ms: times.iter().copied().fold(0.0, f64::max),
        median_ms: median(&mut times),
    });

    for sigma in NOISE {
        progress.set_message(format!("2-D fits, σ = {sigma} px"));
        let mut noise = SplitMix64::new(0x9E37_79B9 ^ u64::from(sigma.to_bits()));
        let (mut pa, mut pa55, mut reproj, mut times) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (i, out) in outs.iter().enumerate() {
            progress.inc(1);
            let at = glam::Vec3::new(0.1 * ((i % 5) as f32 - 2.0), 0.3, -3.2);
            let clean: Vec<glam::Vec2> =
                out.joints.iter().map(|&p| camera.project(p, at)).collect();
            let targets: Vec<Target2> = clean
                .iter()
                .enumerate()
                .map(|(k, &px)| Target2 {
                    keypoint: k,
                    pixel: px
                        + glam::Vec2::new(noise.normal() as f32, noise.normal() as f32) * sigma,
                    weight: 1.0,
                })
                .collect();
            let t0 = Instant::now();
            let fit = model.fit_2d(&targets, &camera, &FitOptions::for_2d())?;
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            let got = model.forward(&Params {
                transl: [0.0; 3],
                ..fit.params.clone()
            })?;
            let shift = glam::Vec3::from(fit.params.transl);
            reproj.push(
                got.joints
                    .iter()
                    .zip(&clean)
                    .map(|(p, c)| f64::from(camera.project(*p, shift).distance(*c)))
                    .sum::<f64>()
                    / 127.0,
            );
            pa.push(aligned_error(&got.joints, &out.joints));
            pa55.push(aligned_error(&got.joints[..55], &out.joints[..55]));
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        rows.push(Row {
            fit: "2-D keypoints".into(),
            noise_px: sigma,
            error_3d_m: mean(&pa),
            skeleton_error_3d_m: mean(&pa55),
            reprojection_px: mean(&reproj),
            max_ms: times.iter().copied().fold(0.0, f64::max),
            median_ms: median(&mut times),
        });
    }
    progress.finish_and_clear();
    Ok(rows)
}

fn plot(rows: &[Row], path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (900, 420)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(450);
    let two_d: Vec<&Row> = rows.iter().filter(|r| r.fit.starts_with("2-D")).collect();
    for (area, title, value, unit) in [
        (
            &left,
            "PA-MPJPE (127 keypoints)",
            &(|r: &Row| r.error_3d_m * 1000.0) as &dyn Fn(&Row) -> f64,
            "mm",
        ),
        (
            &right,
            "reprojection error vs clean pixels",
            &|r: &Row| r.reprojection_px,
            "px",
        ),
    ] {
        let top = two_d.iter().map(|r| value(r)).fold(0.0, f64::max) * 1.2 + 1e-9;
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..4.2, 0f64..top)?;
        chart
            .configure_mesh()
            .x_desc("keypoint noise σ (px)")
            .y_desc(unit)
            .draw()?;
        chart.draw_series(LineSeries::new(
            two_d.iter().map(|r| (f64::from(r.noise_px), value(r))),
            &BLUE,
        ))?;
        chart.draw_series(
            two_d
                .iter()
                .map(|r| Circle::new((f64::from(r.noise_px), value(r)), 4, BLUE.filled())),
        )?;
    }
    root.present()?;
    Ok(())
}

fn fit_openpose(
    file: &Path,
    width: u32,
    height: u32,
    focal: Option<f32>,
    model: Option<&Path>,
    out: &Path,
) -> Result<()> {
    let keypoints = crate::output::reading(file, Keypoints::read(file))?;
    let Some(person) = keypoints.people.first() else {
        bail!("{}: the file has keypoints for no person", file.display())
    };
    let model = match model {
        Some(p) => Model::read(p, &LoadOptions::default())?,
        None => builtin::model(&LoadOptions::default())?,
    };
    let targets = openpose_targets(person, KeypointParts::ALL);
    let camera = Camera::for_image(
        width,
        height,
        focal.unwrap_or(1.2 * width.max(height) as f32),
    );
    let t0 = Instant::now();
    let fit = model.fit_2d(&targets, &camera, &FitOptions::for_2d())?;
    println!(
        "{} targets, fitted in {:.0} ms: mean reprojection error {:.2} px (max {:.2})",
        targets.len(),
        t0.elapsed().as_secs_f64() * 1e3,
        fit.mean_error,
        fit.max_error
    );
    let p = &fit.params;
    let mut npz = Npz::default();
    for (name, v) in [
        ("betas", p.betas.clone()),
        ("expression", p.expression.clone()),
        ("global_orient", p.global_orient.to_vec()),
        ("body_pose", p.body_pose.clone()),
        ("jaw_pose", p.jaw_pose.to_vec()),
        ("left_hand_pose", p.left_hand_pose.clone()),
        ("right_hand_pose", p.right_hand_pose.clone()),
        ("transl", p.transl.to_vec()),
    ] {
        npz.insert(name, Array::f32(&[1, v.len()], v)?);
    }
    let (npz_path, obj_path) = (out.with_extension("npz"), out.with_extension("obj"));
    crate::output::create_parent(&npz_path)?;
    npz.write(&npz_path)?;
    let posed = model.forward(p)?;
    let mesh = manikin::io::Mesh {
        positions: posed.vertices.iter().map(|v| v.to_array()).collect(),
        normals: None,
        uvs: None,
        triangles: model.faces().to_vec(),
    };
    manikin::io::obj::write_obj(&obj_path, &mesh)?;
    println!("wrote {} and {}", npz_path.display(), obj_path.display());
    Ok(())
}
