//! The Rust half of `scripts/compare/bspline_vs_scipy.py`: reads the inputs that script wrote, runs the same
//! operations single-threaded (plus the rayon batch paths), and writes the outputs and the median timings back.
//!
//! ```text
//! python3 scripts/compare/bspline_vs_scipy.py      # runs this example itself
//! cargo run --release -p manikin-bspline --example compare_scipy -- DIR   # by hand, DIR from the script
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;

use manikin_bspline::{
    fit_tolerance, interpolate, least_squares, least_squares_with, Curve, EndCondition, Knots,
    LeastSquares, Parameterization, Surface, SurfaceFit, ToleranceFit,
};

fn read(dir: &Path, name: &str) -> Vec<f64> {
    let bytes = std::fs::read(dir.join(format!("{name}.bin")))
        .unwrap_or_else(|e| panic!("{name}.bin: {e}"));
    bytes
        .chunks_exact(8)
        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect()
}

fn points(flat: &[f64]) -> Vec<[f64; 3]> {
    flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
}

fn write(dir: &Path, name: &str, pts: &[[f64; 3]]) {
    let bytes: Vec<u8> = pts.iter().flatten().flat_map(|x| x.to_le_bytes()).collect();
    std::fs::write(dir.join(format!("{name}.out.bin")), bytes)
        .expect("output directory is writable");
}

/// Median seconds of `runs` calls, and the last result.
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

fn main() {
    let dir: PathBuf = std::env::args()
        .nth(1)
        .expect("usage: compare_scipy DIR")
        .into();
    let mut timings = Vec::new();

    // (a) A cubic with 1,000 control points at 10⁶ sorted parameters.
    let curve = Curve::new(
        Knots::clamped_uniform(1000, 3).unwrap(),
        points(&read(&dir, "eval_ctrl")),
    )
    .unwrap();
    let params = read(&dir, "eval_params");
    let mut out = vec![[0.0; 3]; params.len()];
    let (t, ()) = timed(15, || curve.points_into(&params, &mut out));
    timings.push(("curve_eval_1e6", t));
    write(&dir, "eval", &out);
    let (t, ()) = timed(15, || curve.par_points_into(&params, &mut out));
    timings.push(("curve_eval_1e6_rayon", t));

    // (b) Least squares, 10,000 noisy points to 100 control points.
    let pts = points(&read(&dir, "lsq_points"));
    let (t, c) = timed(21, || least_squares(&pts, &LeastSquares::new(100)).unwrap());
    timings.push(("least_squares_10k_100", t));
    write(&dir, "lsq", c.control_points());

    // Same, with the parameters and knots given (as scipy gets them).
    let u = read(&dir, "lsq_u");
    let knots = Knots::new(read(&dir, "lsq_knots"), 3).unwrap();
    let (t, c) = timed(21, || {
        least_squares_with(
            &pts,
            &u,
            knots.clone(),
            EndCondition::Free,
            EndCondition::Free,
        )
        .unwrap()
    });
    timings.push(("least_squares_10k_100_given", t));
    write(&dir, "lsq_given", c.control_points());

    // (c) Interpolation through 10,000 points.
    let pts = points(&read(&dir, "interp_points"));
    let (t, c) = timed(21, || {
        interpolate(&pts, 3, Parameterization::ChordLength).unwrap()
    });
    timings.push(("interpolate_10k", t));
    write(&dir, "interp", c.control_points());

    // (d) A bicubic surface with 50×50 control points on a 1000×1000 grid.
    let net = points(&read(&dir, "surf_ctrl"));
    let s = Surface::new(
        Knots::clamped_uniform(50, 3).unwrap(),
        Knots::clamped_uniform(50, 3).unwrap(),
        net,
    )
    .unwrap();
    let axis = read(&dir, "surf_axis");
    let mut grid = vec![[0.0; 3]; axis.len() * axis.len()];
    let (t, ()) = timed(15, || s.grid_into(&axis, &axis, &mut grid));
    timings.push(("surface_eval_1000x1000", t));
    write(&dir, "surf", &grid);
    let (t, ()) = timed(15, || s.par_grid_into(&axis, &axis, &mut grid));
    timings.push(("surface_eval_1000x1000_rayon", t));

    // (e) Surface least squares, 200×200 points to 30×30 control points; (f) interpolation of 100×100.
    let dense = points(&read(&dir, "slsq_points"));
    let opts = SurfaceFit {
        control_points: Some((30, 30)),
        ..Default::default()
    };
    let (t, fit) = timed(21, || Surface::fit_grid(&dense, 200, 200, &opts).unwrap());
    timings.push(("surface_lsq_200x200_30x30", t));
    write(&dir, "slsq", &fit.control_points());
    let (us, vs) = (read(&dir, "slsq_us"), read(&dir, "slsq_vs"));
    let (t, fit) = timed(21, || {
        Surface::fit_grid_with(&dense, 200, 200, &us, &vs, &opts).unwrap()
    });
    timings.push(("surface_lsq_200x200_30x30_given", t));
    write(&dir, "slsq_given", &fit.control_points());
    let grid100 = points(&read(&dir, "sint_points"));
    let (t, fit) = timed(21, || {
        Surface::fit_grid(&grid100, 100, 100, &SurfaceFit::default()).unwrap()
    });
    timings.push(("surface_interp_100x100", t));
    write(&dir, "sint", &fit.control_points());

    // (g) BEZ3-1000: the error-bounded fit at 1 mm, the search included; errors against the noise-free samples.
    let truth = points(&read(&dir, "bez_truth"));
    let mut bez = Vec::new();
    for variant in ["clean", "noisy"] {
        let pts = points(&read(&dir, &format!("bez_{variant}")));
        let (t, fit) = timed(21, || {
            fit_tolerance(&pts, &ToleranceFit::new(1e-3)).unwrap()
        });
        let e: Vec<f64> = truth
            .iter()
            .map(|q| fit.curve.closest_point(q).distance)
            .collect();
        let mean = e.iter().sum::<f64>() / e.len() as f64;
        let max = e.iter().copied().fold(0.0, f64::max);
        bez.push(format!(
            "  \"bez3_{variant}\": {{\"n_ctrl\": {}, \"mean\": {mean:e}, \"max\": {max:e}, \"seconds\": {t:e}}}",
            fit.control_points
        ));
    }
    std::fs::write(
        dir.join("rust_bez3.json"),
        format!("{{\n{}\n}}\n", bez.join(",\n")),
    )
    .expect("writable");

    let json: Vec<String> = timings
        .iter()
        .map(|(k, v)| format!("  \"{k}\": {v:e}"))
        .collect();
    std::fs::write(
        dir.join("rust_timings.json"),
        format!("{{\n{}\n}}\n", json.join(",\n")),
    )
    .expect("writable");
}
