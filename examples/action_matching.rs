//! The paper's action-matching experiment, through the whole pipeline, on the built-in **synthetic** motion
//! library (or on the real UTKinect-Action3D skeletons with `--utkinect DIR`).
//!
//! Every source recording (Kinect-style 20-joint positions with per-subject proportions, speed, amplitude and
//! capture noise) is turned into rotations, retargeted onto the built-in SMPL-X body, smoothed with B-splines,
//! exported as an animated GLB, read back, evaluated at every frame and mapped back to the 20 Kinect joints. The
//! animations are then classified (1-NN, leave one subject out) against the *source* recordings of the other
//! subjects. Controls in the same run: the classifier on the raw sources (upper bound) and with shuffled
//! gallery labels (chance level).
//!
//! ```text
//! cargo run --release --example action_matching                       # table + out/action_matching.png
//! cargo run --release --example action_matching -- --json out/action_matching.json --subjects 10 --trials 2
//! cargo run --release --example action_matching -- --utkinect path/to/UTKinect   # joints/ + actionLabel.txt
//! ```

use std::path::PathBuf;
use std::process::exit;
use std::time::Instant;

use manikin::animate::classify::{evaluate, Method, Report, Sequence};
use manikin::animate::library::{self, Action, KINECT_FROM_SMPLX};
use manikin::animate::{
    gltf_animation, gltf_model, smooth, Clip, ExportOptions, Retarget, Skeleton,
};
use manikin::io::gltf::{glb_bytes, read_glb};
use manikin::smplx::{builtin, LoadOptions};
use plotters::prelude::*;

fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    exit(1)
}

struct Args {
    subjects: u32,
    trials: u32,
    noise_mm: f64,
    smooth_deg: f64,
    json: Option<PathBuf>,
    utkinect: Option<PathBuf>,
}

