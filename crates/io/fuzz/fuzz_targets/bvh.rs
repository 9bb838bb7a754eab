//! Any bytes into the BVH reader: an error or a consistent result, never a panic.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(b) = manikin_io::bvh::Bvh::parse(text) {
            assert_eq!(b.values.len(), b.num_frames() * b.num_channels());
            let again = manikin_io::bvh::Bvh::parse(&b.to_text()).expect("written BVH parses");
            assert_eq!(again, b);
        }
    }
});
