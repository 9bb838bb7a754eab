//! The paper's B-spline experiment, made precise (BEZ3-1000): fit the samples of a cubic Bézier trajectory with
//! as few control points as a 1 mm maximum error allows, on clean and on noisy (σ = 0.1 mm) samples.
//!
//! The fitter sees the points only. The error of a fit is the closest-point distance from each noise-free sample
//! to the fitted curve; the compression rate is CR = 1 − n_ctrl / N. Besides the error-bounded fit, the table
//! shows a least-squares fit at the paper's CR of 33 % and plain interpolation for scale.
//!
//! ```text
//! cargo run --release --example bezier_fit                  # table + out/bezier_fit.png
//! cargo run --release --example bezier_fit -- --json out/bezier_fit.json
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;

use manikin::bspline::{
    fit_tolerance, interpolate, least_squares, Curve, LeastSquares, Parameterization, ToleranceFit,
};
use plotters::prelude::*;

const N: usize = 1000;
const TOLERANCE: f64 = 1e-3;
const CONTROL: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [0.25, 0.75, 0.25],
    [0.75, -0.25, 0.5],
    [1.0, 0.5, 0.0],
];
/// numpy `default_rng(12345).normal(scale=1e-4, size=(1000, 3))`, written by scripts/reference/bez3_noise.py.
const NOISE: &[u8] = include_bytes!("../crates/bspline/tests/fixtures/bez3_noise_f64le.bin");

fn bezier(t: f64) -> [f64; 3] {
    let s = 1.0 - t;
    let b = [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t];
    std::array::from_fn(|k| (0..4).map(|j| b[j] * CONTROL[j][k]).sum())
}

/// One row of the table.
#[derive(serde::Serialize)]
struct Row {
    variant: &'static str,
    method: String,
    n_ctrl: usize,
    compression_rate: f64,
    mean_error: f64,
    max_error: f64,
    seconds: f64,
    #[serde(skip)]
    errors: Vec<f64>,
}

/// Median wall time of `runs` calls of `f`, and its last result.
fn timed<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut times = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        let t0 = Instant::now();
        last = Some(f());
        times.push(t0.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    (times[runs / 2], last.expect("runs > 0"))
}

fn row(
    variant: &'static str,
    method: &str,
    curve: &Curve<3>,
    truth: &[[f64; 3]],
    seconds: f64,
) -> Row {
    let errors: Vec<f64> = truth
        .iter()
        .map(|q| curve.closest_point(q).distance)
        .collect();
    Row {
        variant,
        method: method.to_string(),
        n_ctrl: curve.num_control_points(),
        compression_rate: 1.0 - curve.num_control_points() as f64 / N as f64,
        mean_error: errors.iter().sum::<f64>() / N as f64,
        max_error: errors.iter().copied().fold(0.0, f64::max),
        seconds,
        errors,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut json: Option<PathBuf> = None;
    let mut out_dir = PathBuf::from("out");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--json" => json = Some(args.next().ok_or("--json needs a path")?.into()),
            "--out" => out_dir = args.next().ok_or("--out needs a directory")?.into(),
            "-h" | "--help" => {
                println!("usage: bezier_fit [--json PATH] [--out DIR]");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?} (try --help)").into()),
        }
    }
    let truth: Vec<[f64; 3]> = (0..N).map(|i| bezier(i as f64 / (N - 1) as f64)).collect();
    let noise: Vec<f64> = NOISE
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect();
    let noisy: Vec<[f64; 3]> = truth
        .iter()
        .enumerate()
        .map(|(i, p)| std::array::from_fn(|k| p[k] + noise[3 * i + k]))
        .collect();

    let mut rows = Vec::new();
    for (variant, input) in [("clean", &truth), ("noisy", &noisy)] {
        for (name, method) in [
            ("error-bounded, chord length", Parameterization::ChordLength),
            ("error-bounded, centripetal", Parameterization::Centripetal),
        ] {
            let opts = ToleranceFit::new(TOLERANCE).parameterization(method);
            let (secs, fit) = timed(21, || fit_tolerance(input, &opts));
            rows.push(row(variant, name, &fit?.curve, &truth, secs));
        }
        let opts = LeastSquares::new(670);
        let (secs, fit) = timed(7, || least_squares(input, &opts));
        rows.push(row(
            variant,
            "least squares at the paper's CR 33 %",
            &fit?,
            &truth,
            secs,
        ));
        let (secs, fit) = timed(7, || interpolate(input, 3, Parameterization::ChordLength));
        rows.push(row(variant, "interpolation (CR 0)", &fit?, &truth, secs));
    }

    println!("BEZ3-1000: cubic Bézier, N = {N} samples, tolerance {TOLERANCE:e} (max closest-point error)");
    println!(
        "{:<6} {:<38} {:>6} {:>7} {:>10} {:>10} {:>10}",
        "data", "method", "n_ctrl", "CR", "mean err", "max err", "time ms"
    );
    for r in &rows {
        println!(
            "{:<6} {:<38} {:>6} {:>6.1}% {:>10.2e} {:>10.2e} {:>10.3}",
            r.variant,
            r.method,
            r.n_ctrl,
            100.0 * r.compression_rate,
            r.mean_error,
            r.max_error,
            1e3 * r.seconds
        );
    }
    println!("paper: mean 4.6e-4, max 1e-3, CR 33 %, 0.10 s");

    std::fs::create_dir_all(&out_dir)?;
    let png = out_dir.join("bezier_fit.png");
    plot(&rows, &png)?;
    println!("wrote {}", png.display());
    if let Some(path) = json {
        write_atomic(&path, serde_json::to_string_pretty(&rows)?.as_bytes())?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The error along the curve of both error-bounded fits (chord length), like the paper's Figure 7.
fn plot(rows: &[Row], path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let tmp = path.with_extension("tmp.png");
    {
        let root = BitMapBackend::new(&tmp, (900, 480)).into_drawing_area();
        root.fill(&WHITE)?;
        let shown: Vec<&Row> = rows
            .iter()
            .filter(|r| r.method.starts_with("error-bounded, chord"))
            .collect();
        let floor = 1e-9;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "BEZ3-1000: distance of each true sample to the fitted curve",
                ("sans-serif", 22),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, (floor..3.0 * TOLERANCE).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("curve parameter t of the sample")
            .y_desc("error (m, log scale)")
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .draw()?;
        chart
            .draw_series(LineSeries::new(
                [(0.0, TOLERANCE), (1.0, TOLERANCE)],
                RED.stroke_width(2),
            ))?
            .label("tolerance 1 mm")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
        for (r, color) in shown.iter().zip([BLUE, GREEN]) {
            let pts = r
                .errors
                .iter()
                .enumerate()
                .map(|(i, e)| (i as f64 / (N - 1) as f64, e.max(floor)));
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(1)))?
                .label(format!(
                    "{} samples: {} control points, mean {:.1e} m, max {:.1e} m",
                    r.variant, r.n_ctrl, r.mean_error, r.max_error
                ))
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    std::fs::rename(&tmp, path)?;
    Ok(())
}

/// Writes through a temporary file and a rename, so a reader never sees half a file.
fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}