fn parse() -> Args {
    let mut a = Args {
        subjects: 10,
        trials: 2,
        noise_mm: 15.0,
        smooth_deg: 3.0,
        json: None,
        utkinect: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(k) = it.next() {
        let mut v = || {
            it.next()
                .unwrap_or_else(|| fail(&format!("{k} needs a value")))
        };
        match k.as_str() {
            "--subjects" => {
                a.subjects = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--subjects needs a number"))
            }
            "--trials" => {
                a.trials = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--trials needs a number"))
            }
            "--noise-mm" => {
                a.noise_mm = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--noise-mm needs a number"))
            }
            "--smooth" => {
                a.smooth_deg = v()
                    .parse()
                    .unwrap_or_else(|_| fail("--smooth needs degrees"))
            }
            "--json" => a.json = Some(v().into()),
            "--utkinect" => a.utkinect = Some(v().into()),
            other => fail(&format!("unknown argument {other}")),
        }
    }
    a
}

/// Source → rotations → SMPL-X → smoothed → GLB → read back → 20 Kinect joints per frame.
struct Pipeline {
    target: Skeleton,
    base: manikin::io::gltf::Document,
    smooth_deg: f64,
    worst_bone_deg: f64,
    lowest_foot_m: f64,
    source_lowest_foot_m: f64,
}

impl Pipeline {
    fn run(&mut self, source: &Sequence, fps: f64) -> manikin::animate::Result<Sequence> {
        let rest = library::kinect_rest_from_positions(&source.frames)?;
        let clip = Clip::from_positions(&rest, &source.frames, fps)?;
        let retarget = Retarget::new(&rest, &self.target, None)?;
        let moved = retarget.apply(&rest, &clip)?;
        let q = retarget.quality(&rest, &clip, &moved);
        self.worst_bone_deg = self.worst_bone_deg.max(q.max_bone_deg);
        self.lowest_foot_m = self.lowest_foot_m.min(q.lowest_foot_m);
        self.source_lowest_foot_m = self.source_lowest_foot_m.min(q.source_lowest_foot_m);
        let smoothed = smooth(&moved, self.smooth_deg)?;
        self.base.animations = vec![gltf_animation(&smoothed, "motion")];
        let back = read_glb(&glb_bytes(&self.base)?)?;
        let anim = &back.animations[0];
        let frames = (0..smoothed.frames())
            .map(|f| {
                let world = back.pose(anim, (f as f64 / smoothed.fps) as f32);
                KINECT_FROM_SMPLX
                    .iter()
                    .map(|&j| world[j].w_axis.truncate().as_dvec3())
                    .collect()
            })
            .collect();
        Ok(Sequence {
            subject: source.subject,
            action: source.action,
            frames,
        })
    }
}

fn heat_map(
    path: &std::path::Path,
    report: &Report,
    title: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (760, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let labels: Vec<&str> = Action::ALL.iter().map(|a| a.label()).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(70)
        .y_label_area_size(90)
        .build_cartesian_2d(-0.5f64..9.5, -0.5f64..9.5)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(10)
        .y_labels(10)
        .x_label_formatter(&|x| labels.get(x.round() as usize).unwrap_or(&"").to_string())
        .y_label_formatter(&|y| {
            labels
                .get(9 - y.round() as usize)
                .unwrap_or(&"")
                .to_string()
        })
        .x_desc("predicted")
        .y_desc("true action")
        .draw()?;
    for i in 0..10 {
        let row: u32 = report.confusion[i].iter().sum();
        for j in 0..10 {
            let v = f64::from(report.confusion[i][j]) / f64::from(row.max(1));
            let shade = (255.0 * (1.0 - v)) as u8;
            // Cells centred on the integer ticks, so the labels sit in the middle of their row and column.
            let (x, y) = (j as f64, (9 - i) as f64);
            chart.draw_series(std::iter::once(Rectangle::new(
                [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                RGBColor(shade, shade, 255).filled(),
            )))?;
            chart.draw_series(std::iter::once(Text::new(
                format!("{:.2}", v),
                (x - 0.3, y + 0.15),
                ("sans-serif", 14)
                    .into_font()
                    .color(if v > 0.5 { &WHITE } else { &BLACK }),
            )))?;
        }
    }
    root.present()?;
    Ok(())
}

fn print_report(name: &str, r: &Report) {
    println!(
        "{name}: accuracy {:.1} % (error rate {:.1} %)",
        100.0 * r.accuracy,
        100.0 * (1.0 - r.accuracy)
    );
}

fn main() {
    let args = parse();
    let t0 = Instant::now();
    let (sources, fps, what): (Vec<Sequence>, f64, String) = match &args.utkinect {
        Some(dir) => (
            manikin::animate::utkinect::load(dir).unwrap_or_else(|e| fail(&e.to_string())),
            30.0,
            format!("UTKinect-Action3D skeletons from {}", dir.display()),
        ),
        None => {
            let recs = library::dataset(args.subjects, args.trials, args.noise_mm / 1000.0)
                .unwrap_or_else(|e| fail(&e.to_string()));
            let seqs = recs
                .iter()
                .map(|r| Sequence {
                    subject: r.variation.subject,
                    action: r.action,
                    frames: r.positions.clone(),
                })
                .collect();
            (
                seqs,
                30.0,
                format!(
                    "synthetic motion library: {} subjects × 10 actions × {} trials, capture noise σ = {} mm",
                    args.subjects, args.trials, args.noise_mm
                ),
            )
        }
    };
    println!("Sources: {} recordings ({what}).", sources.len());
    let model = builtin::model(&LoadOptions::default()).unwrap_or_else(|e| fail(&e.to_string()));
    let target = Skeleton::smplx(&model, &[]).unwrap_or_else(|e| fail(&e.to_string()));
    let base = gltf_model(&model, &[], 10, None, &ExportOptions::default())
        .unwrap_or_else(|e| fail(&e.to_string()));
    let mut pipeline = Pipeline {
        target,
        base,
        smooth_deg: args.smooth_deg,
        worst_bone_deg: 0.0,
        lowest_foot_m: f64::INFINITY,
        source_lowest_foot_m: f64::INFINITY,
    };
    let t1 = Instant::now();
    let generated: Vec<Sequence> = sources
        .iter()
        .map(|s| {
            pipeline
                .run(s, fps)
                .unwrap_or_else(|e| fail(&e.to_string()))
        })
        .collect();
    println!(
        "Animated {} clips through retarget → B-spline smoothing ({} °) → GLB → read back in {:.1} s \
         (largest retargeted-bone deviation {:.2}°, lowest foot {:+.3} m relative to the floor; the noisy sources' own lowest {:+.3} m).",
        generated.len(),
        args.smooth_deg,
        t1.elapsed().as_secs_f64(),
        pipeline.worst_bone_deg,
        pipeline.lowest_foot_m,
        pipeline.source_lowest_foot_m
    );
    let labels: Vec<Action> = sources.iter().map(|s| s.action).collect();
    let mut shuffled = labels.clone();
    // Chance level: the same labels in a fixed random order.
    manikin::rng::Lcg64::new(0x5EED).shuffle(&mut shuffled);
    let mut results = Vec::new();
    for method in [Method::Dtw, Method::Covariance] {
        let run = |queries: &[Sequence], labels: &[Action]| {
            evaluate(queries, &sources, labels, method, (fps, fps))
                .unwrap_or_else(|e| fail(&e.to_string()))
        };
        let (main, upper, chance) = (
            run(&generated, &labels),
            run(&sources, &labels),
            run(&generated, &shuffled),
        );
        println!("\n{method:?} 1-NN, leave one subject out:");
        print_report("  generated animations vs source gallery", &main);
        print_report("  control: raw sources vs source gallery", &upper);
        print_report("  control: shuffled gallery labels      ", &chance);
        results.push((method, main, upper, chance));
    }
    let (_, best, _, _) = &results[0];
    println!("\nConfusion matrix (DTW, generated animations; rows: true, columns: predicted):");
    print!("{:>10}", "");
    for a in Action::ALL {
        print!("{:>10}", a.label());
    }
    println!();
    for (i, a) in Action::ALL.iter().enumerate() {
        print!("{:>10}", a.label());
        for j in 0..10 {
            print!("{:>10}", best.confusion[i][j]);
        }
        println!();
    }
    std::fs::create_dir_all("out").unwrap_or_else(|e| fail(&e.to_string()));
    let png = PathBuf::from("out/action_matching.png");
    heat_map(
        &png,
        best,
        &format!("action matching (DTW 1-NN): {:.1} %", 100.0 * best.accuracy),
    )
    .unwrap_or_else(|e| fail(&e.to_string()));
    println!(
        "wrote {} ({:.1} s in all)",
        png.display(),
        t0.elapsed().as_secs_f64()
    );
    if let Some(path) = &args.json {
        let entry = |m: &Method, r: &Report, u: &Report, c: &Report| {
            serde_json::json!({
                "method": format!("{m:?}"),
                "accuracy": r.accuracy,
                "error_rate": 1.0 - r.accuracy,
                "diagonal": Action::ALL.iter().zip(r.diagonal()).map(|(a, d)| (a.label(), d)).collect::<std::collections::BTreeMap<_, _>>(),
                "confusion": r.confusion,
                "per_subject": r.per_subject,
                "control_raw_sources": u.accuracy,
                "control_shuffled_labels": c.accuracy,
            })
        };
        let json = serde_json::json!({
            "sources": what,
            "clips": sources.len(),
            "smooth_deg": args.smooth_deg,
            "largest_bone_deviation_deg": pipeline.worst_bone_deg,
            "lowest_foot_m": pipeline.lowest_foot_m,
            "source_lowest_foot_m": pipeline.source_lowest_foot_m,
            "results": results.iter().map(|(m, r, u, c)| entry(m, r, u, c)).collect::<Vec<_>>(),
        });
        manikin::io::write_atomic(
            path,
            serde_json::to_string_pretty(&json).unwrap().as_bytes(),
        )
        .unwrap_or_else(|e| fail(&e.to_string()));
        println!("wrote {}", path.display());
    }
}
