//! Cross-checks against scipy on the same inputs (fixtures written by scripts/reference/bspline_fixtures.py).

use manikin_bspline::{
    interpolate, interpolate_closed, least_squares, Curve, Knots, LeastSquares, Parameterization,
    Surface, SurfaceFit,
};
use serde_json::Value;

fn fixture() -> Value {
    serde_json::from_str(include_str!("fixtures/scipy_reference.json")).expect("valid fixture JSON")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn points(v: &Value) -> Vec<[f64; 3]> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|p| floats(p).try_into().expect("3-D point"))
        .collect()
}

fn max_diff(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    assert_eq!(a.len(), b.len(), "lengths differ");
    a.iter()
        .zip(b)
        .flat_map(|(p, q)| (0..3).map(move |k| (p[k] - q[k]).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn evaluation_and_derivatives_match_scipy() {
    let f = fixture();
    let c = &f["cases"]["evaluate"];
    let p = c["degree"].as_u64().unwrap() as usize;
    let curve = Curve::new(
        Knots::new(floats(&c["knots"]), p).unwrap(),
        points(&c["ctrl"]),
    )
    .unwrap();
    let params = floats(&c["params"]);
    assert!(max_diff(&curve.points(&params), &points(&c["points"])) < 1e-13);
    let d: Vec<Vec<[f64; 3]>> = params.iter().map(|&u| curve.derivatives(u, 2)).collect();
    let d1: Vec<[f64; 3]> = d.iter().map(|x| x[1]).collect();
    let d2: Vec<[f64; 3]> = d.iter().map(|x| x[2]).collect();
    assert!(max_diff(&d1, &points(&c["d1"])) < 1e-10);
    assert!(max_diff(&d2, &points(&c["d2"])) < 1e-8);
}

#[test]
fn interpolation_matches_scipy() {
    let f = fixture();
    for case in ["interpolate_p3", "interpolate_p5"] {
        let c = &f["cases"][case];
        let p = c["degree"].as_u64().unwrap() as usize;
        let curve = interpolate(&points(&c["points"]), p, Parameterization::ChordLength).unwrap();
        let d = max_diff(curve.control_points(), &points(&c["ctrl"]));
        assert!(d < 1e-12, "{case}: control points differ by {d}");
    }
}

#[test]
fn closed_interpolation_matches_scipy_periodic() {
    let f = fixture();
    let c = &f["cases"]["interpolate_closed"];
    let curve =
        interpolate_closed(&points(&c["points"]), 3, Parameterization::ChordLength).unwrap();
    let d = max_diff(&curve.points(&floats(&c["params"])), &points(&c["values"]));
    assert!(d < 1e-12, "closed curve differs by {d}");
}

#[test]
fn least_squares_matches_scipy() {
    let f = fixture();
    let c = &f["cases"]["least_squares"];
    let n = c["control_points"].as_u64().unwrap() as usize;
    let curve = least_squares(&points(&c["points"]), &LeastSquares::new(n)).unwrap();
    let d = max_diff(curve.control_points(), &points(&c["ctrl"]));
    assert!(d < 1e-12, "control points differ by {d}");
}

#[test]
fn knot_insertion_matches_scipy() {
    let f = fixture();
    let c = &f["cases"]["insert_knot"];
    let curve = Curve::new(
        Knots::new(floats(&c["knots"]), 3).unwrap(),
        points(&c["ctrl"]),
    )
    .unwrap();
    let times = c["times"].as_u64().unwrap() as usize;
    let r = curve.insert_knot(c["at"].as_f64().unwrap(), times).unwrap();
    let kd = r
        .knots()
        .values()
        .iter()
        .zip(floats(&c["new_knots"]))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(kd == 0.0);
    assert!(max_diff(r.control_points(), &points(&c["new_ctrl"])) < 1e-14);
}

#[test]
fn surface_interpolation_matches_scipy_two_pass() {
    let f = fixture();
    let c = &f["cases"]["surface_interpolate"];
    let (rows, cols) = (
        c["rows"].as_u64().unwrap() as usize,
        c["cols"].as_u64().unwrap() as usize,
    );
    let s = Surface::fit_grid(&points(&c["points"]), rows, cols, &SurfaceFit::default()).unwrap();
    let d = max_diff(&s.control_points(), &points(&c["ctrl"]));
    assert!(d < 1e-12, "control net differs by {d}");
}
