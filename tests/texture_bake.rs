//! Baking on **synthetic** bodies with an arm across the torso, rendered front and back (flat, so the true
//! texture is known exactly): the body's bake rules against the plain projection — texture error over the body,
//! which part each torso texel took its colour from (label maps), how much is filled and how well, and whether a
//! face reaches the back of the head.

use glam::{Vec2, Vec3};
use manikin::avatar::bake::{bake_options, forearm_limbs, BackSource};
use manikin::avatar::demo;
use manikin::avatar::{uv_layout, BodyMesh};
use manikin::io::RgbaImage;
use manikin::smplx::{builtin, LoadOptions, Model, Params};
use manikin::texgan::atlas::{bake_with, Atlas, BakeOptions, Limb, Projected};
use manikin::texgan::dataset::{mirrored, Outfit};
use manikin::texgan::render::{raster, render, Frame, Shading, View};

const SIDE: u32 = 512;
const ATLAS: u32 = 512;
const R_ARM: [usize; 3] = [17, 19, 21];

/// The right forearm across the belly, the left arm down; `variant` turns the elbow a little.
fn arm_across(model: &Model, variant: u32) -> Params {
    let p = builtin::sample_params(model, u64::from(variant));
    let p = demo::arm_across(&p, true, 0.08 * variant as f32);
    Params {
        global_orient: [0.0; 3],
        ..p
    }
}

/// Per atlas texel (row-major) the rest point under it and the triangle, where the layout covers it.
fn texel_points(mesh: &BodyMesh, vt: &[[f32; 2]], ft: &[[u32; 3]]) -> Vec<Option<(Vec3, u32)>> {
    let n = ATLAS as usize;
    let mut out = vec![None; n * n];
    for (t, uv) in ft.iter().enumerate() {
        let q = uv.map(|i| Vec2::from(vt[i as usize]) * n as f32);
        let tri = mesh.triangles[t];
        raster(q, n, n, 0.0, |x, y, b| {
            let at = (0..3)
                .map(|k| mesh.template(tri[k] as usize) * b[k])
                .sum::<Vec3>();
            out[y * n + x] = Some((at, t as u32));
        });
    }
    out
}

/// An opaque pixel of an RGB colour (0–255).
fn rgba(c: Vec3) -> image::Rgba<u8> {
    let c = c.round().clamp(Vec3::ZERO, Vec3::splat(255.0));
    image::Rgba([c.x as u8, c.y as u8, c.z as u8, 255])
}

fn rgb(img: &RgbaImage, i: usize) -> Vec3 {
    let p = img.get_pixel(i as u32 % ATLAS, i as u32 / ATLAS).0;
    Vec3::new(f32::from(p[0]), f32::from(p[1]), f32::from(p[2]))
}

/// PSNR (dB, 0–255) over the texels `keep` selects.
fn psnr_over(a: &RgbaImage, truth: &[Vec3], keep: impl Fn(usize) -> bool) -> (f64, usize) {
    let (mut sq, mut n) = (0.0f64, 0usize);
    for (i, t) in truth.iter().enumerate() {
        if keep(i) {
            sq += f64::from((rgb(a, i) - *t).length_squared());
            n += 1;
        }
    }
    let mse = sq / (3 * n.max(1)) as f64;
    (10.0 * (255.0f64.powi(2) / mse.max(1e-9)).log10(), n)
}

struct Scene {
    mesh: BodyMesh,
    /// The body baked onto.
    posed: Vec<Vec3>,
    /// The body the views show.
    drawn: Vec<Vec3>,
    /// Its joints.
    drawn_joints: Vec<Vec3>,
    vt: Vec<[f32; 2]>,
    ft: Vec<[u32; 3]>,
    frame: Frame,
}

impl Scene {
    fn new(model: &Model, params: &Params) -> Self {
        let mesh = BodyMesh::of_model(model, &params.betas, 0).unwrap();
        let output = model.forward(params).unwrap();
        let posed = output.vertices;
        let (vt, ft) = uv_layout(&mesh);
        let frame = Frame::fit(&posed, SIDE, 0.03);
        Self {
            mesh,
            drawn: posed.clone(),
            drawn_joints: output.joints,
            posed,
            vt,
            ft,
            frame,
        }
    }

    /// The views drawn from the body in `params` instead, as a photo shows a person the fitted body only
    /// approximates (the fit off by a few pixels and degrees).
    fn drawn_from(mut self, model: &Model, params: &Params) -> Self {
        let output = model.forward(params).unwrap();
        self.drawn = output.vertices;
        self.drawn_joints = output.joints;
        self
    }

