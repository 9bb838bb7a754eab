//! Robustness: every reader meets corrupted versions of valid files (bytes flipped, truncated, spliced) with an
//! `Err` or a valid result, never a panic, hang or huge allocation.

use manikin_io::bvh::Bvh;
use manikin_io::npz::Npz;
use proptest::prelude::*;

const BVH: &str = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT Spine\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.033\n0 1 2 3 4 5 6 7 8\n9 8 7 6 5 4 3 2 1\n";

fn mutate(base: &[u8], edits: &[(usize, u8)], cut: usize) -> Vec<u8> {
    let mut b = base.to_vec();
    for &(pos, byte) in edits {
        if !b.is_empty() {
            let i = pos % b.len();
            b[i] = byte;
        }
    }
    b.truncate(cut.min(b.len()));
    b
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn bvh_reader_survives_corruption(edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..8), cut in 0usize..400) {
        let bytes = mutate(BVH.as_bytes(), &edits, cut);
        if let Ok(text) = std::str::from_utf8(&bytes) {
            if let Ok(b) = Bvh::parse(text) {
                // Whatever parses is consistent.
                prop_assert_eq!(b.values.len(), b.num_frames() * b.num_channels());
                let _ = b.to_text();
            }
        }
    }

    #[test]
    fn npz_reader_survives_corruption(edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..8), cut in 0usize..4000) {
        let base = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/quirks.npz")).unwrap();
        let _ = Npz::from_bytes(&mutate(&base, &edits, cut));
    }

    #[test]
    fn glb_reader_survives_corruption(edits in proptest::collection::vec((any::<usize>(), any::<u8>()), 0..8), cut in 0usize..8000) {
        let base = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/bar.glb")).unwrap();
        let _ = manikin_io::gltf::read_glb(&mutate(&base, &edits, cut));
    }
}
