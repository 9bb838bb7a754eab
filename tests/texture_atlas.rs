//! Texture completion on the built-in body: a synthetic front/back pair projected into its UV atlas and
//! rendered again from the front reproduces the front view.

use glam::Vec3;
use manikin::smplx::{builtin, LoadOptions, Params};
use manikin::texgan::atlas::{bake_with, lookup, BakeOptions, Projected};
use manikin::texgan::dataset::{render_pair, Outfit};
use manikin::texgan::metrics::{psnr, Planes};
use manikin::texgan::render::{render, Shading, View};

#[test]
fn the_baked_atlas_reproduces_both_views() {
    let model = builtin::model(&LoadOptions::default()).unwrap();
    let uv = model.uv().unwrap();
    let p = builtin::sample_params(&model, 7);
    let body = model
        .forward(&Params {
            global_orient: [0.0; 3],
            ..p
        })
        .unwrap();
    let pair = render_pair(
        &body.vertices,
        &model.template(),
        model.faces(),
        &Outfit::new(11, 2),
        256,
    )
    .unwrap();
    let views = [
        Projected {
            view: View::Front,
            image: &pair.front,
            frame: pair.frame,
        },
        Projected {
            view: View::Back,
            image: &pair.back,
            frame: pair.frame,
        },
    ];
    // The plain projection sees nearly all of the layout; the default trusts no view edge-on or at an edge.
    for (options, least) in [(BakeOptions::plain(), 0.85), (BakeOptions::default(), 0.8)] {
        let atlas = bake_with(
            &body.vertices,
            model.faces(),
            &uv.vt,
            &uv.ft,
            &views,
            512,
            256,
            &options,
        )
        .unwrap();
        assert!(
            atlas.seen > least,
            "only {:.1} % of the texels seen",
            100.0 * atlas.seen
        );
        redraw(&body.vertices, model.faces(), uv, &atlas, &pair);
    }
}

/// The views drawn again from the atlas match the originals.
fn redraw(
    positions: &[Vec3],
    faces: &[[u32; 3]],
    uv: &manikin::smplx::UvLayout,
    atlas: &manikin::texgan::atlas::Atlas,
    pair: &manikin::texgan::dataset::Pair,
) {
    let texture = |t: u32, b: [f32; 3]| lookup(&atlas.image, &uv.vt, &uv.ft, t, b);
    for (view, original) in [(View::Front, &pair.front), (View::Back, &pair.back)] {
        let again = render(positions, faces, &pair.frame, view, Shading::Flat, &texture);
        let db = psnr(&Planes::rgb(original), &Planes::rgb(&again.image)).unwrap();
        assert!(db > 35.0, "{view:?}: {db:.1} dB");
        println!(
            "{view:?}: re-rendered from the atlas at {db:.1} dB PSNR; {:.1} % of texels seen",
            100.0 * atlas.seen
        );
    }
}