    /// Front and back views of a per-vertex-of-rest colour rule, flat.
    fn views(&self, paint: &dyn Fn(Vec3, u32) -> Vec3) -> (RgbaImage, RgbaImage) {
        let colour = |t: u32, b: [f32; 3]| {
            let tri = self.mesh.triangles[t as usize];
            let at = (0..3)
                .map(|k| self.mesh.template(tri[k] as usize) * b[k])
                .sum::<Vec3>();
            paint(at, t)
        };
        let draw = |view| {
            let r = render(
                &self.drawn,
                &self.mesh.triangles,
                &self.frame,
                view,
                Shading::Flat,
                &colour,
            );
            manikin::texgan::dataset::masked(&r.image, &r.mask)
        };
        (draw(View::Front), draw(View::Back))
    }

    fn bake(&self, front: &RgbaImage, back: &RgbaImage, options: &BakeOptions) -> Atlas {
        let views = [
            Projected {
                view: View::Front,
                image: front,
                frame: self.frame,
            },
            Projected {
                view: View::Back,
                image: back,
                frame: self.frame,
            },
        ];
        bake_with(
            &self.posed,
            &self.mesh.triangles,
            &self.vt,
            &self.ft,
            &views,
            ATLAS,
            ATLAS,
            options,
        )
        .unwrap()
    }
}

/// How the views relate to the body baked onto.
#[derive(Clone, Copy, PartialEq)]
enum Views {
    /// Drawn from that body.
    Exact,
    /// Drawn from the body as a fit leaves it ([`misfit`]).
    Misfit,
    /// The same, and with a photo's rim: drawn over a two-colour backdrop, softened (Gaussian, σ 0.7 px) and
    /// the mask grown by 1 px, so that the pixels along the outline mix in background.
    MisfitPhotoRim,
}

impl Views {
    fn name(self) -> &'static str {
        match self {
            Views::Exact => "exact views",
            Views::Misfit => "views of a misfit body",
            Views::MisfitPhotoRim => "views of a misfit body with a photo's rim",
        }
    }
}

/// A view as a photo's cut-out has it: the body over a backdrop, softened, with its mask grown by a pixel.
fn with_photo_rim(view: &RgbaImage) -> RgbaImage {
    let (w, h) = view.dimensions();
    let backdrop = |x: u32, y: u32| {
        if (x / 16 + y / 16).is_multiple_of(2) {
            [40, 120, 200]
        } else {
            [230, 210, 60]
        }
    };
    let over = RgbaImage::from_fn(w, h, |x, y| {
        let p = view.get_pixel(x, y).0;
        let c = if p[3] > 0 {
            [p[0], p[1], p[2]]
        } else {
            backdrop(x, y)
        };
        image::Rgba([c[0], c[1], c[2], 255])
    });
    let soft = image::imageops::blur(&over, 0.7);
    let inside = |x: i64, y: i64| {
        x >= 0
            && y >= 0
            && x < i64::from(w)
            && y < i64::from(h)
            && view.get_pixel(x as u32, y as u32).0[3] > 0
    };
    RgbaImage::from_fn(w, h, |x, y| {
        let (x, y) = (i64::from(x), i64::from(y));
        let grown = (-1..=1).any(|dy| (-1..=1).any(|dx| inside(x + dx, y + dy)));
        let mut p = *soft.get_pixel(x as u32, y as u32);
        p.0[3] = if grown { 255 } else { 0 };
        p
    })
}

impl Scene {
    /// Per atlas texel, the rest point and triangle under it ([`texel_points`]) and the true colour there
    /// (0–255) in `outfit`.
    fn truth(&self, outfit: &Outfit) -> (Vec<Option<(Vec3, u32)>>, Vec<Vec3>) {
        let points = texel_points(&self.mesh, &self.vt, &self.ft);
        let truth = points
            .iter()
            .map(|p| p.map_or(Vec3::ZERO, |(at, _)| outfit.paint(at) * 255.0))
            .collect();
        (points, truth)
    }

    /// The front view's forearms and hands where the drawn body has them, as exact keypoints would place them.
    fn drawn_forearms(&self) -> Vec<Limb> {
        let at = |j: usize| {
            Some(
                self.frame
                    .project(self.drawn_joints[j], View::Front)
                    .to_array(),
            )
        };
        forearm_limbs(
            &self.mesh,
            &self.frame,
            // Elbows, wrists and the middle fingers' bases (SMPL-X joints 28 left, 43 right).
            [
                [at(16), at(18), at(20), at(28)],
                [at(17), at(19), at(21), at(43)],
            ],
        )
    }

