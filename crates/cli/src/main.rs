//! `manikin`: one front photo to a textured, rigged, animated 3D human, and the jobs around it, from the shell.
//!
//! ```text
//! manikin avatar                         # the whole pipeline on its synthetic demo → out/avatar.glb
//! manikin avatar --front me.png --mask me_mask.png --keypoints me.json --motion walk.bvh --out out/me
//! manikin retarget --bvh walk.bvh --out out/walk.glb
//! manikin smplx --model SMPLX_NEUTRAL.npz --params P.npz --out O.npz
//! manikin fit --openpose me.json --width 1080 --height 1920
//! manikin train-back --out out/gan
//! manikin eval-back
//! manikin make-body --out out/SMPLX_NEUTRAL.npz
//! ```
//! Every subcommand has `--help`. Bad input ends with one line on standard error and exit code 1; bad arguments
//! with clap's message and exit code 2.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod avatar;
mod eval_back;
mod fit;
mod make_body;
mod output;
mod retarget;
mod smplx;
mod train_back;

/// One front photo of a person to a textured, rigged, animated 3D human (SMPL-X body, B-spline seams,
/// back-texture GAN, glTF animation), and the jobs around it.
#[derive(Parser)]
#[command(name = "manikin", version, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Avatar(avatar::Args),
    Retarget(retarget::Args),
    Smplx(smplx::Args),
    Fit(fit::Args),
    TrainBack(train_back::Args),
    EvalBack(eval_back::Args),
    MakeBody(make_body::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Avatar(a) => avatar::run(a),
        Command::Retarget(a) => retarget::run(a),
        Command::Smplx(a) => smplx::run(a),
        Command::Fit(a) => fit::run(a),
        Command::TrainBack(a) => train_back::run(a),
        Command::EvalBack(a) => eval_back::run(a),
        Command::MakeBody(a) => make_body::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // One line: the error and what caused it.
            let causes: Vec<String> = e.chain().map(|c| c.to_string()).collect();
            eprintln!("error: {}", causes.join(": "));
            ExitCode::FAILURE
        }
    }
}
