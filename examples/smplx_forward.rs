//! Posing SMPL-X bodies: the built-in synthetic body (or `Model::read("SMPLX_NEUTRAL.npz", ..)` for the real
//! one), one body and a batch, and the outputs the reference package gives (vertices, 127 keypoints, joints).
//!
//! ```text
//! cargo run --release --example smplx_forward
//! ```
//! The `manikin smplx` command (`crates/cli`) poses parameter files for side-by-side checks with the reference.

use manikin::smplx::{builtin, joints, LoadOptions, Params};

fn main() -> Result<(), manikin::smplx::Error> {
    let model = builtin::model(&LoadOptions::default())?;
    let mut params = Params {
        betas: vec![0.5; 10],
        ..Default::default()
    };
    params.body_pose = vec![0.0; 63];
    params.body_pose[3 * 17 + 1] = -1.0; // left elbow (joint 18) bends forward
    let body = model.forward(&params)?;
    println!(
        "{} vertices, {} keypoints; {} at {:.3}",
        body.vertices.len(),
        body.joints.len(),
        joints::JOINT_NAMES[20],
        body.joints[20]
    );
    // Many bodies at once share one blend per block of 64 and skin in parallel.
    let batch: Vec<Params> = (0..64).map(|s| builtin::sample_params(&model, s)).collect();
    let t = std::time::Instant::now();
    let bodies = model.forward_batch(&batch)?;
    println!(
        "{} random plausible bodies posed in {:.1} ms",
        bodies.len(),
        t.elapsed().as_secs_f64() * 1e3
    );
    Ok(())
}