    /// Label maps (the right arm red, everything else green) baked with `options`: how many torso texels
    /// (`points` from [`texel_points`]) take the arm's colour.
    fn arm_on_torso(&self, points: &[Option<(Vec3, u32)>], options: &BakeOptions) -> usize {
        let arm: Vec<bool> = (0..self.mesh.triangles.len())
            .map(|t| {
                self.mesh.triangles[t]
                    .iter()
                    .any(|&v| R_ARM.contains(&self.mesh.main_joint(v as usize)))
            })
            .collect();
        let (front, back) = self.views(&|_, t| if arm[t as usize] { Vec3::X } else { Vec3::Y });
        let atlas = self.bake(&front, &back, options);
        let torso = |i: usize| {
            points[i].is_some_and(|(at, t)| {
                !arm[t as usize] && at.x.abs() < 0.13 && at.y > -0.38 && at.y < 0.15
            })
        };
        (0..points.len())
            .filter(|&i| torso(i) && rgb(&atlas.image, i).x > 25.0)
            .count()
    }
}

/// The same body as a fit would give it: limbs a couple of degrees off and the whole body shifted by about
/// one and a half pixels.
fn misfit(params: &Params) -> Params {
    let mut p = params.clone();
    for (k, j) in [16usize, 17, 18, 19, 1, 2, 4, 5].iter().enumerate() {
        p.body_pose[(j - 1) * 3 + k % 3] += if k % 2 == 0 { 0.04 } else { -0.04 };
    }
    p.transl[0] += 0.006;
    p
}

#[test]
fn the_body_rules_bake_what_is_seen_and_fill_the_rest_over_the_surface() {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let mut gains = [Vec::new(), Vec::new(), Vec::new()];
    let mut bounds = [Vec::new(), Vec::new(), Vec::new()];
    let mut limb_gains = Vec::new();
    for variant in 0..4u32 {
        for (k, views) in [Views::Exact, Views::Misfit, Views::MisfitPhotoRim]
            .into_iter()
            .enumerate()
        {
            let params = arm_across(&model, variant);
            let scene = Scene::new(&model, &params);
            let scene = if views == Views::Exact {
                scene
            } else {
                scene.drawn_from(&model, &misfit(&params))
            };
            let case = format!("body {variant} ({})", views.name());
            let photo_rim = |(f, b): (RgbaImage, RgbaImage)| {
                if views == Views::MisfitPhotoRim {
                    (with_photo_rim(&f), with_photo_rim(&b))
                } else {
                    (f, b)
                }
            };
            let outfit = Outfit::new(3 + 7 * variant, variant);
            let (points, truth) = scene.truth(&outfit);
            let (front, back) = photo_rim(scene.views(&|at, _| outfit.paint(at)));
            let rules = bake_options(&scene.mesh, BackSource::Seen);
            let plain = scene.bake(&front, &back, &BakeOptions::plain());
            let ruled = scene.bake(&front, &back, &rules);
            let body = |i: usize| points[i].is_some();
            let (db_plain, n) = psnr_over(&plain.image, &truth, body);
            let (db_ruled, _) = psnr_over(&ruled.image, &truth, body);
            let conf = |i: usize| ruled.confidence[i].unwrap_or(0.0);
            let (db_seen, _) = psnr_over(&ruled.image, &truth, |i| body(i) && conf(i) >= 1.0);
            let (db_fill, n_fill) = psnr_over(&ruled.image, &truth, |i| body(i) && conf(i) == 0.0);
            // How far the rules could go with these samples: every filled-only texel given its true colour.
            let mut perfect_fill = ruled.image.clone();
            for (i, t) in truth.iter().enumerate() {
                if body(i) && conf(i) == 0.0 {
                    perfect_fill.put_pixel(i as u32 % ATLAS, i as u32 / ATLAS, rgba(*t));
                }
            }
            let (db_perfect, _) = psnr_over(&perfect_fill, &truth, body);
            println!(
                "{case}: atlas PSNR over {n} body texels {db_plain:.2} dB plain, {db_ruled:.2} dB with the \
                 body's rules ({:+.2}; with a perfect fill {db_perfect:.2} dB, {:+.2}); seen {:.1} %, filled \
                 only {:.1} % at {db_fill:.2} dB vs fully seen {db_seen:.2} dB; fill share {:.1} %",
                db_ruled - db_plain,
                db_perfect - db_plain,
                100.0 * ruled.seen,
                100.0 * n_fill as f64 / n as f64,
                100.0 * ruled.fill_share
            );
            bounds[k].push(db_perfect - db_plain);
            gains[k].push(db_ruled - db_plain);
            if let Ok(dir) = std::env::var("BAKE_PICTURES") {
                let tag = format!("{variant}{}", ["", "m", "r"][k]);
                plain.image.save(format!("{dir}/plain{tag}.png")).unwrap();
                ruled.image.save(format!("{dir}/ruled{tag}.png")).unwrap();
                front.save(format!("{dir}/front{tag}.png")).unwrap();
                let mut truth_image = RgbaImage::new(ATLAS, ATLAS);
                for (i, t) in truth.iter().enumerate() {
                    truth_image.put_pixel(i as u32 % ATLAS, i as u32 / ATLAS, rgba(*t));
                }
                truth_image.save(format!("{dir}/truth{tag}.png")).unwrap();
            }
            if views == Views::MisfitPhotoRim {
                continue; // the labels' backdrop would read as labels; the misfit views count them
            }

            let (s_plain, s_ruled) = (
                scene.arm_on_torso(&points, &BakeOptions::plain()),
                scene.arm_on_torso(&points, &rules),
            );
            println!("{case}: torso texels coloured by the arm: {s_plain} plain, {s_ruled} with the rules");
            assert!(
                s_plain > 0,
                "{case}: the label check finds what the plain bake does"
            );
            if views == Views::Exact {
                assert_eq!(s_ruled, 0, "{case}: the arm's colour on the torso");
            } else {
                // The photo's own forearms and hands (here: where the drawn body has them) keep the rest off them.
                let limbs = BakeOptions {
                    limbs: vec![scene.drawn_forearms()],
                    ..rules.clone()
                };
                let s_limbs = scene.arm_on_torso(&points, &limbs);
                let (db_limbs, _) =
                    psnr_over(&scene.bake(&front, &back, &limbs).image, &truth, body);
                println!(
                    "{case}: with the photo's forearms {db_limbs:.2} dB ({:+.2} over plain), torso texels \
                     coloured by the arm {s_limbs}",
                    db_limbs - db_plain
                );
                assert_eq!(
                    s_limbs, 0,
                    "{case}: the arm's colour on the torso, with the photo's forearms"
                );
                limb_gains.push(db_limbs - db_plain);
            }
        }
    }
    let mean = |g: &[f64]| g.iter().sum::<f64>() / g.len() as f64;
    println!(
        "mean gain of the rules: {:+.2} dB on exact views, {:+.2} dB on views of a misfit body, {:+.2} dB with a \
         photo's rim",
        mean(&gains[0]),
        mean(&gains[1]),
        mean(&gains[2])
    );
    println!(
        "mean gain with the photo's forearms on misfit views: {:+.2} dB",
        mean(&limb_gains)
    );
    println!(
        "mean gain with a perfect fill of the texels no trusted sample covers: {:+.2} / {:+.2} / {:+.2} dB",
        mean(&bounds[0]),
        mean(&bounds[1]),
        mean(&bounds[2])
    );
}

/// A near camera (focal length 1.2 × the photo's side, the pipeline's default, the body 2.6 m away): the
/// forearm across the belly is magnified against the torso behind it. Baked through one weak-perspective frame
/// fitted to the joints (as before 2026-12-22) the photo's arm lands on the torso; baked with the body drawn as
/// the camera sees it ([`as_seen_through`]) it does not.
#[test]
fn a_near_camera_is_baked_through_its_own_perspective() {
    use manikin::avatar::camera::as_seen_through;
    use manikin::avatar::frame_from_keypoints;
    use manikin::io::openpose::Person;
    use manikin::smplx::fit::Camera;
    use manikin::smplx::joints::OPENPOSE_BODY25;
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let camera = Camera::for_image(SIDE, SIDE, 1.2 * SIDE as f32);
    let (mut old, mut new) = (Vec::new(), Vec::new());
    for variant in 0..4u32 {
        let mut params = arm_across(&model, variant);
        let at_rest = model.forward(&params).unwrap();
        let (lo, hi) = at_rest.vertices.iter().fold(
            (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
            |(a, b), p| (a.min(*p), b.max(*p)),
        );
        let centre = (lo + hi) / 2.0;
        params.transl = [-centre.x, -centre.y, -2.6];
        let mut scene = Scene::new(&model, &params);
        let posed = model.forward(&params).unwrap();
        let keypoints = Person {
            body: OPENPOSE_BODY25
                .iter()
                .map(|&j| {
                    let p = camera.project(posed.joints[usize::from(j)], Vec3::ZERO);
                    [p.x, p.y, 1.0]
                })
                .collect(),
            ..Person::default()
        };
        scene.frame = frame_from_keypoints(&posed, &keypoints, SIDE).unwrap();
        scene.drawn = as_seen_through(&camera, &scene.posed, &scene.frame);
        let outfit = Outfit::new(3 + 7 * variant, variant);
        let (points, truth) = scene.truth(&outfit);
        let (front, back) = scene.views(&|at, _| outfit.paint(at));
        let rules = bake_options(&scene.mesh, BackSource::Seen);
        let weak = scene.bake(&front, &back, &rules);
        let arm_weak = scene.arm_on_torso(&points, &rules);
        let seen_through = Scene {
            posed: scene.drawn.clone(),
            ..scene
        };
        let through = seen_through.bake(&front, &back, &rules);
        let arm_through = seen_through.arm_on_torso(&points, &rules);
        let body = |i: usize| points[i].is_some();
        let (db_weak, _) = psnr_over(&weak.image, &truth, body);
        let (db_through, _) = psnr_over(&through.image, &truth, body);
        println!(
            "body {variant}, near camera: atlas PSNR {db_weak:.2} dB through one weak-perspective frame, \
             {db_through:.2} dB through the camera; torso texels coloured by the arm {arm_weak} and {arm_through}"
        );
        assert_eq!(
            arm_through, 0,
            "body {variant}: the arm's colour on the torso"
        );
        old.push(db_weak);
        new.push(db_through);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!(
        "near camera: mean atlas PSNR {:.2} dB weak perspective, {:.2} dB through the camera",
        mean(&old),
        mean(&new)
    );
    assert!(mean(&new) > mean(&old) + 1.0);
}

#[test]
fn a_face_in_the_predicted_back_never_reaches_the_back_of_the_head() {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let scene = Scene::new(&model, &arm_across(&model, 1));
    let head = |v: usize| {
        let j = scene.mesh.main_joint(v);
        j == 15 || (22..=24).contains(&j)
    };
    let head_vertices: Vec<usize> = (0..scene.mesh.positions.len())
        .filter(|&v| head(v))
        .collect();
    let centre_z = head_vertices
        .iter()
        .map(|&v| scene.mesh.template(v).z)
        .sum::<f32>()
        / head_vertices.len() as f32;
    let (chin, crown) = head_vertices
        .iter()
        .map(|&v| scene.mesh.template(v).y)
        .fold((f32::MAX, f32::MIN), |(a, b), y| (a.min(y), b.max(y)));
    // Face labels (blue) where eyes, nose and mouth are; the rest of the head white, the body grey.
    let is_face = |at: Vec3| at.z > centre_z + 0.04 && at.y < chin + 0.62 * (crown - chin);
    let on_head = |t: u32| {
        scene.mesh.triangles[t as usize]
            .iter()
            .all(|&v| head(v as usize))
    };
    let (front, _) = scene.views(&|at, t| {
        if !on_head(t) {
            Vec3::splat(0.5)
        } else if is_face(at) {
            Vec3::Z
        } else {
            Vec3::ONE
        }
    });
    // The weakest back predictor: the front mirrored, which carries the face to the back of the head.
    let back = mirrored(&front);
    let points = texel_points(&scene.mesh, &scene.vt, &scene.ft);
    let back_of_head =
        |i: usize| points[i].is_some_and(|(at, t)| on_head(t) && at.z < centre_z - 0.01);
    let faces = |a: &Atlas| {
        (0..points.len())
            .filter(|&i| {
                let c = rgb(&a.image, i);
                back_of_head(i) && c.z - c.x > 60.0
            })
            .count()
    };
    let plain = faces(&scene.bake(&front, &back, &BakeOptions::plain()));
    let ruled = faces(&scene.bake(
        &front,
        &back,
        &bake_options(&scene.mesh, BackSource::Predicted),
    ));
    let total = (0..points.len()).filter(|&i| back_of_head(i)).count();
    println!("face texels on the back of the head ({total} texels): {plain} plain, {ruled} with the rules");
    assert!(
        plain > total / 20,
        "the mirrored back does carry the face: {plain}"
    );
    assert_eq!(ruled, 0);
}
